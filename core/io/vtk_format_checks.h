// Checks run on VTK's own formats (legacy VTK, VTP) before vtkfilters hands them to VTK's
// readers, which trust their headers (a claim of 10^12 vertices would be allocated) and report
// problems vaguely. VTK-free, so the fuzzers run them without VTK.
#pragma once

#include <cstdint>
#include <string>

namespace meshwire::core::io {

// Legacy VTK: the 4-line header must say POLYDATA; every POINTS/POLYGONS/... count must fit
// in the file, and the geometry sections are walked value by value (indices, cell sizes,
// coordinates), named by line.
void validateLegacyVtk(const std::string& path, uint64_t fileSize);

// VTP: an XML VTKFile of type PolyData whose NumberOfPoints/NumberOfPolys claims fit in the
// file even at zlib's best compression ratio.
void validateVtp(const std::string& path, uint64_t fileSize);

}  // namespace meshwire::core::io
