// Pre-flight checks of mesh files: headers and claimed counts are verified against the bytes
// actually present, so nothing is allocated for a count the file cannot hold.
#include "vtkfilters/mesh_file_checks.h"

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

#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"

namespace meshwire::vtk {
void splitWords(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
}

namespace {

[[noreturn]] void invalid(const std::string& path, const std::string& what) {
  throw core::InvalidMesh(path + ": " + what);
}

std::string readPrefix(const std::string& path, size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::IoError(path + ": cannot be opened for reading");
  std::string text(bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<size_t>(in.gcount()));
  return text;
}

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> words;
  vtk::splitWords(line, words);  // the shared one, not this overload
  return words;
}

bool parseCount(std::string_view word, uint64_t& value) {
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && ptr == word.data() + word.size();
}

// ---- PLY ------------------------------------------------------------------------------------

struct PlyProperty {
  std::string name;
  int size = 0;       // bytes of a scalar, or of each list item
  int countSize = 0;  // list: bytes of the count; 0 for a scalar property
  bool countSigned = false;
  bool integer = false;  // item type is an integer type
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  int line = 0;
  std::vector<PlyProperty> properties;
};

int plyTypeSize(std::string_view type, bool& isSigned, bool& isInteger) {
  isInteger = true;
  isSigned = true;
  if (type == "char" || type == "int8") return 1;
  if (type == "short" || type == "int16") return 2;
  if (type == "int" || type == "int32") return 4;
  isSigned = false;
  if (type == "uchar" || type == "uint8") return 1;
  if (type == "ushort" || type == "uint16") return 2;
  if (type == "uint" || type == "uint32") return 4;
  isInteger = false;
  isSigned = true;
  if (type == "float" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// Sequential reader over the body with a fixed buffer (the body is never held whole).
class ByteStream {
 public:
  ByteStream(const std::string& path, uint64_t offset) : in_(path, std::ios::binary) {
    if (!in_) throw core::IoError(path + ": cannot be opened for reading");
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

std::string elementName(const PlyElement& e, uint64_t i) {
  return "element '" + e.name + "' number " + std::to_string(i) + " (of " +
         std::to_string(e.count) + ", declared on line " + std::to_string(e.line) + ")";
}

void walkBinaryPly(const std::string& path, const std::vector<PlyElement>& elements,
                   uint64_t headerBytes, bool bigEndian) {
  ByteStream in(path, headerBytes);
  unsigned char countBytes[8];
  for (const PlyElement& e : elements) {
    bool fixed = std::all_of(e.properties.begin(), e.properties.end(),
                             [](const PlyProperty& p) { return p.countSize == 0; });
    if (fixed) {
      uint64_t row = 0;
      for (const PlyProperty& p : e.properties) row += static_cast<uint64_t>(p.size);
      if (!in.skip(row * e.count))
        invalid(path, "the file is truncated inside " + elementName(e, 0) + " or later");
      continue;
    }
    for (uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        if (p.countSize == 0) {
          if (!in.skip(static_cast<uint64_t>(p.size)))
            invalid(path, "the file ends inside " + elementName(e, i));
          continue;
        }
        if (!in.read(countBytes, static_cast<size_t>(p.countSize)))
          invalid(path, "the file ends inside " + elementName(e, i));
        int64_t n = decodeCount(countBytes, p.countSize, p.countSigned, bigEndian);
        if (n < 0)
          invalid(path, elementName(e, i) + " has a negative list length " + std::to_string(n));
        if (e.name == "face" && n < 3)
          invalid(path, "face " + std::to_string(i) + " has " + std::to_string(n) +
                            " vertices (at least 3 needed)");
        if (!in.skip(static_cast<uint64_t>(n) * static_cast<uint64_t>(p.size)))
          invalid(path, "the file ends inside " + elementName(e, i));
      }
    }
  }
}

void walkAsciiPly(const std::string& path, const std::vector<PlyElement>& elements,
                  uint64_t headerBytes, int headerLines) {
  ByteStream in(path, headerBytes);
  in.setLine(headerLines + 1);
  std::string word;
  int line = 0;
  auto next = [&](const PlyElement& e, uint64_t i) {
    if (!in.word(word, line)) invalid(path, "the file ends inside " + elementName(e, i));
  };
  auto number = [&](const PlyElement& e, uint64_t i) {
    double value = 0;
    auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || ptr != word.data() + word.size())
      invalid(path, std::to_string(line) + ": expected a number in " + elementName(e, i) +
                        ", found '" + word.substr(0, 40) + "'");
    return value;
  };
  for (const PlyElement& e : elements) {
    for (uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        next(e, i);
        double value = number(e, i);
        if (p.countSize == 0) continue;
        // The length must be a whole number that fits the declared count type (255 for
        // uchar); checking the range before the cast keeps 3e64 from overflowing int64.
        const double largest = std::ldexp(1.0, 8 * p.countSize - (p.countSigned ? 1 : 0)) - 1;
        if (!(value >= 0 && value <= largest) || value != std::floor(value))
          invalid(path, std::to_string(line) + ": bad list length '" + word.substr(0, 40) +
                            "' in " + elementName(e, i));
        const auto n = static_cast<int64_t>(value);
        if (e.name == "face" && n < 3)
          invalid(path, std::to_string(line) + ": face " + std::to_string(i) + " has " +
                            std::to_string(n) + " vertices (at least 3 needed)");
        for (int64_t k = 0; k < n; ++k) {
          next(e, i);
          number(e, i);
        }
      }
    }
  }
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
      if (auto problem = core::coordinateProblem(v))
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

uint64_t checkReadableFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  // ENOTDIR, ELOOP, EACCES on a parent...: say why rather than "no such file".
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw core::IoError(path + ": cannot be opened (" + ec.message() + ")");
  if (!fs::exists(status)) throw core::IoError(path + ": no such file");
  if (fs::is_directory(status)) throw core::IoError(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw core::IoError(path + ": is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::IoError(path + ": cannot be opened for reading");
  const uint64_t size = fs::file_size(path, ec);
  if (ec) throw core::IoError(path + ": cannot read the file size");
  if (size == 0) throw core::InvalidMesh(path + ": the file is empty (0 bytes)");
  return size;
}

void validatePly(const std::string& path, uint64_t fileSize) {
  const std::string head = readPrefix(path, std::min<uint64_t>(fileSize, 1 << 20));
  if (head.rfind("ply", 0) != 0 || (head.size() > 3 && head[3] != '\n' && head[3] != '\r'))
    invalid(path, "not a PLY file: the first line must be 'ply'");
  size_t pos = 0;
  int lineNo = 0;
  bool ascii = false, bigEndian = false, haveFormat = false, ended = false;
  std::vector<PlyElement> elements;
  while (pos < head.size()) {
    size_t end = head.find('\n', pos);
    if (end == std::string::npos) break;
    std::string_view line(head.data() + pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (lineNo == 1) continue;
    auto words = splitWords(line);
    auto here = [&] { return std::to_string(lineNo) + ": "; };
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    if (words[0] == "end_header") {
      ended = true;
      break;
    }
    if (words[0] == "format") {
      if (words.size() < 2) invalid(path, here() + "incomplete format line");
      ascii = words[1] == "ascii";
      bigEndian = words[1] == "binary_big_endian";
      if (!ascii && !bigEndian && words[1] != "binary_little_endian")
        invalid(path, here() + "unknown PLY format '" + std::string(words[1]) + "'");
      haveFormat = true;
    } else if (words[0] == "element") {
      PlyElement e;
      if (words.size() != 3 || !parseCount(words[2], e.count))
        invalid(path, here() + "expected 'element NAME COUNT'");
      e.name = std::string(words[1]);
      e.line = lineNo;
      if (e.count > static_cast<uint64_t>(std::numeric_limits<int>::max()))
        invalid(path, here() + "element '" + e.name + "' claims " + std::to_string(e.count) +
                          " entries, more than a mesh can hold");
      elements.push_back(e);
    } else if (words[0] == "property") {
      if (elements.empty()) invalid(path, here() + "property before any element");
      PlyProperty p;
      bool isSigned = false, isInteger = false;
      if (words.size() == 5 && words[1] == "list") {
        p.countSize = plyTypeSize(words[2], p.countSigned, isInteger);
        if (p.countSize == 0 || !isInteger)
          invalid(path, here() + "bad list count type '" + std::string(words[2]) + "'");
        p.size = plyTypeSize(words[3], isSigned, p.integer);
        p.name = std::string(words[4]);
      } else if (words.size() == 3) {
        p.size = plyTypeSize(words[1], isSigned, p.integer);
        p.name = std::string(words[2]);
      } else {
        invalid(path, here() + "expected 'property TYPE NAME' or 'property list T T NAME'");
      }
      if (p.size == 0) invalid(path, here() + "unknown property type");
      elements.back().properties.push_back(p);
    } else {
      invalid(path, here() + "unexpected header line '" + std::string(line.substr(0, 40)) + "'");
    }
  }
  if (!ended) invalid(path, "the PLY header has no end_header line");
  if (!haveFormat) invalid(path, "the PLY header has no format line");
  const PlyElement* vertex = nullptr;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertex = &e;
  if (!vertex) invalid(path, "the PLY header declares no vertex element");
  for (const char* axis : {"x", "y", "z"})
    if (std::none_of(vertex->properties.begin(), vertex->properties.end(),
                     [&](const PlyProperty& p) { return p.name == axis && p.countSize == 0; }))
      invalid(path, std::string("the vertex element has no '") + axis + "' property");
  // Lower bound on the body size before walking it: a claim the file cannot hold is named here.
  const uint64_t body = fileSize - pos;
  for (const PlyElement& e : elements) {
    uint64_t minRow = 0;
    for (const PlyProperty& p : e.properties)
      minRow += ascii ? 2 : static_cast<uint64_t>(p.countSize ? p.countSize : p.size);
    if (minRow > 0 && e.count > body / minRow)
      invalid(path, std::to_string(e.line) + ": the header claims " + std::to_string(e.count) +
                        " '" + e.name + "' entries, but the " + std::to_string(body) +
                        " bytes after the header can hold at most " +
                        std::to_string(body / minRow));
  }
  if (ascii)
    walkAsciiPly(path, elements, pos, lineNo);
  else
    walkBinaryPly(path, elements, pos, bigEndian);
}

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

bool validateStl(const std::string& path, uint64_t fileSize) {
  const std::string head = readPrefix(path, std::min<uint64_t>(fileSize, 512));
  if (fileSize >= 84) {
    uint32_t count = 0;
    const auto* b = reinterpret_cast<const unsigned char*>(head.data()) + 80;
    count = uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
    if (84 + 50 * uint64_t{count} == fileSize) {
      if (count == 0) invalid(path, "the binary STL file has no triangles");
      return true;
    }
    const size_t first = head.find_first_not_of(" \t\r\n");
    if (first == std::string::npos || head.compare(first, 5, "solid") != 0 ||
        head.find('\0') != std::string::npos)
      invalid(path, "not an STL file: the binary header claims " + std::to_string(count) +
                        " triangles (84 + 50 * " + std::to_string(count) + " = " +
                        std::to_string(84 + 50 * uint64_t{count}) + " bytes), but the file has " +
                        std::to_string(fileSize) + " bytes, and it does not start with 'solid'");
    return false;
  }
  const size_t first = head.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || head.compare(first, 5, "solid") != 0)
    invalid(path, "not an STL file: too short for binary STL (" + std::to_string(fileSize) +
                      " bytes) and it does not start with 'solid'");
  return false;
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

}  // namespace meshwire::vtk
