// Pre-flight checks of VTK's own formats (legacy VTK, VTP): headers and claimed counts are
// verified against the bytes present, so nothing is allocated for a count the file cannot hold.
#include "core/io/vtk_format_checks.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/io/file_checks.h"
#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"

namespace meshwire::core::io {
namespace {

[[noreturn]] void invalid(const std::string& path, const std::string& what) {
  throw InvalidMesh(path + ": " + what);
}

std::string readPrefix(const std::string& path, size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot be opened for reading");
  std::string text(bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<size_t>(in.gcount()));
  return text;
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  io::splitWords(line, words);  // the shared one, not this overload
  return words;
}

bool parseCount(std::string_view word, uint64_t& value) {
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && ptr == word.data() + word.size();
}

// Sequential reader over the body with a fixed buffer (the body is never held whole).
class ByteStream {
 public:
  ByteStream(const std::string& path, uint64_t offset) : in_(path, std::ios::binary) {
    if (!in_) throw IoError(path + ": cannot be opened for reading");
    in_.seekg(static_cast<std::streamoff>(offset));
  }
  // False at end of file.
  bool read(void* out, size_t n) {
    auto* dst = static_cast<char*>(out);
    while (n > 0) {
      if (pos_ == end_ && !refill()) return false;
      size_t k = std::min(n, end_ - pos_);
      std::memcpy(dst, buffer_.data() + pos_, k);
      pos_ += k;
      dst += k;
      n -= k;
    }
    return true;
  }
  bool skip(uint64_t n) {
    while (n > 0) {
      if (pos_ == end_ && !refill()) return false;
      uint64_t k = std::min<uint64_t>(n, end_ - pos_);
      pos_ += static_cast<size_t>(k);
      n -= k;
    }
    return true;
  }
  // Next whitespace-separated word, tracking line numbers; false at end of file.
  bool word(std::string& out, int& line) {
    out.clear();
    char c;
    while (true) {
      if (!read(&c, 1)) return false;
      if (c == '\n') ++line_;
      if (!std::isspace(static_cast<unsigned char>(c))) break;
    }
    line = line_;
    out.push_back(c);
    terminator_ = 0;
    while (read(&c, 1)) {
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        terminator_ = c;
        break;
      }
      out.push_back(c);
      if (out.size() > 64) break;
    }
    return true;
  }
  void setLine(int line) { line_ = line; }
  int line() const { return line_; }
  // Consumes everything up to and including the next newline; false at end of file.
  bool skipLine() {
    char c;
    while (read(&c, 1))
      if (c == '\n') {
        ++line_;
        return true;
      }
    return false;
  }
  // Consumes the rest of the line of the last word (binary data starts on the next line).
  bool endLine() { return terminator_ == '\n' || skipLine(); }
  // True when the unread bytes start with `prefix` (nothing is consumed).
  bool startsWith(std::string_view prefix) {
    if (end_ - pos_ < prefix.size()) {
      std::memmove(buffer_.data(), buffer_.data() + pos_, end_ - pos_);
      end_ -= pos_;
      pos_ = 0;
      in_.read(buffer_.data() + end_, static_cast<std::streamsize>(buffer_.size() - end_));
      end_ += static_cast<size_t>(in_.gcount());
    }
    return end_ - pos_ >= prefix.size() &&
           std::string_view(buffer_.data() + pos_, prefix.size()) == prefix;
  }

 private:
  bool refill() {
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    end_ = static_cast<size_t>(in_.gcount());
    pos_ = 0;
    return end_ > 0;
  }
  std::ifstream in_;
  std::vector<char> buffer_ = std::vector<char>(1 << 20);
  size_t pos_ = 0, end_ = 0;
  int line_ = 1;
  char terminator_ = 0;  // the whitespace that ended the last word (0: end of file or cut)
};

int64_t decodeCount(const unsigned char* bytes, int size, bool isSigned, bool bigEndian) {
  uint64_t raw = 0;
  for (int i = 0; i < size; ++i) {
    int at = bigEndian ? i : size - 1 - i;
    raw = (raw << 8) | bytes[at];
  }
  if (isSigned && size < 8 && (raw >> (8 * size - 1)) & 1)
    return static_cast<int64_t>(raw) - (int64_t{1} << (8 * size));
  return static_cast<int64_t>(raw);
}

// ---- legacy VTK -----------------------------------------------------------------------------

int legacyTypeSize(std::string_view type, bool& isFloat) {
  isFloat = type == "float" || type == "double";
  if (type == "char" || type == "unsigned_char") return 1;
  if (type == "short" || type == "unsigned_short") return 2;
  if (type == "int" || type == "unsigned_int" || type == "float") return 4;
  if (type == "long" || type == "unsigned_long" || type == "double" || type == "vtktypeint64" ||
      type == "vtktypeuint64" || type == "vtkidtype")
    return 8;
  return 0;
}

// Walks the geometry sections of a legacy VTK POLYDATA file (ASCII or BINARY) value by value,
// without allocating for any count: vtkPolyDataReader trusts the counts and reads past the end
// of short cell arrays (a truncated POLYGONS section crashed it), so every count, index and
// coordinate is checked here first. Attribute sections (POINT_DATA, CELL_DATA, FIELD) are
// left to VTK: the geometry is complete by then.
class LegacyVtkWalker {
 public:
  LegacyVtkWalker(const std::string& path, bool binary)
      : path_(path), in_(path, 0), binary_(binary) {}

  void walk() {
    for (int i = 0; i < 3; ++i) in_.skipLine();
    while (in_.word(word_, line_)) {
      const std::string keyword = word_;
      if (keyword == "DATASET") {
        next("the dataset type");
      } else if (keyword == "POINTS") {
        points_ = count("POINTS");
        const std::string type = typeWord("POINTS");
        values("POINTS", 3 * points_, type, true);
      } else if (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS" ||
                 keyword == "TRIANGLE_STRIPS") {
        cells(keyword);
      } else if (keyword == "POINT_DATA" || keyword == "CELL_DATA" || keyword == "FIELD") {
        break;
      } else if (keyword == "METADATA") {
        skipMetadata();
      } else {
        fail(line_, "unexpected '" + keyword.substr(0, 40) + "' (expected POINTS, POLYGONS, ...)");
      }
    }
    if (points_ < 0) fail(in_.line(), "the file has no POINTS section");
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    invalid(path_, std::to_string(line) + ": " + what);
  }
  void next(const std::string& what) {
    if (!in_.word(word_, line_)) fail(in_.line(), "the file ends before " + what);
  }
  uint64_t count(const std::string& section) {
    next("the count of " + section);
    uint64_t n = 0;
    if (!parseCount(word_, n)) fail(line_, section + ": expected a count, found '" + word_ + "'");
    return n;
  }
  std::string typeWord(const std::string& section) {
    next("the data type of " + section);
    std::string type = word_;
    std::transform(type.begin(), type.end(), type.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    bool isFloat = false;
    if (legacyTypeSize(type, isFloat) == 0)
      fail(line_, section + ": unknown data type '" + word_ + "'");
    if (binary_) in_.endLine();  // the binary block starts on the next line
    return type;
  }
  // Reads one value of `type`; false at end of file. Sets line_ (ASCII) for messages.
  bool value(const std::string& type, double& out) {
    if (!binary_) {
      if (!in_.word(word_, line_)) return false;
      auto [ptr, ec] = std::from_chars(word_.data(), word_.data() + word_.size(), out);
      if (ec != std::errc() || ptr != word_.data() + word_.size()) {
        // from_chars rejects "nan"/"inf" spellings it does not know; either way not a number.
        fail(line_, "expected a number, found '" + word_.substr(0, 40) + "'");
      }
      return true;
    }
    bool isFloat = false;
    const int size = legacyTypeSize(type, isFloat);
    unsigned char b[8];
    if (!in_.read(b, static_cast<size_t>(size))) return false;
    uint64_t raw = 0;
    for (int i = 0; i < size; ++i) raw = (raw << 8) | b[i];  // legacy binary is big-endian
    if (type == "float") {
      out = std::bit_cast<float>(static_cast<uint32_t>(raw));
    } else if (type == "double") {
      out = std::bit_cast<double>(raw);
    } else {
      const bool isSigned = type.rfind("unsigned", 0) != 0 && type != "vtktypeuint64";
      out = static_cast<double>(decodeCount(b, size, isSigned, true));
    }
    return true;
  }
  void values(const std::string& section, uint64_t n, const std::string& type, bool coordinates) {
    double v = 0;
    for (uint64_t i = 0; i < n; ++i) {
      if (!value(type, v))
        fail(in_.line(), "the file ends inside " + section + " after " + std::to_string(i) +
                             " of " + std::to_string(n) + " values");
      if (!coordinates) continue;
      if (auto problem = coordinateProblem(v))
        fail(line_, "vertex " + std::to_string(i / 3) + " has " + *problem);
    }
  }
  int64_t integer(const std::string& section, const std::string& type, const std::string& what) {
    double v = 0;
    if (!value(type, v)) fail(in_.line(), "the file ends inside " + section + " in " + what);
    if (v != std::floor(v) || std::abs(v) > 9.0e15)
      fail(line_, section + ": expected an integer in " + what);
    return static_cast<int64_t>(v);
  }
  // The names readMesh's own cell checks use ("face 3"), so a message reads the same either way.
  static std::string cellName(const std::string& section, uint64_t cell) {
    const char* kind = section == "POLYGONS"          ? "face "
                       : section == "TRIANGLE_STRIPS" ? "triangle strip "
                       : section == "LINES"           ? "line "
                                                      : "vertex cell ";
    return kind + std::to_string(cell);
  }
  void checkId(const std::string& section, int64_t id, uint64_t cell) {
    if (id < 0 || id >= points_)
      fail(line_, cellName(section, cell) + " refers to vertex " + std::to_string(id) +
                      ", but there are " + std::to_string(points_) + " vertices");
  }
  void cells(const std::string& section) {
    const int at = line_;
    if (points_ < 0) fail(at, section + " before POINTS");
    const uint64_t a = count(section), b = count(section);
    const int64_t minSize = section == "VERTICES" ? 1 : section == "LINES" ? 2 : 3;
    if (binary_) in_.endLine();
    // VTK 5.1 layout: "OFFSETS type" (a values) and "CONNECTIVITY type" (b values).
    const bool modern =
        binary_ ? in_.startsWith("OFFSETS") : (next(section + "'s cells"), word_ == "OFFSETS");
    if (modern) {
      if (binary_) next("OFFSETS");
      const std::string offsetType = typeWord("OFFSETS");
      int64_t previous = 0;
      for (uint64_t i = 0; i < a; ++i) {
        const int64_t offset = integer(section, offsetType, "OFFSETS");
        if (i == 0 && offset != 0) fail(line_, section + ": the first offset must be 0");
        if (i > 0 && offset - previous < minSize)
          fail(line_, cellName(section, i - 1) + " has " + std::to_string(offset - previous) +
                          " vertices (at least " + std::to_string(minSize) + " needed)");
        previous = offset;
      }
      if (a > 0 && static_cast<uint64_t>(previous) != b)
        fail(line_, section + ": the last offset is " + std::to_string(previous) + ", but " +
                        std::to_string(b) + " connectivity entries are declared on line " +
                        std::to_string(at));
      next("CONNECTIVITY");
      if (word_ != "CONNECTIVITY")
        fail(line_, section + ": expected CONNECTIVITY, found '" + word_ + "'");
      const std::string idType = typeWord("CONNECTIVITY");
      for (uint64_t i = 0; i < b; ++i) {
        const int64_t id = integer(section, idType, "CONNECTIVITY");
        if (id < 0 || id >= points_)
          fail(line_, section + " CONNECTIVITY entry " + std::to_string(i) + " refers to vertex " +
                          std::to_string(id) + ", but there are " + std::to_string(points_) +
                          " vertices");
      }
      return;
    }
    // Classic layout: a cells "k id_1 .. id_k", b values in all.
    const std::string type = "int";
    uint64_t used = 0;
    for (uint64_t cell = 0; cell < a; ++cell) {
      const int64_t k = cell == 0 && !binary_
                            ? firstInteger(section)
                            : integer(section, type, "cell " + std::to_string(cell));
      if (k < minSize)
        fail(line_, cellName(section, cell) + " has " + std::to_string(k) + " vertices (at least " +
                        std::to_string(minSize) + " needed)");
      used += static_cast<uint64_t>(k) + 1;
      if (used > b)
        fail(line_, section + " declares " + std::to_string(a) + " cells in " + std::to_string(b) +
                        " values (line " + std::to_string(at) + "), but cell " +
                        std::to_string(cell) + " runs past them");
      for (int64_t j = 0; j < k; ++j)
        checkId(section, integer(section, type, "cell " + std::to_string(cell)), cell);
    }
    if (used != b)
      fail(at, section + " declares " + std::to_string(b) + " values, but its " +
                   std::to_string(a) + " cells hold " + std::to_string(used));
  }
  // The word already read while looking for OFFSETS is the first cell's vertex count.
  int64_t firstInteger(const std::string& section) {
    double v = 0;
    auto [ptr, ec] = std::from_chars(word_.data(), word_.data() + word_.size(), v);
    if (ec != std::errc() || ptr != word_.data() + word_.size() || v != std::floor(v) ||
        std::abs(v) > 9.0e15)
      fail(line_, section + ": expected a vertex count, found '" + word_.substr(0, 40) + "'");
    return static_cast<int64_t>(v);
  }
  void skipMetadata() {
    // METADATA blocks end at an empty line.
    std::string text;
    in_.skipLine();
    while (true) {
      char c;
      if (!in_.read(&c, 1)) return;
      if (c == '\n') {
        in_.setLine(in_.line() + 1);
        if (text.find_first_not_of(" \t\r") == std::string::npos) return;
        text.clear();
      } else {
        text.push_back(c);
      }
    }
  }

  std::string path_;
  ByteStream in_;
  bool binary_;
  std::string word_;
  int line_ = 0;
  int64_t points_ = -1;
};

}  // namespace

void validateLegacyVtk(const std::string& path, uint64_t fileSize) {
  const std::string head = readPrefix(path, std::min<uint64_t>(fileSize, 4096));
  std::istringstream lines(head);
  std::string l1, l2, l3, l4;
  std::getline(lines, l1);
  std::getline(lines, l2);
  std::getline(lines, l3);
  if (l1.rfind("# vtk DataFile Version", 0) != 0)
    invalid(path, "1: not a legacy VTK file: the first line must be '# vtk DataFile Version x.x'");
  auto words3 = splitWords(l3);
  if (words3.empty() || (words3[0] != "ASCII" && words3[0] != "BINARY"))
    invalid(path, "3: expected ASCII or BINARY");
  while (std::getline(lines, l4) && splitWords(l4).empty()) {
  }
  auto words4 = splitWords(l4);
  if (words4.size() < 2 || words4[0] != "DATASET") invalid(path, "4: expected 'DATASET POLYDATA'");
  if (words4[1] != "POLYDATA")
    invalid(path, "4: legacy VTK dataset type " + std::string(words4[1]) +
                      " is not supported (only POLYDATA)");
  // Every section keyword with a count, wherever it occurs: one byte per claimed value is a
  // bound any real file meets (ASCII needs 2, binary at least 4).
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || !std::isupper(static_cast<unsigned char>(line[0]))) continue;
    auto words = splitWords(line);
    if (words.size() < 2) continue;
    static const char* kKeywords[] = {"POINTS",   "POLYGONS",   "TRIANGLE_STRIPS", "LINES",
                                      "VERTICES", "POINT_DATA", "CELL_DATA",       "OFFSETS"};
    bool known = std::any_of(std::begin(kKeywords), std::end(kKeywords),
                             [&](const char* k) { return words[0] == k; });
    if (!known) continue;
    for (size_t k = 1; k < std::min<size_t>(words.size(), 3); ++k) {
      uint64_t count = 0;
      if (!parseCount(words[k], count)) continue;
      const uint64_t values = words[0] == "POINTS" ? count * 3 : count;
      if (count > fileSize || values > fileSize)
        invalid(path, std::to_string(lineNo) + ": " + std::string(words[0]) + " claims " +
                          std::to_string(count) + " entries, more than the file's " +
                          std::to_string(fileSize) + " bytes can hold");
    }
  }
  LegacyVtkWalker(path, words3[0] == "BINARY").walk();
}

void validateVtp(const std::string& path, uint64_t fileSize) {
  const std::string head = readPrefix(path, std::min<uint64_t>(fileSize, 1 << 20));
  const size_t first = head.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || head[first] != '<' ||
      head.find("<VTKFile") == std::string::npos)
    invalid(path, "not a VTK XML file: no <VTKFile> element at the start");
  if (head.find("type=\"PolyData\"") == std::string::npos)
    invalid(path, "the VTK XML file is not of type PolyData");
  // zlib cannot compress better than about 1032:1, so a claim beyond that is impossible.
  const uint64_t limit = fileSize * 1100;
  for (const char* attribute : {"NumberOfPoints=\"", "NumberOfPolys=\"", "NumberOfStrips=\"",
                                "NumberOfLines=\"", "NumberOfVerts=\""}) {
    size_t at = 0;
    int piece = 0;
    while ((at = head.find(attribute, at)) != std::string::npos) {
      at += std::strlen(attribute);
      const size_t close = head.find('"', at);
      if (close == std::string::npos) break;
      std::string_view value(head.data() + at, close - at);
      uint64_t count = 0;
      const std::string name(attribute, std::strlen(attribute) - 2);
      if (!parseCount(value, count))
        invalid(path, "piece " + std::to_string(piece) + ": " + name + " is not a count ('" +
                          std::string(value.substr(0, 40)) + "')");
      if (count > limit / 4)
        invalid(path, "piece " + std::to_string(piece) + ": " + name + " claims " +
                          std::to_string(count) + ", more than the file's " +
                          std::to_string(fileSize) + " bytes can hold");
      if (count > static_cast<uint64_t>(std::numeric_limits<int>::max()))
        invalid(path, "piece " + std::to_string(piece) + ": " + name + " is too large");
      ++piece;
    }
  }
}

}  // namespace meshwire::core::io
