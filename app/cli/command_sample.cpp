// `meshwire-cli sample molar|crease-block|scan-part -o OUT.off`: the project's own generated meshes
// with their analytic feature lines written beside them as OUT.off.json.
#include "cli_support.h"

#include "core/mesh/errors.h"
#include "core/sample/crease_block_generator.h"
#include "core/sample/ground_truth_json.h"
#include "core/sample/molar_generator.h"
#include "core/sample/off_writer.h"
#include "core/sample/scan_part_generator.h"

namespace meshwire::cli {
namespace {

struct SampleArgs {
  std::string kind;
  std::string out;
  std::optional<int> resolution;
  uint32_t seed = 1;
  std::optional<double> noise;
  bool irregular = false;
};

nlohmann::json runSample(const SampleArgs& args) {
  if (args.noise && args.kind != "scan-part")
    throw CliError(kUsage, "--noise applies to scan-part only");
  if (args.irregular && args.kind != "crease-block")
    throw CliError(kUsage, "--irregular applies to crease-block only");
  core::SampleMesh sample;
  try {
    if (args.kind == "molar") {
      core::MolarOptions options;
      if (args.resolution) options.resolution = *args.resolution;
      options.seed = args.seed;
      sample = core::generateMolar(options);
    } else if (args.kind == "scan-part") {
      core::ScanPartOptions options;
      if (args.resolution) options.resolution = *args.resolution;
      options.seed = args.seed;
      if (args.noise) options.noise = *args.noise;
      sample = core::generateScanPart(options).sample;
    } else {
      core::CreaseBlockOptions options;
      if (args.resolution) options.resolution = *args.resolution;
      options.seed = args.seed;
      options.irregular = args.irregular;
      sample = core::generateCreaseBlock(options);
    }
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, e.what());
  }
  const std::string truth = args.out + ".json";
  writeOutput(args.out, [&] { core::writeOff(args.out, sample.geometry, sample.vertexColors); });
  writeOutput(truth, [&] { core::writeGroundTruthJson(truth, sample); });
  nlohmann::json features = nlohmann::json::array();
  for (size_t i = 0; i < sample.features.size(); ++i)
    features.push_back({{"name", sample.featureNames[i]},
                        {"closed", static_cast<bool>(sample.featureClosed[i])},
                        {"points", sample.features[i].size()}});
  return {{"schema", 1},
          {"vertices", sample.geometry.points.size()},
          {"triangles", sample.geometry.triangles.size()},
          {"mesh", args.out},
          {"ground_truth", truth},
          {"vertex_colors", !sample.vertexColors.empty()},
          {"features", features}};
}

}  // namespace

void registerSample(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("sample", "generate a synthetic mesh with known feature lines");
  auto args = std::make_shared<SampleArgs>();
  command->add_option("KIND", args->kind, "molar | crease-block | scan-part")
      ->required()
      ->check(CLI::IsMember({"molar", "crease-block", "scan-part"}));
  command->add_option("-o,--output", args->out, "output OFF file")->required();
  command->add_option("--resolution", args->resolution, "grid cells along the longest side");
  command->add_option("--seed", args->seed, "random seed of the small jitter")->capture_default_str();
  command->add_option("--noise", args->noise,
                      "scan-part: height noise, standard deviation in mean edge lengths (0-1)");
  command->add_flag("--irregular", args->irregular,
                   "crease-block: shear the side strip's rows so triangles meet the creases at angles");
  command->callback([&runner, args] { runner = [args] { return runSample(*args); }; });
}

}  // namespace meshwire::cli
