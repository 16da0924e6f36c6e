// PLY reader (ASCII, binary little- and big-endian), checks and parse in one pass over the
// mapped file: fixed-size rows are decoded on every core, per-vertex colours are kept.
#pragma once

#include <string>
#include <string_view>

#include "core/io/load_mesh.h"

namespace meshwire::core::io {

// Vertex x, y, z (any numeric type; float stays float-exact), red/green/blue (or diffuse_*)
// colours, faces from the 'vertex_indices' (or 'vertex_index') list, fan-triangulated; other
// elements and properties are skipped. Throws core::InvalidMesh naming the file and the line or
// element: header problems, counts the file cannot hold (checked before anything is
// allocated), truncation, bad list lengths, faces with < 3 vertices, non-finite or huge
// coordinates, indices out of range. Bytes after the last element are ignored.
FileGeometry readPly(const std::string& path);
// Same, on bytes already in memory (fuzzing, tests); `path` only names them in messages.
FileGeometry parsePly(const std::string& path, std::string_view bytes);

}  // namespace meshwire::core::io
