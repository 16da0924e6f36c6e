// Loads a mesh file of any supported format into a core mesh with the file-id map of the CLI
// contract (ARCHITECTURE.md): OFF/OBJ/PLY/STL by core/io, VTP and legacy VTK by VTK's readers.
#pragma once

#include <string>

#include "core/io/load_mesh.h"
#include "core/mesh/loaded_mesh.h"

namespace meshwire::vtk {

// The geometry type and merge step are core's (core/io/load_mesh.h); named here too for the
// adapters and tests that build a LoadedMesh from VTK data.
using core::io::buildLoadedMesh;
using core::io::FileGeometry;

// Dispatches on the extension (case-insensitive): .off .obj .stl .ply .vtp .vtk.
// Polygons and strips are triangulated; exactly coincident points are merged, a file id maps
// to its merged vertex, and fileIdOfVertex[v] is the smallest file id merged into v (for STL
// the file ids are the merged ids: the order of first appearance of each distinct point).
// Isolated vertices are kept. Throws core::IoError (missing, directory, unreadable) or
// core::InvalidMesh naming the file and the line or element (bad header, truncated, counts
// the file cannot hold, non-finite coordinates, bad indices, faces with < 3 vertices, no
// triangles). All VTK objects are released before returning.
core::LoadedMesh readMesh(const std::string& path);

// What `info` prints of readMesh(path) (the same figures, errors and messages), without
// building the full mesh (core::io::buildLoadedSummary).
core::io::LoadedSummary readMeshSummary(const std::string& path);

}  // namespace meshwire::vtk
