// The snapping options of the CLI contract (--strategy, --radius, --radius-edges, --hops),
// shared by `snap` and by `trace --snap`.
#pragma once

#include "core/fields/field_options.h"
#include "core/wrap/snapping.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace meshwire::cli {

struct SnapArgs {
  std::string strategy = "adjacent";
  std::optional<double> radius;
  std::optional<double> radiusEdges;
  int hops = 3;
  std::string rule = "coarse-to-fine";  // or "paper": the hill-climb on F alone

  void addTo(CLI::App& command);
  core::SnapOptions toOptions() const;
};

}  // namespace meshwire::cli
