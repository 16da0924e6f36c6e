// `meshwire-cli info MESH`: topology and size of a mesh as loaded (after merging).
#include "cli_support.h"
#include "core/mesh/large_array.h"

namespace meshwire::cli {

nlohmann::json infoJson(const core::LoadedMesh& loaded) {
  const core::Mesh& mesh = loaded.mesh;
  const auto& box = mesh.bbox();
  return {{"schema", 1},
          {"vertices", mesh.vertexCount()},
          {"triangles", mesh.triangleCount()},
          {"edges", mesh.undirectedEdgeCount()},
          {"boundary_edges", mesh.boundaryEdgeCount()},
          {"non_manifold_edges", mesh.nonManifoldEdgeCount()},
          {"components", mesh.componentCount()},
          {"isolated_vertices", mesh.isolatedVertexCount()},
          {"mean_edge_length", mesh.meanEdgeLength()},
          {"bbox", {box.min.x(), box.min.y(), box.min.z(), box.max.x(), box.max.y(), box.max.z()}},
          {"file_vertices", loaded.vertexOfFileId.size()},
          {"flipped_faces", mesh.flippedFaceCount()}};
}

void registerInfo(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("info", "print the mesh's size and topology");
  auto path = std::make_shared<std::string>();
  command->add_option("MESH", *path, "mesh file (OFF, OBJ, PLY, STL, VTP, VTK)")->required();
  command->callback([&runner, path] {
    runner = [path] {
      // `info` keeps nothing but the mesh, so the loader's freed arrays are better reused than
      // unmapped and faulted in anew (commands that go on to fields keep glibc's default,
      // which returns them: their peak stays lower that way).
      core::keepFreedMemoryInProcess();
      return infoJson(loadMesh(*path));
    };
  });
}

}  // namespace meshwire::cli
