// Parsing of the snapping options into core::SnapOptions.
#include "snap_args.h"

#include "cli_support.h"
#include "core/mesh/errors.h"

namespace meshwire::cli {

void SnapArgs::addTo(CLI::App& command) {
  command.add_option("--strategy", strategy, "snapping candidates: adjacent|euclidean|hops")
      ->capture_default_str();
  auto* r = command.add_option("--radius", radius, "euclidean radius (model units)");
  command.add_option("--radius-edges", radiusEdges, "euclidean radius in L")->excludes(r);
  command.add_option("--hops", hops, "hops strategy: at most N edges")->capture_default_str();
  command.add_option("--snap-rule", rule, "coarse-to-fine (guide field first) | paper")
      ->check(CLI::IsMember({"coarse-to-fine", "paper"}))
      ->capture_default_str();
}

core::SnapOptions SnapArgs::toOptions() const {
  core::SnapOptions options;
  try {
    options.strategy = core::parseSnapStrategy(strategy);
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, e.what());
  }
  if (radius && !(*radius > 0)) throw CliError(kUsage, "--radius must be positive");
  if (radiusEdges && !(*radiusEdges > 0)) throw CliError(kUsage, "--radius-edges must be positive");
  if (hops < 1) throw CliError(kUsage, "--hops must be at least 1");
  options.radius = radius;
  options.radiusEdges = radiusEdges;
  options.hops = hops;
  options.coarseToFine = rule != "paper";
  return options;
}

}  // namespace meshwire::cli
