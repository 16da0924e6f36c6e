// PLY: header, then the body element by element. Rows of fixed size (vertices; faces whose
// lists all hold three ids, what scanners write) are decoded in parallel straight from the
// mapping; anything else is walked row by row. Problems are reported in the order a reader
// meets them: structure (truncation, list lengths) first, then coordinates, then indices.
#include "core/io/ply.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "core/io/file_checks.h"
#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core::io {
namespace {

enum class Type : uint8_t { kNone, kI8, kU8, kI16, kU16, kI32, kU32, kF32, kF64 };

Type parseType(std::string_view t) {
  if (t == "char" || t == "int8") return Type::kI8;
  if (t == "uchar" || t == "uint8") return Type::kU8;
  if (t == "short" || t == "int16") return Type::kI16;
  if (t == "ushort" || t == "uint16") return Type::kU16;
  if (t == "int" || t == "int32") return Type::kI32;
  if (t == "uint" || t == "uint32") return Type::kU32;
  if (t == "float" || t == "float32") return Type::kF32;
  if (t == "double" || t == "float64") return Type::kF64;
  return Type::kNone;
}

int sizeOf(Type t) {
  switch (t) {
    case Type::kI8:
    case Type::kU8:
      return 1;
    case Type::kI16:
    case Type::kU16:
      return 2;
    case Type::kI32:
    case Type::kU32:
    case Type::kF32:
      return 4;
    case Type::kF64:
      return 8;
    default:
      return 0;
  }
}
bool isInteger(Type t) { return t != Type::kF32 && t != Type::kF64; }
bool isSigned(Type t) { return t == Type::kI8 || t == Type::kI16 || t == Type::kI32; }

template <typename U>
U loadRaw(const char* p, bool swap) {
  U v;
  std::memcpy(&v, p, sizeof(U));
  if (swap) {
    if constexpr (sizeof(U) == 2) v = static_cast<U>(__builtin_bswap16(v));
    if constexpr (sizeof(U) == 4) v = __builtin_bswap32(v);
    if constexpr (sizeof(U) == 8) v = __builtin_bswap64(v);
  }
  return v;
}

// A binary value as double (coordinates, colours) or as a whole number (counts, ids).
double loadDouble(const char* p, Type t, bool swap) {
  switch (t) {
    case Type::kI8:
      return static_cast<int8_t>(*p);
    case Type::kU8:
      return static_cast<uint8_t>(*p);
    case Type::kI16:
      return static_cast<int16_t>(loadRaw<uint16_t>(p, swap));
    case Type::kU16:
      return loadRaw<uint16_t>(p, swap);
    case Type::kI32:
      return static_cast<int32_t>(loadRaw<uint32_t>(p, swap));
    case Type::kU32:
      return loadRaw<uint32_t>(p, swap);
    case Type::kF32:
      return std::bit_cast<float>(loadRaw<uint32_t>(p, swap));
    case Type::kF64:
      return std::bit_cast<double>(loadRaw<uint64_t>(p, swap));
    default:
      return 0.0;
  }
}
int64_t loadInteger(const char* p, Type t, bool swap) {
  switch (t) {
    case Type::kI8:
      return static_cast<int8_t>(*p);
    case Type::kU8:
      return static_cast<uint8_t>(*p);
    case Type::kI16:
      return static_cast<int16_t>(loadRaw<uint16_t>(p, swap));
    case Type::kU16:
      return loadRaw<uint16_t>(p, swap);
    case Type::kI32:
      return static_cast<int32_t>(loadRaw<uint32_t>(p, swap));
    case Type::kU32:
      return loadRaw<uint32_t>(p, swap);
    default: {
      // Float-typed ids: rare; anything that is not a plain whole number is out of range.
      const double d = loadDouble(p, t, swap);
      return std::isfinite(d) && std::abs(d) < 9.0e15 ? static_cast<int64_t>(d) : -1;
    }
  }
}

struct Property {
  std::string name;
  Type type = Type::kNone;       // scalar type, or the list's item type
  Type countType = Type::kNone;  // list: the count's type; kNone for a scalar
  bool list() const { return countType != Type::kNone; }
};

struct Element {
  std::string name;
  uint64_t count = 0;
  int line = 0;
  std::vector<Property> properties;
};

struct Header {
  bool ascii = false, bigEndian = false;
  std::vector<Element> elements;
  size_t bodyStart = 0;
  int lines = 0;  // the line number of end_header
};

[[noreturn]] void invalid(const std::string& path, const std::string& what) {
  throw InvalidMesh(path + ": " + what);
}

bool parseCount(std::string_view word, uint64_t& value) {
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && ptr == word.data() + word.size();
}

std::string elementName(const Element& e, uint64_t i) {
  return "element '" + e.name + "' number " + std::to_string(i) + " (of " +
         std::to_string(e.count) + ", declared on line " + std::to_string(e.line) + ")";
}

Header parseHeader(const std::string& path, std::string_view bytes) {
  // The header is text at the front; 1 MiB is far more than any real one needs.
  const std::string_view head = bytes.substr(0, std::min<size_t>(bytes.size(), 1 << 20));
  if (head.substr(0, 3) != "ply" || (head.size() > 3 && head[3] != '\n' && head[3] != '\r'))
    invalid(path, "not a PLY file: the first line must be 'ply'");
  Header h;
  size_t pos = 0;
  int lineNo = 0;
  bool haveFormat = false, ended = false;
  std::vector<std::string_view> words;
  while (pos < head.size()) {
    const size_t end = head.find('\n', pos);
    if (end == std::string_view::npos) break;
    const std::string_view line = head.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (lineNo == 1) continue;
    splitWords(line, words);
    auto here = [&] { return std::to_string(lineNo) + ": "; };
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    if (words[0] == "end_header") {
      ended = true;
      break;
    }
    if (words[0] == "format") {
      if (words.size() < 2) invalid(path, here() + "incomplete format line");
      h.ascii = words[1] == "ascii";
      h.bigEndian = words[1] == "binary_big_endian";
      if (!h.ascii && !h.bigEndian && words[1] != "binary_little_endian")
        invalid(path, here() + "unknown PLY format '" + std::string(words[1]) + "'");
      haveFormat = true;
    } else if (words[0] == "element") {
      Element e;
      if (words.size() != 3 || !parseCount(words[2], e.count))
        invalid(path, here() + "expected 'element NAME COUNT'");
      e.name = std::string(words[1]);
      e.line = lineNo;
      if (e.count > static_cast<uint64_t>(std::numeric_limits<int>::max()))
        invalid(path, here() + "element '" + e.name + "' claims " + std::to_string(e.count) +
                          " entries, more than a mesh can hold");
      h.elements.push_back(e);
    } else if (words[0] == "property") {
      if (h.elements.empty()) invalid(path, here() + "property before any element");
      Property p;
      if (words.size() == 5 && words[1] == "list") {
        p.countType = parseType(words[2]);
        if (p.countType == Type::kNone || !isInteger(p.countType))
          invalid(path, here() + "bad list count type '" + std::string(words[2]) + "'");
        p.type = parseType(words[3]);
        p.name = std::string(words[4]);
      } else if (words.size() == 3) {
        p.type = parseType(words[1]);
        p.name = std::string(words[2]);
      } else {
        invalid(path, here() + "expected 'property TYPE NAME' or 'property list T T NAME'");
      }
      if (p.type == Type::kNone) invalid(path, here() + "unknown property type");
      h.elements.back().properties.push_back(p);
    } else {
      invalid(path, here() + "unexpected header line '" + std::string(line.substr(0, 40)) + "'");
    }
  }
  if (!ended) invalid(path, "the PLY header has no end_header line");
  if (!haveFormat) invalid(path, "the PLY header has no format line");
  h.bodyStart = pos;
  h.lines = lineNo;
  return h;
}

// Which properties of the vertex and face elements the mesh uses.
struct Layout {
  int vertexElement = -1, faceElement = -1;
  int x = -1, y = -1, z = -1;  // property indices in the vertex element
  int rgb[3] = {-1, -1, -1};
  int indices = -1;  // the id list of the face element
};

Layout findLayout(const std::string& path, const Header& h) {
  Layout l;
  for (size_t i = 0; i < h.elements.size(); ++i) {
    if (h.elements[i].name == "vertex") l.vertexElement = static_cast<int>(i);
    if (h.elements[i].name == "face" && l.faceElement < 0) l.faceElement = static_cast<int>(i);
  }
  if (l.vertexElement < 0) invalid(path, "the PLY header declares no vertex element");
  const Element& v = h.elements[l.vertexElement];
  auto scalar = [&](const char* name) {
    for (size_t i = 0; i < v.properties.size(); ++i)
      if (v.properties[i].name == name && !v.properties[i].list()) return static_cast<int>(i);
    return -1;
  };
  l.x = scalar("x");
  l.y = scalar("y");
  l.z = scalar("z");
  for (const char* axis : {"x", "y", "z"})
    if (scalar(axis) < 0)
      invalid(path, std::string("the vertex element has no '") + axis + "' property");
  const char* plain[3] = {"red", "green", "blue"};
  const char* diffuse[3] = {"diffuse_red", "diffuse_green", "diffuse_blue"};
  for (int k = 0; k < 3; ++k)
    l.rgb[k] = scalar(plain[k]) >= 0 ? scalar(plain[k]) : scalar(diffuse[k]);
  if (l.rgb[0] < 0 || l.rgb[1] < 0 || l.rgb[2] < 0) l.rgb[0] = l.rgb[1] = l.rgb[2] = -1;
  if (l.faceElement >= 0) {
    const Element& f = h.elements[l.faceElement];
    for (size_t i = 0; i < f.properties.size(); ++i)
      if (f.properties[i].list() &&
          (f.properties[i].name == "vertex_indices" || f.properties[i].name == "vertex_index")) {
        l.indices = static_cast<int>(i);
        break;
      }
  }
  return l;
}

uint8_t toColour(double c, Type t) {
  // Integer channels are 0..255 already; float channels are taken as 0..1.
  const double v = isInteger(t) ? c : c * 255.0 + 0.5;
  // NaN fails both tests and becomes 0 (std::clamp would pass it through to the cast: UB).
  if (!(v > 0.0)) return 0;
  return v >= 255.0 ? 255 : static_cast<uint8_t>(v);
}

void atomicMin(std::atomic<int64_t>& a, int64_t v) {
  int64_t current = a.load(std::memory_order_relaxed);
  while (v < current && !a.compare_exchange_weak(current, v)) {
  }
}

constexpr int64_t kNone = std::numeric_limits<int64_t>::max();

// The first problems met, kept until the structure is known to be sound.
struct Problems {
  std::atomic<int64_t> badVertex{kNone};
  std::atomic<int64_t> badFace{kNone};
  std::string vertexWhat;  // "has a non-finite coordinate", with the ASCII line if known
  std::string faceWhat;
};

class BinaryBody {
 public:
  BinaryBody(const std::string& path, std::string_view bytes, const Header& h, const Layout& l,
             FileGeometry& out)
      : path_(path), bytes_(bytes), h_(h), l_(l), out_(out), swap_(h.bigEndian) {}

  void read() {
    size_t at = h_.bodyStart;
    for (size_t i = 0; i < h_.elements.size(); ++i) {
      const Element& e = h_.elements[i];
      const int ei = static_cast<int>(i);
      if (fixedRow(e)) {
        const size_t row = rowBytes(e, 0);
        if (row > 0 && (bytes_.size() - at) / row < e.count)
          invalid(path_, "the file ends inside " + elementName(e, (bytes_.size() - at) / row));
        if (ei == l_.vertexElement) decodeVertices(at, row);
        if (ei == l_.faceElement && l_.indices >= 0) decodeUniformFaces(e, at, row, -1);
        at += row * e.count;
      } else if (ei == l_.faceElement && l_.indices >= 0 && uniformTriangles(e, at)) {
        const size_t row = rowBytes(e, 3);
        decodeUniformFaces(e, at, row, listOffset(e));
        at += row * e.count;
      } else {
        at = walk(e, ei, at);
      }
    }
    throwRecorded();
  }

 private:
  static bool fixedRow(const Element& e) {
    return std::none_of(e.properties.begin(), e.properties.end(),
                        [](const Property& p) { return p.list(); });
  }
  // Row size when every list holds `items` items.
  static size_t rowBytes(const Element& e, int items) {
    size_t row = 0;
    for (const Property& p : e.properties)
      row += p.list() ? sizeOf(p.countType) + static_cast<size_t>(items) * sizeOf(p.type)
                      : sizeOf(p.type);
    return row;
  }
  size_t listOffset(const Element& e) const {
    size_t offset = 0;
    for (int i = 0; i < l_.indices; ++i) offset += sizeOf(e.properties[i].type);
    return offset;
  }
  // True when the element's only list is the id list and every row's count says 3 (checked in
  // parallel against the bytes): then rows have one size and decode like a table.
  bool uniformTriangles(const Element& e, size_t at) const {
    for (size_t i = 0; i < e.properties.size(); ++i)
      if (e.properties[i].list() && static_cast<int>(i) != l_.indices) return false;
    const size_t row = rowBytes(e, 3);
    if ((bytes_.size() - at) / row < e.count) return false;
    const size_t offset = listOffset(e);
    const Property& p = e.properties[l_.indices];
    std::atomic<bool> uniform{true};
    parallelFor(static_cast<int>(e.count), [&](int b, int end) {
      for (int f = b; f < end && uniform.load(std::memory_order_relaxed); ++f)
        if (loadInteger(bytes_.data() + at + f * row + offset, p.countType, swap_) != 3)
          uniform = false;
    });
    return uniform;
  }

  std::vector<size_t> vertexOffsets() const {
    const Element& e = h_.elements[l_.vertexElement];
    std::vector<size_t> offsets(e.properties.size());
    size_t at = 0;
    for (size_t i = 0; i < e.properties.size(); ++i) {
      offsets[i] = at;
      at += sizeOf(e.properties[i].type);
    }
    return offsets;
  }

  void decodeVertices(size_t at, size_t row) {
    const Element& e = h_.elements[l_.vertexElement];
    const std::vector<size_t> offsets = vertexOffsets();
    const int n = static_cast<int>(e.count);
    assignLarge(out_.points, e.count);
    const bool colours = l_.rgb[0] >= 0;
    if (colours) assignLarge(out_.colors, e.count);
    const int axes[3] = {l_.x, l_.y, l_.z};
    parallelFor(n, [&](int b, int end) {
      for (int v = b; v < end; ++v) {
        const char* r = bytes_.data() + at + static_cast<size_t>(v) * row;
        Vec3& p = out_.points[v];
        for (int k = 0; k < 3; ++k)
          p[k] = loadDouble(r + offsets[axes[k]], e.properties[axes[k]].type, swap_);
        if (pointProblem(p)) atomicMin(problems_.badVertex, v);
        if (colours)
          for (int k = 0; k < 3; ++k) {
            const Type t = e.properties[l_.rgb[k]].type;
            out_.colors[v][k] = toColour(loadDouble(r + offsets[l_.rgb[k]], t, swap_), t);
          }
      }
    });
  }

  // Rows of one size: `offset` is where the id list starts (-1: the face element has a
  // fixed row, so it holds no list and no faces).
  void decodeUniformFaces(const Element& e, size_t at, size_t row, int64_t offset) {
    if (offset < 0) return;
    const Property& p = e.properties[l_.indices];
    const int m = static_cast<int>(e.count);
    const int64_t nv = static_cast<int64_t>(h_.elements[l_.vertexElement].count);
    const size_t item = sizeOf(p.type), ids = static_cast<size_t>(offset) + sizeOf(p.countType);
    assignLarge(out_.triangles, e.count);
    parallelFor(m, [&](int b, int end) {
      for (int f = b; f < end; ++f) {
        const char* r = bytes_.data() + at + static_cast<size_t>(f) * row + ids;
        Triangle& t = out_.triangles[f];
        for (int k = 0; k < 3; ++k) {
          const int64_t id = loadInteger(r + k * item, p.type, swap_);
          if (id < 0 || id >= nv) {
            atomicMin(problems_.badFace, f);
            t[k] = 0;
          } else {
            t[k] = static_cast<int>(id);
          }
        }
      }
    });
    if (problems_.badFace.load() != kNone) {
      const int f = static_cast<int>(problems_.badFace.load());
      const char* r = bytes_.data() + at + static_cast<size_t>(f) * row + ids;
      for (int k = 0; k < 3; ++k)
        if (const int64_t id = loadInteger(r + k * item, p.type, swap_); id < 0 || id >= nv) {
          problems_.faceWhat = rangeMessage(f, id, nv);
          break;
        }
    }
  }

  static std::string rangeMessage(int64_t f, int64_t id, int64_t nv) {
    return "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
           ", but there are " + std::to_string(nv) + " vertices";
  }

  // Row by row: lists of any length, any layout.
  size_t walk(const Element& e, int ei, size_t at) {
    const bool isVertex = ei == l_.vertexElement;
    const bool isFace = ei == l_.faceElement;
    const int64_t nv = static_cast<int64_t>(h_.elements[l_.vertexElement].count);
    std::vector<int> polygon;
    if (isVertex) {
      out_.points.resize(e.count);
      if (l_.rgb[0] >= 0) out_.colors.resize(e.count);
    }
    const size_t size = bytes_.size();
    for (uint64_t i = 0; i < e.count; ++i) {
      Vec3 p = Vec3::Zero();
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const Property& prop = e.properties[k];
        if (!prop.list()) {
          const size_t s = sizeOf(prop.type);
          if (size - at < s) invalid(path_, "the file ends inside " + elementName(e, i));
          if (isVertex) {
            const double value = loadDouble(bytes_.data() + at, prop.type, swap_);
            const int ki = static_cast<int>(k);
            if (ki == l_.x) p[0] = value;
            if (ki == l_.y) p[1] = value;
            if (ki == l_.z) p[2] = value;
            for (int c = 0; c < 3; ++c)
              if (ki == l_.rgb[c]) out_.colors[i][c] = toColour(value, prop.type);
          }
          at += s;
          continue;
        }
        const size_t cs = sizeOf(prop.countType);
        if (size - at < cs) invalid(path_, "the file ends inside " + elementName(e, i));
        const int64_t n = loadInteger(bytes_.data() + at, prop.countType, swap_);
        at += cs;
        if (n < 0)
          invalid(path_, elementName(e, i) + " has a negative list length " + std::to_string(n));
        // Only the id list is a polygon: a face's texture-coordinate list may hold two.
        if (isFace && static_cast<int>(k) == l_.indices && n < 3)
          invalid(path_, "face " + std::to_string(i) + " has " + std::to_string(n) +
                             " vertices (at least 3 needed)");
        const size_t s = sizeOf(prop.type);
        if (static_cast<uint64_t>(n) > (size - at) / s)
          invalid(path_, "the file ends inside " + elementName(e, i));
        if (isFace && static_cast<int>(k) == l_.indices) {
          polygon.clear();
          for (int64_t j = 0; j < n; ++j) {
            const int64_t id = loadInteger(bytes_.data() + at + j * s, prop.type, swap_);
            if ((id < 0 || id >= nv) && problems_.badFace.load() == kNone) {
              problems_.badFace = static_cast<int64_t>(i);
              problems_.faceWhat = rangeMessage(static_cast<int64_t>(i), id, nv);
            }
            polygon.push_back(id < 0 || id >= nv ? 0 : static_cast<int>(id));
          }
          for (size_t j = 1; j + 1 < polygon.size(); ++j)
            out_.triangles.push_back({polygon[0], polygon[j], polygon[j + 1]});
        }
        at += static_cast<size_t>(n) * s;
      }
      if (isVertex) {
        out_.points[i] = p;
        if (pointProblem(p) && problems_.badVertex.load() == kNone)
          problems_.badVertex = static_cast<int64_t>(i);
      }
    }
    return at;
  }

  void throwRecorded() {
    if (const int64_t v = problems_.badVertex.load(); v != kNone)
      invalid(path_, "vertex " + std::to_string(v) + " has " + *pointProblem(out_.points[v]));
    if (problems_.badFace.load() != kNone) invalid(path_, problems_.faceWhat);
  }

  const std::string& path_;
  std::string_view bytes_;
  const Header& h_;
  const Layout& l_;
  FileGeometry& out_;
  bool swap_;
  Problems problems_;
};

// ASCII: one pass over the words, tracking lines for the messages.
class AsciiBody {
 public:
  AsciiBody(const std::string& path, std::string_view bytes, const Header& h, const Layout& l,
            FileGeometry& out)
      : path_(path),
        bytes_(bytes),
        h_(h),
        l_(l),
        out_(out),
        pos_(h.bodyStart),
        line_(h.lines + 1) {}

  void read() {
    const int64_t nv = static_cast<int64_t>(h_.elements[l_.vertexElement].count);
    std::vector<int> polygon;
    for (size_t ei = 0; ei < h_.elements.size(); ++ei) {
      const Element& e = h_.elements[ei];
      const bool isVertex = static_cast<int>(ei) == l_.vertexElement;
      const bool isFace = static_cast<int>(ei) == l_.faceElement;
      if (isVertex) {
        out_.points.resize(e.count);
        if (l_.rgb[0] >= 0) out_.colors.resize(e.count);
      }
      for (uint64_t i = 0; i < e.count; ++i) {
        Vec3 p = Vec3::Zero();
        int vertexLine = line_;
        for (size_t k = 0; k < e.properties.size(); ++k) {
          const Property& prop = e.properties[k];
          const int ki = static_cast<int>(k);
          double value = number(e, i);
          if (!prop.list()) {
            if (isVertex) {
              // The declared type: a float property holds a float, as a binary file would.
              if (prop.type == Type::kF32 && std::isfinite(value) &&
                  std::abs(value) <= std::numeric_limits<float>::max())
                value = static_cast<float>(value);
              if (ki == l_.x) p[0] = value, vertexLine = wordLine_;
              if (ki == l_.y) p[1] = value;
              if (ki == l_.z) p[2] = value;
              for (int c = 0; c < 3; ++c)
                if (ki == l_.rgb[c]) out_.colors[i][c] = toColour(value, prop.type);
            }
            continue;
          }
          // The length must be a whole number that fits the declared count type (255 for
          // uchar); checking the range before the cast keeps 3e64 from overflowing int64.
          const int bits = 8 * sizeOf(prop.countType) - (isSigned(prop.countType) ? 1 : 0);
          const double largest = std::ldexp(1.0, bits) - 1;
          if (!(value >= 0 && value <= largest) || value != std::floor(value))
            invalid(path_, std::to_string(wordLine_) + ": bad list length '" +
                               std::string(word_.substr(0, 40)) + "' in " + elementName(e, i));
          const auto n = static_cast<int64_t>(value);
          if (isFace && ki == l_.indices && n < 3)
            invalid(path_, std::to_string(wordLine_) + ": face " + std::to_string(i) + " has " +
                               std::to_string(n) + " vertices (at least 3 needed)");
          const bool ids = isFace && ki == l_.indices;
          polygon.clear();
          for (int64_t j = 0; j < n; ++j) {
            const double d = number(e, i);
            if (!ids) continue;
            const int64_t id =
                std::isfinite(d) && std::abs(d) < 9.0e15 ? static_cast<int64_t>(d) : -1;
            if ((id < 0 || id >= nv) && badFace_.empty())
              badFace_ = "face " + std::to_string(i) + " refers to vertex " + std::to_string(id) +
                         ", but there are " + std::to_string(nv) + " vertices";
            polygon.push_back(id < 0 || id >= nv ? 0 : static_cast<int>(id));
          }
          for (size_t j = 1; j + 1 < polygon.size(); ++j)
            out_.triangles.push_back({polygon[0], polygon[j], polygon[j + 1]});
        }
        if (isVertex) {
          out_.points[i] = p;
          if (auto problem = pointProblem(p); problem && badVertex_.empty())
            badVertex_ =
                std::to_string(vertexLine) + ": vertex " + std::to_string(i) + " has " + *problem;
        }
      }
    }
    if (!badVertex_.empty()) invalid(path_, badVertex_);
    if (!badFace_.empty()) invalid(path_, badFace_);
  }

 private:
  bool nextWord() {
    const size_t n = bytes_.size();
    while (pos_ < n && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= n) return false;
    const size_t start = pos_;
    while (pos_ < n && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    word_ = bytes_.substr(start, pos_ - start);
    wordLine_ = line_;
    return true;
  }
  double number(const Element& e, uint64_t i) {
    if (!nextWord()) invalid(path_, "the file ends inside " + elementName(e, i));
    double value = 0;
    auto [ptr, ec] = std::from_chars(word_.data(), word_.data() + word_.size(), value);
    // Out of range ("1e999") reads as infinite and is named as a coordinate problem.
    if (ec == std::errc::result_out_of_range && ptr == word_.data() + word_.size())
      return word_[0] == '-' ? -HUGE_VAL : HUGE_VAL;
    if (ec != std::errc() || ptr != word_.data() + word_.size())
      invalid(path_, std::to_string(wordLine_) + ": expected a number in " + elementName(e, i) +
                         ", found '" + std::string(word_.substr(0, 40)) + "'");
    return value;
  }

  const std::string& path_;
  std::string_view bytes_;
  const Header& h_;
  const Layout& l_;
  FileGeometry& out_;
  size_t pos_;
  int line_;
  std::string_view word_;
  int wordLine_ = 0;
  std::string badVertex_, badFace_;
};

}  // namespace

FileGeometry parsePly(const std::string& path, std::string_view bytes) {
  if (bytes.empty()) invalid(path, "the file is empty (0 bytes)");
  const Header h = parseHeader(path, bytes);
  const Layout l = findLayout(path, h);
  // Lower bound on the body size before anything is read or allocated: a claim the file
  // cannot hold is named here.
  const uint64_t body = bytes.size() - h.bodyStart;
  for (const Element& e : h.elements) {
    uint64_t minRow = 0;
    for (const Property& p : e.properties)
      minRow += h.ascii ? 2 : static_cast<uint64_t>(sizeOf(p.list() ? p.countType : p.type));
    if (minRow > 0 && e.count > body / minRow)
      invalid(path, std::to_string(e.line) + ": the header claims " + std::to_string(e.count) +
                        " '" + e.name + "' entries, but the " + std::to_string(body) +
                        " bytes after the header can hold at most " +
                        std::to_string(body / minRow));
  }
  FileGeometry out;
  if (h.ascii)
    AsciiBody(path, bytes, h, l, out).read();
  else
    BinaryBody(path, bytes, h, l, out).read();
  if (out.points.empty()) invalid(path, "the file holds no vertices");
  return out;
}

FileGeometry readPly(const std::string& path) {
  checkReadableFile(path);
  const MappedFile file(path);
  return parsePly(path, file.bytes());
}

}  // namespace meshwire::core::io
