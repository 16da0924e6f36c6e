// ASCII OFF output for generated meshes (the `sample` command's mesh file); the matching
// reader is core/mesh/off_reader.h.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// Writes "OFF", "V T 0", one "x y z" line per point (%.9g) and one "3 a b c" line per
// triangle; with one colour per point, "COFF" and "x y z r g b 255" lines (the reader takes
// components above 1 as 0-255). Writes path + ".tmp" first and renames it over path, so a
// failed write never destroys an existing file. Throws IoError naming the path.
void writeOff(const std::string& path, const MeshGeometry& geometry,
              const std::vector<std::array<uint8_t, 3>>& colors = {});

}  // namespace meshwire::core
