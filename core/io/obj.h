// Wavefront OBJ reader (v and f lines; v with optional r g b; negative relative indices).
// Parsed here rather than by vtkOBJReader, which renumbers points when faces carry vt/vn
// indices and so would break the file-id contract of ARCHITECTURE.md.
#pragma once

#include <string>

#include "core/io/load_mesh.h"

namespace meshwire::core::io {

// Polygons are fan-triangulated; every `v` line is a vertex (file id = its 0-based order).
// Throws core::IoError or core::InvalidMesh naming path:line.
FileGeometry readObj(const std::string& path);

}  // namespace meshwire::core::io
