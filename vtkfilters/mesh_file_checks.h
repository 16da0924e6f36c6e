// Checks run on a mesh file before a VTK reader sees it, because VTK's readers trust their
// headers (a claim of 10^12 vertices would be allocated) and report problems vaguely (issue 7).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace meshwire::vtk {

// Throws core::IoError for a missing file, a directory, a non-regular or unopenable file, and
// core::InvalidMesh for an empty (0-byte) one. Returns the file size.
uint64_t checkReadableFile(const std::string& path);

// PLY: magic, format, element/property lines, end_header; then walks the body (binary or
// ASCII) element by element without allocating for the claimed counts, so a truncated file, a
// count the file cannot hold or a face with fewer than 3 vertices is named by line or element.
void validatePly(const std::string& path, uint64_t fileSize);

// Legacy VTK: the 4-line header must say POLYDATA; every POINTS/POLYGONS/... count must fit
// in the file (at least one byte per claimed value).
void validateLegacyVtk(const std::string& path, uint64_t fileSize);

// STL: returns true for binary (84 + 50 * count bytes exactly), false for ASCII ("solid").
bool validateStl(const std::string& path, uint64_t fileSize);

// VTP: an XML VTKFile of type PolyData whose NumberOfPoints/NumberOfPolys claims fit in the
// file even at zlib's best compression ratio.
void validateVtp(const std::string& path, uint64_t fileSize);

// Whitespace-separated words of one text line (views into `line`), reusing `words`.
void splitWords(std::string_view line, std::vector<std::string_view>& words);

}  // namespace meshwire::vtk
