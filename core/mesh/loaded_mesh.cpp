// Identity id maps for meshes that were not merged (core OFF reader, generators).
#include "core/mesh/loaded_mesh.h"

#include <numeric>

namespace meshwire::core {

LoadedMesh makeLoadedMesh(std::string path, MeshGeometry geometry) {
  LoadedMesh loaded;
  loaded.path = std::move(path);
  const size_t n = geometry.points.size();
  loaded.mesh = Mesh(std::move(geometry));
  loaded.fileIdOfVertex.resize(n);
  std::iota(loaded.fileIdOfVertex.begin(), loaded.fileIdOfVertex.end(), int64_t{0});
  loaded.vertexOfFileId.resize(n);
  std::iota(loaded.vertexOfFileId.begin(), loaded.vertexOfFileId.end(), 0);
  return loaded;
}

}  // namespace meshwire::core
