// ASCII OFF reader: validates as it goes and names the file and line of the first problem,
// so a malformed scan never yields a crash or a partial mesh.
#include "core/mesh/off_reader.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

class OffParser {
 public:
  OffParser(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  OffData parse() {
    std::vector<std::string_view> tokens;
    if (!nextLine(tokens)) fail("the file is empty");
    parseHeader(tokens);
    OffData data;
    readVertices(data);
    readFaces(data);
    if (data.geometry.triangles.empty()) fail("the mesh has no faces with three or more vertices");
    return data;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    std::string where = line_ > 0 ? ":" + std::to_string(line_) : "";
    throw InvalidMesh(path_ + where + ": " + what);
  }

  // Splits the next non-empty, non-comment line into tokens. False at end of file.
  bool nextLine(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
      size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        if (j > i) tokens.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!tokens.empty()) return true;
    }
    return false;
  }

  template <typename T>
  T number(std::string_view token, const char* what) const {
    T value{};
    auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size())
      fail(std::string("expected ") + what + ", found '" + std::string(token.substr(0, 40)) + "'");
    return value;
  }

  void parseHeader(std::vector<std::string_view>& tokens) {
    std::string_view keyword = tokens[0];
    // ST, C, N, 4, n prefixes are legal: STCNOFF etc.
    if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
      fail("not an OFF file: the first line must start with OFF (found '" +
           std::string(keyword.substr(0, 40)) + "')");
    std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
      fail("4OFF and nOFF (non-3D vertices) are not supported");
    hasNormals_ = prefix.find('N') != std::string_view::npos;
    hasColors_ = prefix.find('C') != std::string_view::npos;
    hasTexture_ = prefix.find("ST") != std::string_view::npos;
    std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
    if (!counts.empty() && counts[0] == "BINARY") fail("binary OFF is not supported");
    if (counts.empty() && !nextLine(counts)) fail("missing the vertex and face counts");
    if (counts.size() < 2) fail("expected the vertex, face and edge counts");
    const long long nv = number<long long>(counts[0], "a vertex count");
    const long long nf = number<long long>(counts[1], "a face count");
    if (nv < 0 || nf < 0) fail("negative vertex or face count");
    // Every vertex needs at least 6 bytes ("0 0 0\n") and every face 8: a count the file
    // cannot hold is rejected before anything is allocated for it.
    const long long remaining = static_cast<long long>(text_.size() - std::min(pos_, text_.size()));
    if (nv > remaining / 6 + 1 || nf > remaining / 8 + 1)
      fail("the header claims " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
           " faces, more than the file's " + std::to_string(text_.size()) + " bytes can hold");
    if (nv > 2000000000LL || nf > 2000000000LL) fail("too many vertices or faces");
    vertexCount_ = static_cast<int>(nv);
    faceCount_ = static_cast<int>(nf);
  }

  void readVertices(OffData& data) {
    data.geometry.points.reserve(vertexCount_);
    if (hasColors_) data.colors.reserve(vertexCount_);
    std::vector<std::string_view> tokens;
    for (int v = 0; v < vertexCount_; ++v) {
      if (!nextLine(tokens))
        fail("the file ends after " + std::to_string(v) + " of " + std::to_string(vertexCount_) +
             " vertices");
      if (tokens.size() < 3) fail("vertex " + std::to_string(v) + " has fewer than 3 coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        p[k] = number<double>(tokens[k], "a coordinate");
        if (auto problem = coordinateProblem(p[k]))
          fail("vertex " + std::to_string(v) + " has " + *problem);
      }
      data.geometry.points.push_back(p);
      size_t colorAt = 3 + (hasNormals_ ? 3 : 0);
      if (hasColors_ && tokens.size() >= colorAt + 3) {
        std::array<uint8_t, 3> rgb{};
        bool unit = true;
        std::array<double, 3> c{};
        for (int k = 0; k < 3; ++k) {
          c[k] = number<double>(tokens[colorAt + k], "a colour component");
          if (c[k] > 1.0) unit = false;
        }
        for (int k = 0; k < 3; ++k)
          rgb[k] = static_cast<uint8_t>(std::clamp(unit ? c[k] * 255.0 : c[k], 0.0, 255.0));
        data.colors.push_back(rgb);
      }
    }
    if (data.colors.size() != data.geometry.points.size()) data.colors.clear();
  }

  void readFaces(OffData& data) {
    data.geometry.triangles.reserve(faceCount_);
    std::vector<std::string_view> tokens;
    std::vector<int> polygon;
    for (int f = 0; f < faceCount_; ++f) {
      if (!nextLine(tokens))
        fail("the file ends after " + std::to_string(f) + " of " + std::to_string(faceCount_) +
             " faces");
      const long long k = number<long long>(tokens[0], "a face's vertex count");
      if (k < 3)
        fail("face " + std::to_string(f) + " has " + std::to_string(k) +
             " vertices (at least 3 needed)");
      if (k > static_cast<long long>(tokens.size()) - 1)  // not k + 1: k may be LLONG_MAX
        fail("face " + std::to_string(f) + " lists fewer than its " + std::to_string(k) +
             " vertices");
      polygon.clear();
      for (long long i = 0; i < k; ++i) {
        const long long id = number<long long>(tokens[1 + i], "a vertex index");
        if (id < 0 || id >= vertexCount_)
          fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
               ", but there are " + std::to_string(vertexCount_) + " vertices");
        polygon.push_back(static_cast<int>(id));
      }
      // Fan triangulation; a polygon that repeats a vertex yields only its proper triangles.
      for (size_t i = 1; i + 1 < polygon.size(); ++i) {
        Triangle t{polygon[0], polygon[i], polygon[i + 1]};
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
          ++data.degenerateFacesDropped;
          continue;
        }
        data.geometry.triangles.push_back(t);
      }
    }
  }

  std::string path_;
  std::string text_;
  size_t pos_ = 0;
  int line_ = 0;
  bool hasNormals_ = false, hasColors_ = false, hasTexture_ = false;
  int vertexCount_ = 0, faceCount_ = 0;
};

}  // namespace

std::string readWholeFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(path + ": is a directory, not a mesh file");
  if (!fs::exists(path, ec)) throw IoError(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot be opened for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read error");
  return std::move(buffer).str();
}

OffData parseOff(const std::string& path, std::string text) {
  if (text.empty()) throw InvalidMesh(path + ": the file is empty (0 bytes)");
  if (text.find('\0') != std::string::npos)
    throw InvalidMesh(path + ": binary data in an ASCII OFF file");
  return OffParser(path, std::move(text)).parse();
}

OffData readOff(const std::string& path) { return parseOff(path, readWholeFile(path)); }

}  // namespace meshwire::core
