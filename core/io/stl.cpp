// STL: binary facets are decoded in parallel straight from the mapping; ASCII is one pass over
// its words. Both give the corners as floats, which weldExact turns into shared vertices.
#include "core/io/stl.h"

#include <array>
#include <atomic>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/io/file_checks.h"
#include "core/io/weld.h"
#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core::io {
namespace {

using Corner = std::array<float, 3>;

[[noreturn]] void invalid(const std::string& path, const std::string& what) {
  throw InvalidMesh(path + ": " + what);
}

bool startsWithSolid(std::string_view head) {
  const size_t first = head.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && head.substr(first, 5) == "solid";
}

std::string cornerName(size_t c) {
  return "vertex " + std::to_string(c % 3) + " of facet " + std::to_string(c / 3);
}

std::vector<Corner> binaryCorners(const std::string& path, std::string_view bytes, uint32_t count) {
  std::vector<Corner> corners;
  assignLarge(corners, size_t{3} * count);
  std::atomic<int64_t> bad{std::numeric_limits<int64_t>::max()};
  parallelFor(static_cast<int>(count), [&](int b, int e) {
    for (int f = b; f < e; ++f) {
      // 12 bytes of normal, then three corners of three little-endian floats.
      const char* r = bytes.data() + 84 + size_t{50} * f + 12;
      for (int k = 0; k < 3; ++k) {
        Corner& c = corners[size_t{3} * f + k];
        for (int a = 0; a < 3; ++a) {
          uint32_t raw;
          std::memcpy(&raw, r + 12 * k + 4 * a, 4);
          if constexpr (std::endian::native == std::endian::big) raw = __builtin_bswap32(raw);
          c[a] = std::bit_cast<float>(raw);
        }
        if (pointProblem(c)) {
          int64_t current = bad.load(std::memory_order_relaxed);
          const int64_t at = 3 * int64_t{f} + k;
          while (at < current && !bad.compare_exchange_weak(current, at)) {
          }
        }
      }
    }
  });
  if (const int64_t c = bad.load(); c != std::numeric_limits<int64_t>::max())
    invalid(path, cornerName(static_cast<size_t>(c)) + " has " +
                      *pointProblem(corners[static_cast<size_t>(c)]));
  return corners;
}

bool sameWord(std::string_view word, std::string_view keyword) {
  if (word.size() != keyword.size()) return false;
  for (size_t i = 0; i < word.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i]) return false;
  return true;
}

class AsciiStl {
 public:
  AsciiStl(const std::string& path, std::string_view bytes) : path_(path), bytes_(bytes) {}

  std::vector<Corner> read() {
    std::vector<Corner> corners;
    // ~250 bytes a facet in practice; the reserve is a guess, never a claim from the file.
    corners.reserve(bytes_.size() / 80);
    if (!next() || !sameWord(word_, "solid")) fail("expected 'solid', found '" + shown() + "'");
    skipLine();
    size_t facet = 0;
    while (next()) {
      if (sameWord(word_, "endsolid")) {
        skipLine();
        if (!next()) break;
        if (!sameWord(word_, "solid")) fail("expected 'solid' or the end, found '" + shown() + "'");
        skipLine();
        continue;
      }
      if (!sameWord(word_, "facet"))
        fail("expected 'facet' or 'endsolid', found '" + shown() + "'");
      skipLine();  // "normal nx ny nz": recomputed from the corners where needed
      expect("outer", facet);
      expect("loop", facet);
      for (int k = 0; k < 3; ++k) {
        if (!next()) fail("the file ends inside facet " + std::to_string(facet));
        if (!sameWord(word_, "vertex"))
          fail("facet " + std::to_string(facet) + " has " + std::to_string(k) +
               " vertices (at least 3 needed): expected 'vertex', found '" + shown() + "'");
        const int vertexLine = wordLine_;
        Corner c;
        for (int a = 0; a < 3; ++a) {
          if (!next() || wordLine_ != vertexLine)
            fail(vertexLine, "vertex " + std::to_string(k) + " of facet " + std::to_string(facet) +
                                 " has fewer than 3 coordinates");
          c[a] = number(k, facet);
        }
        if (auto problem = pointProblem(c); problem && firstBad_.empty())
          firstBad_ = "line " + std::to_string(vertexLine) + ": vertex " + std::to_string(k) +
                      " of facet " + std::to_string(facet) + " has " + *problem;
        corners.push_back(c);
      }
      expect("endloop", facet);
      expect("endfacet", facet);
      ++facet;
    }
    if (!firstBad_.empty()) invalid(path_, firstBad_);
    return corners;
  }

 private:
  // Problems are placed on the line of the last word read (at the end of the file too).
  [[noreturn]] void fail(const std::string& what) const { fail(wordLine_, what); }
  [[noreturn]] void fail(int line, const std::string& what) const {
    invalid(path_, "line " + std::to_string(line) + ": " + what);
  }
  std::string shown() const { return std::string(word_.substr(0, 40)); }
  bool next() {
    const size_t n = bytes_.size();
    while (pos_ < n && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= n) {
      word_ = {};
      return false;
    }
    const size_t start = pos_;
    while (pos_ < n && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    word_ = bytes_.substr(start, pos_ - start);
    wordLine_ = line_;
    return true;
  }
  void skipLine() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
  }
  void expect(std::string_view keyword, size_t facet) {
    if (!next()) fail("the file ends inside facet " + std::to_string(facet));
    if (!sameWord(word_, keyword))
      fail("expected '" + std::string(keyword) + "' in facet " + std::to_string(facet) +
           ", found '" + shown() + "'");
  }
  float number(int k, size_t facet) {
    float value = 0;
    auto [ptr, ec] = std::from_chars(word_.data(), word_.data() + word_.size(), value);
    const bool whole = ptr == word_.data() + word_.size();
    // Beyond float's range reads as infinite, as a float conversion gives.
    if (ec == std::errc::result_out_of_range && whole)
      return word_[0] == '-' ? -std::numeric_limits<float>::infinity()
                             : std::numeric_limits<float>::infinity();
    if (ec != std::errc() || !whole)
      fail("expected a number in vertex " + std::to_string(k) + " of facet " +
           std::to_string(facet) + ", found '" + shown() + "'");
    return value;
  }

  const std::string& path_;
  std::string_view bytes_;
  size_t pos_ = 0;
  int line_ = 1;
  int wordLine_ = 1;
  std::string_view word_;
  std::string firstBad_;
};

}  // namespace

FileGeometry parseStl(const std::string& path, std::string_view bytes) {
  const uint64_t size = bytes.size();
  if (size == 0) invalid(path, "the file is empty (0 bytes)");
  const std::string_view head = bytes.substr(0, std::min<size_t>(bytes.size(), 512));
  std::vector<Corner> corners;
  if (size >= 84) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + 80;
    const uint32_t count =
        uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
    if (84 + 50 * uint64_t{count} == size) {
      if (count == 0) invalid(path, "the binary STL file has no triangles");
      if (count > static_cast<uint32_t>(std::numeric_limits<int>::max() / 3))
        invalid(path, "the binary STL file claims " + std::to_string(count) +
                          " triangles, more than a mesh can hold");
      corners = binaryCorners(path, bytes, count);
    } else if (!startsWithSolid(head) || head.find('\0') != std::string_view::npos) {
      invalid(path, "not an STL file: the binary header claims " + std::to_string(count) +
                        " triangles (84 + 50 * " + std::to_string(count) + " = " +
                        std::to_string(84 + 50 * uint64_t{count}) + " bytes), but the file has " +
                        std::to_string(size) + " bytes, and it does not start with 'solid'");
    }
  } else if (!startsWithSolid(head)) {
    invalid(path, "not an STL file: too short for binary STL (" + std::to_string(size) +
                      " bytes) and it does not start with 'solid'");
  }
  if (corners.empty()) corners = AsciiStl(path, bytes).read();
  if (corners.empty()) invalid(path, "the file holds no vertices");

  // A closed mesh has about one vertex for every six corners; a fifth leaves slack.
  const WeldResult weld = weldExact(std::span<const Corner>(corners), corners.size() / 5);
  FileGeometry out;
  out.pointsDistinct = true;
  assignLarge(out.points, weld.firstOf.size(), Vec3::Zero().eval());
  parallelFor(static_cast<int>(weld.firstOf.size()), [&](int b, int e) {
    for (int j = b; j < e; ++j) {
      const Corner& c = corners[weld.firstOf[j]];
      out.points[j] = Vec3(c[0], c[1], c[2]);
    }
  });
  assignLarge(out.triangles, corners.size() / 3);
  parallelFor(static_cast<int>(out.triangles.size()), [&](int b, int e) {
    for (int f = b; f < e; ++f)
      out.triangles[f] = {weld.idOf[3 * f], weld.idOf[3 * f + 1], weld.idOf[3 * f + 2]};
  });
  return out;
}

FileGeometry readStl(const std::string& path) {
  checkReadableFile(path);
  const MappedFile file(path);
  return parseStl(path, file.bytes());
}

}  // namespace meshwire::core::io
