// `meshwire-cli snap MESH --vertex V`: geometric snapping (paper 3.4.1) from one vertex,
// with the whole hill-climbing trajectory (the paper's Fig. 3).
#include "cli_support.h"
#include "snap_args.h"

#include "core/fields/mesh_fields.h"

namespace meshwire::cli {
namespace {

struct SnapCommandArgs {
  std::string path;
  long long vertex = -1;
  SnapArgs snap;
  FieldArgs fields;
};

nlohmann::json runSnap(const SnapCommandArgs& args) {
  const core::FieldOptions options = args.fields.toOptions();
  const core::SnapOptions snapOptions = args.snap.toOptions();
  Stopwatch clock;
  const core::LoadedMesh loaded = loadMesh(args.path);
  const double loadMs = clock.ms();
  const core::VertexId start = toVertex(loaded, args.vertex, "--vertex");
  clock.restart();
  core::MeshFields fields(loaded.mesh, options);
  if (options.cost.colorWeight > 0.0) fields.setVertexColors(loaded.vertexColors);
  const core::FieldSet& set = fields.update();
  const double fieldsMs = clock.ms();
  clock.restart();
  const core::SnapResult result = core::snapVertex(loaded.mesh, set, start, snapOptions);
  const double snapMs = clock.ms();
  return {{"schema", 1},
          {"start", loaded.toFileId(result.start)},
          {"end", loaded.toFileId(result.end)},
          {"trajectory", toFileIds(loaded, result.trajectory)},
          {"moves", result.moves},
          {"strategy", core::toString(snapOptions.strategy)},
          {"timings_ms", {{"load", loadMs}, {"fields", fieldsMs}, {"snap", snapMs}}}};
}

}  // namespace

void registerSnap(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("snap", "snap a vertex to the nearest feature");
  auto args = std::make_shared<SnapCommandArgs>();
  command->add_option("MESH", args->path, "mesh file")->required();
  command->add_option("--vertex", args->vertex, "start vertex (file id)")->required();
  args->snap.addTo(*command);
  args->fields.addTo(*command);
  command->callback([&runner, args] { runner = [args] { return runSnap(*args); }; });
}

}  // namespace meshwire::cli
