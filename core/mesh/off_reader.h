// ASCII OFF reader (OFF, COFF, NOFF, CNOFF, STOFF; comments; polygons fan-triangulated).
// Input side of the paper's pipeline: meshes as Debian's CGAL data ships them.
#pragma once

#include "core/mesh/mesh_types.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace meshwire::core {

struct OffData {
  MeshGeometry geometry;
  std::vector<std::array<uint8_t, 3>> colors;  // per vertex, only when every vertex has one
  int degenerateFacesDropped = 0;              // fan triangles that repeated a vertex
};

// Throws IoError (missing, directory, unreadable) or InvalidMesh naming path:line and the
// element (vertex or face number). Never returns a partial mesh.
OffData readOff(const std::string& path);
// Same, on text already in memory (fuzzing, tests); `path` only names it in messages.
OffData parseOff(const std::string& path, std::string text);
// Whole file into memory with the same IoError messages.
std::string readWholeFile(const std::string& path);

}  // namespace meshwire::core
