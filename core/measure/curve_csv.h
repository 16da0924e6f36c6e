// Curves as CSV points (a header naming x, y, z; one row a point, in order), the exchange
// format of accuracy reports: technicians' reference lines and MeshWire's own CSV output.
#pragma once

#include <string>

#include "core/measure/curve_distance.h"

namespace meshwire::core {

// Columns are found by name: the header's first word before a space or '[' ("x", "X",
// "x [mm]"), so extra columns are allowed and a `measure` CSV reads back. A column named
// "feature" or "feature_id" splits the rows into one polyline per run of equal values.
// Blank lines and lines starting with '#' are skipped. Throws core::IoError when the file
// cannot be opened, core::InvalidMesh naming path:line for a missing column, a short row or a
// value that is not a finite number, or a file without points.
Curve readCurveCsv(const std::string& path);

}  // namespace meshwire::core
