// Loads a mesh file of any supported format into a core mesh with the file-id map of the CLI
// contract (ARCHITECTURE.md): OFF via core, OBJ parsed here, STL/PLY/VTP/VTK via VTK readers.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/loaded_mesh.h"
#include "core/mesh/mesh_types.h"

namespace meshwire::vtk {

// Geometry in the file's own vertex numbering, before coincident points are merged.
struct FileGeometry {
  std::vector<core::Vec3> points;
  std::vector<core::Triangle> triangles;       // file vertex ids
  std::vector<std::array<uint8_t, 3>> colors;  // per file vertex, or empty
};

// Dispatches on the extension (case-insensitive): .off .obj .stl .ply .vtp .vtk.
// Polygons and strips are triangulated; exactly coincident points are merged, a file id maps
// to its merged vertex, and fileIdOfVertex[v] is the smallest file id merged into v (for STL
// the file ids are the merged ids: the order of first appearance of each distinct point).
// Isolated vertices are kept. Throws core::IoError (missing, directory, unreadable) or
// core::InvalidMesh naming the file and the line or element (bad header, truncated, counts
// the file cannot hold, non-finite coordinates, bad indices, faces with < 3 vertices, no
// triangles). All VTK objects are released before returning.
core::LoadedMesh readMesh(const std::string& path);

// Merges exactly coincident points (equal doubles; -0 == +0) in order of first appearance,
// drops triangles that become degenerate, and builds the core mesh. With `mergedIdsAreFileIds`
// (STL) the file ids are the merged vertex ids. Throws core::InvalidMesh if no triangle is left.
core::LoadedMesh buildLoadedMesh(const std::string& path, FileGeometry geometry,
                                 bool mergedIdsAreFileIds = false);

}  // namespace meshwire::vtk
