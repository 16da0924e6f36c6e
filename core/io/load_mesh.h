// A mesh file's geometry in its own vertex numbering, and the one step every format shares:
// the exact coincident-point merge and the core mesh build, with the file-id maps of the CLI
// contract (ARCHITECTURE.md). readNativeMesh reads the formats that need no VTK.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/loaded_mesh.h"
#include "core/mesh/mesh_summary.h"
#include "core/mesh/mesh_types.h"

namespace meshwire::core::io {

// Geometry in the file's own vertex numbering, before coincident points are merged.
struct FileGeometry {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;             // file vertex ids
  std::vector<std::array<uint8_t, 3>> colors;  // per file vertex, or empty
  // True when the reader already merged coincident points (STL's welded corners).
  bool pointsDistinct = false;
};

// Merges exactly coincident points (equal doubles; -0 == +0) in order of first appearance,
// drops triangles that become degenerate, and builds the core mesh. With `mergedIdsAreFileIds`
// (STL) the file ids are the merged vertex ids. Throws core::InvalidMesh if no triangle is left.
LoadedMesh buildLoadedMesh(const std::string& path, FileGeometry geometry,
                           bool mergedIdsAreFileIds = false);

// What `info` prints of a loaded mesh: the core mesh's figures and the number of file ids.
struct LoadedSummary {
  MeshSummary mesh;
  size_t fileVertices = 0;  // LoadedMesh::vertexOfFileId.size()
};

// buildLoadedMesh's merge and checks, then summarizeMesh instead of the full Mesh (no colours,
// no id maps): the same figures, errors and messages as reading them off buildLoadedMesh.
LoadedSummary buildLoadedSummary(const std::string& path, FileGeometry geometry,
                                 bool mergedIdsAreFileIds = false);

// True for the extensions readNativeMesh reads (.off .obj .ply .stl, any case).
bool isNativeFormat(const std::string& path);

// Reads an OFF, OBJ, PLY or STL file into a core mesh (checks and parse in one pass; see each
// format's header). Throws core::IoError or core::InvalidMesh naming the file and the element.
LoadedMesh readNativeMesh(const std::string& path);
// readNativeMesh's summary (buildLoadedSummary).
LoadedSummary readNativeSummary(const std::string& path);

}  // namespace meshwire::core::io
