// OBJ parsing in two passes (count `v` lines, then read), line by line so a large file is
// never held whole; every problem is reported as path:line.
#include "core/io/obj.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "core/io/file_checks.h"
#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"

namespace meshwire::core::io {
namespace {

// One logical OBJ line: a line whose last non-blank character is a backslash continues on the
// next one (the format's line continuation). `lineNo` counts physical lines; the logical
// line is reported by the number of its first.
bool readLogicalLine(std::istream& in, std::string& line, int& lineNo, int& firstLine) {
  if (!std::getline(in, line)) return false;
  firstLine = ++lineNo;
  std::string more;
  while (true) {
    size_t end = line.find_last_not_of(" \t\r");
    if (end == std::string::npos || line[end] != '\\' || line.find('#') < end) return true;
    line.resize(end);
    line += ' ';
    if (!std::getline(in, more)) return true;
    ++lineNo;
    line += more;
  }
}

}  // namespace

FileGeometry readObj(const std::string& path) {
  checkReadableFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot be opened for reading");
  std::string line;
  int64_t vertexLines = 0;
  while (std::getline(in, line)) {
    if (line.find('\0') != std::string::npos)
      throw InvalidMesh(path + ": binary data in an OBJ (text) file");
    if (line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) ++vertexLines;
  }
  if (in.bad()) throw IoError(path + ": read error");
  in.clear();
  in.seekg(0);

  FileGeometry geometry;
  geometry.points.reserve(static_cast<size_t>(vertexLines));
  std::vector<std::string_view> words;
  std::vector<int> polygon;
  int lineNo = 0, firstLine = 0;
  bool allColoured = true;
  auto fail = [&](const std::string& what) -> void {
    throw InvalidMesh(path + ":" + std::to_string(firstLine) + ": " + what);
  };
  auto parseDouble = [&](std::string_view word) {
    double value = 0;
    auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || ptr != word.data() + word.size())
      fail("expected a number, found '" + std::string(word.substr(0, 40)) + "'");
    return value;
  };
  while (readLogicalLine(in, line, lineNo, firstLine)) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    splitWords(line, words);
    if (words.empty()) continue;
    if (words[0] == "v") {
      const size_t v = geometry.points.size();
      if (words.size() < 4) fail("vertex " + std::to_string(v) + " has fewer than 3 coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        p[k] = parseDouble(words[1 + k]);
        if (auto problem = coordinateProblem(p[k]))
          fail("vertex " + std::to_string(v) + " has " + *problem);
      }
      geometry.points.push_back(p);
      if (words.size() >= 7 && allColoured) {
        std::array<uint8_t, 3> rgb{};
        for (int k = 0; k < 3; ++k) {
          // !(c > 0) catches NaN too, which std::clamp would hand on to the cast (UB).
          const double c = parseDouble(words[4 + k]) * 255.0 + 0.5;
          rgb[k] = !(c > 0.0) ? 0 : c >= 255.0 ? 255 : static_cast<uint8_t>(c);
        }
        geometry.colors.push_back(rgb);
      } else {
        allColoured = false;
      }
    } else if (words[0] == "f") {
      const int64_t nv = static_cast<int64_t>(geometry.points.size());
      if (words.size() < 4)
        fail("face has " + std::to_string(words.size() - 1) + " vertices (at least 3 needed)");
      polygon.clear();
      for (size_t i = 1; i < words.size(); ++i) {
        std::string_view ref = words[i].substr(0, words[i].find('/'));
        int64_t id = 0;
        auto [ptr, ec] = std::from_chars(ref.data(), ref.data() + ref.size(), id);
        if (ec != std::errc() || ptr != ref.data() + ref.size() || id == 0)
          fail("bad vertex reference '" + std::string(words[i].substr(0, 40)) + "'");
        // Negative ids count back from the vertices read so far; positive ones may refer
        // forward, so they are checked against the total.
        const int64_t index = id < 0 ? nv + id : id - 1;
        if (index < 0 || index >= vertexLines)
          fail("face refers to vertex " + std::to_string(id) + ", but the file has " +
               std::to_string(vertexLines) + " vertices");
        polygon.push_back(static_cast<int>(index));
      }
      for (size_t i = 1; i + 1 < polygon.size(); ++i)
        geometry.triangles.push_back({polygon[0], polygon[i], polygon[i + 1]});
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p: not geometry of the surface.
  }
  if (!allColoured || geometry.colors.size() != geometry.points.size()) geometry.colors.clear();
  return geometry;
}

}  // namespace meshwire::core::io
