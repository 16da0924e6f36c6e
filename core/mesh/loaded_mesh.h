// A mesh as loaded from a file: the core mesh plus the map between its vertices and the
// file's own vertex indices (the CLI contract speaks in file ids; see ARCHITECTURE.md).
#pragma once

#include "core/mesh/mesh.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace meshwire::core {

struct LoadedMesh {
  std::string path;
  Mesh mesh;
  // fileIdOfVertex[v]: the smallest file vertex index merged into mesh vertex v.
  std::vector<int64_t> fileIdOfVertex;
  // vertexOfFileId[i]: the mesh vertex that file vertex i became.
  std::vector<VertexId> vertexOfFileId;
  // Per mesh vertex RGB in [0, 255] when the file carries vertex colours.
  std::vector<std::array<uint8_t, 3>> vertexColors;

  // Maps a file id to a mesh vertex; std::nullopt when out of range.
  std::optional<VertexId> toVertex(int64_t fileId) const {
    if (fileId < 0 || fileId >= static_cast<int64_t>(vertexOfFileId.size())) return std::nullopt;
    return vertexOfFileId[static_cast<size_t>(fileId)];
  }
  int64_t toFileId(VertexId v) const { return fileIdOfVertex[static_cast<size_t>(v)]; }
};

// Identity map for geometry that did not go through merging (generated meshes, OFF as read).
LoadedMesh makeLoadedMesh(std::string path, MeshGeometry geometry);

}  // namespace meshwire::core
