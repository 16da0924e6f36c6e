// OFF for the loader: core/mesh/off_reader.h parses and checks (line by line, naming the
// line and element); this hands its result on as file geometry.
#pragma once

#include <string>

#include "core/io/load_mesh.h"

namespace meshwire::core::io {

// Throws core::IoError or core::InvalidMesh naming path:line (see readOff).
FileGeometry readOffFile(const std::string& path);

}  // namespace meshwire::core::io
