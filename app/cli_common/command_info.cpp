// `meshwire-cli info MESH`: topology and size of a mesh as loaded (after merging), computed
// without building what only the other commands need (core/mesh/mesh_summary.h).
#include "app/cli_common/command_info.h"

#include "core/mesh/large_array.h"

namespace meshwire::cli {

nlohmann::json infoJson(const core::io::LoadedSummary& loaded) {
  const core::MeshSummary& mesh = loaded.mesh;
  const auto& box = mesh.bbox;
  return {{"schema", 1},
          {"vertices", mesh.vertices},
          {"triangles", mesh.triangles},
          {"edges", mesh.edges},
          {"boundary_edges", mesh.boundaryEdges},
          {"non_manifold_edges", mesh.nonManifoldEdges},
          {"components", mesh.components},
          {"isolated_vertices", mesh.isolatedVertices},
          {"mean_edge_length", mesh.meanEdgeLength},
          {"bbox", {box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z()}},
          {"file_vertices", loaded.fileVertices},
          {"flipped_faces", mesh.flippedFaces}};
}

CLI::App* registerInfo(CLI::App& app, CommandRunner& runner, SummaryReader read) {
  auto* command = app.add_subcommand("info", "print the mesh's size and topology");
  auto path = std::make_shared<std::string>();
  command->add_option("MESH", *path, "mesh file (OFF, OBJ, PLY, STL, VTP, VTK)")->required();
  command->callback([&runner, path, read] {
    runner = [path, read] {
      // `info` keeps nothing but the figures, so the loader's freed arrays are better reused
      // than unmapped and faulted in anew (commands that go on to fields keep glibc's default,
      // which returns them: their peak stays lower that way).
      core::keepFreedMemoryInProcess();
      return infoJson(loadOrExit(*path, [&] { return read(*path); }));
    };
  });
  return command;
}

}  // namespace meshwire::cli
