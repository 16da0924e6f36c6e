// `meshwire-cli fields MESH`: AC, BAC and costs (paper 3.2-3.3) with their statistics,
// optionally the mesh with its fields as VTP (ALGORITHMS.md section 7).
#include "cli_support.h"

#include "core/fields/mesh_fields.h"
#include "vtkfilters/feature_export.h"

#include <numeric>

namespace meshwire::cli {
namespace {

struct FieldsArgs {
  std::string path;
  FieldArgs fields;
  std::string meshOut;
};

nlohmann::json runFields(const FieldsArgs& args) {
  const core::FieldOptions options = args.fields.toOptions();
  Stopwatch clock;
  const core::LoadedMesh loaded = loadMesh(args.path);
  const double loadMs = clock.ms();
  clock.restart();
  core::MeshFields fields(loaded.mesh, options);
  if (options.cost.colorWeight > 0.0) fields.setVertexColors(loaded.vertexColors);
  const core::FieldSet& set = fields.update();
  const double fieldsMs = clock.ms();
  const int featureVertices = std::accumulate(set.featureMask.begin(), set.featureMask.end(), 0);
  nlohmann::json out = {{"schema", 1},
                        {"vertices", loaded.mesh.vertexCount()},
                        {"triangles", loaded.mesh.triangleCount()},
                        {"ac", stats(set.ac)},
                        {"bac", stats(set.bac)},
                        {"feature_vertices", featureVertices},
                        {"cost", stats(set.weight)},
                        {"curvature", core::toString(options.curvature.kind)},
                        {"blur", core::toString(options.blur.mode)},
                        {"cost_mode", core::toString(options.cost.mode)}};
  if (!args.meshOut.empty()) {
    clock.restart();
    writeOutput(args.meshOut, [&] {
      vtk::writeMeshWithFields(args.meshOut, loaded, set, options);
    });
    out["mesh_out"] = args.meshOut;
    out["timings_ms"]["write"] = clock.ms();
  }
  out["timings_ms"]["load"] = loadMs;
  out["timings_ms"]["fields"] = fieldsMs;
  return out;
}

}  // namespace

void registerFields(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("fields", "compute AC, BAC and the wrapping costs");
  auto args = std::make_shared<FieldsArgs>();
  command->add_option("MESH", args->path, "mesh file")->required();
  command->add_option("--mesh-out", args->meshOut, "write the mesh with AC, BAC, FeatureMask as VTP");
  args->fields.addTo(*command);
  command->callback([&runner, args] { runner = [args] { return runFields(*args); }; });
}

}  // namespace meshwire::cli
