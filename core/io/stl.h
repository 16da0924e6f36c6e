// STL reader (binary and ASCII) with the corner welding of the CLI contract: corners at exactly
// the same position become one vertex, numbered in order of first appearance.
#pragma once

#include <string>
#include <string_view>

#include "core/io/load_mesh.h"

namespace meshwire::core::io {

// Binary when the size is exactly 84 + 50 * the header's triangle count, ASCII when the file
// starts with 'solid'. Corners are compared as the file's floats (-0 == +0) and welded in
// parallel (core/io/weld.h); the result has `pointsDistinct` set and keeps the points of
// triangles the welding collapsed, as vtkSTLReader with merging does. Throws core::InvalidMesh
// naming the file and the facet (and the line for ASCII).
FileGeometry readStl(const std::string& path);
// Same, on bytes already in memory (fuzzing, tests); `path` only names them in messages.
FileGeometry parseStl(const std::string& path, std::string_view bytes);

}  // namespace meshwire::core::io
