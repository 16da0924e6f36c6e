// core/io's PLY and STL readers and the exact weld on hand-built files: every layout gives the
// hand-computed geometry, the merge keeps the smallest id, and the thread count changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/io/load_mesh.h"
#include "core/io/ply.h"
#include "core/io/stl.h"
#include "core/io/weld.h"
#include "core/mesh/errors.h"

namespace meshwire::core::io {
namespace {

template <typename T>
std::string bytesOf(T value, bool bigEndian = false) {
  std::string s(reinterpret_cast<const char*>(&value), sizeof(T));
  if (bigEndian) std::reverse(s.begin(), s.end());
  return s;
}

// A unit square as two triangles (0 1 2, 0 2 3), each vertex with a colour, in a PLY body.
std::string squarePly(const std::string& format) {
  const bool big = format == "binary_big_endian";
  std::string s = "ply\nformat " + format +
                  " 1.0\ncomment hand-built\nelement vertex 4\nproperty float x\n"
                  "property double y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                  "property uchar blue\nelement face 2\nproperty list uchar int vertex_indices\n"
                  "end_header\n";
  const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const int faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (int v = 0; v < 4; ++v) {
    if (format == "ascii") {
      s += std::to_string(xy[v][0]) + " " + std::to_string(xy[v][1]) + " 0.5 " +
           std::to_string(10 * v) + " " + std::to_string(20 * v) + " 255\n";
    } else {
      s += bytesOf(static_cast<float>(xy[v][0]), big) + bytesOf(xy[v][1], big) +
           bytesOf(0.5f, big) + static_cast<char>(10 * v) + static_cast<char>(20 * v) +
           static_cast<char>(255);
    }
  }
  for (const auto& f : faces) {
    if (format == "ascii") {
      s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
           "\n";
    } else {
      s += static_cast<char>(3);
      for (int id : f) s += bytesOf(static_cast<int32_t>(id), big);
    }
  }
  return s;
}

TEST(NativePly, EveryFormatGivesTheSquareAndItsColours) {
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    const FileGeometry g = parsePly("square.ply", squarePly(format));
    ASSERT_EQ(g.points.size(), 4u);
    EXPECT_EQ(g.points[2], Vec3(1, 1, 0.5));
    EXPECT_EQ(g.points[3], Vec3(0, 1, 0.5));
    ASSERT_EQ(g.triangles.size(), 2u);
    EXPECT_EQ(g.triangles[1], (Triangle{0, 2, 3}));
    ASSERT_EQ(g.colors.size(), 4u);
    EXPECT_EQ(g.colors[3], (std::array<uint8_t, 3>{30, 60, 255}));
  }
}

TEST(NativePly, PolygonsAreFanTriangulatedAndOtherElementsSkipped) {
  // A quad face, an extra list property before the ids, and an element between vertex and face.
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float "
      "y\nproperty float z\nelement edge 1\nproperty int a\nproperty int b\nelement face 1\n"
      "property list uchar float texcoord\nproperty list ushort uint vertex_indices\nend_header\n";
  for (int v = 0; v < 4; ++v) s += bytesOf(float(v & 1)) + bytesOf(float(v >> 1)) + bytesOf(0.0f);
  s += bytesOf(int32_t{0}) + bytesOf(int32_t{1});
  s += static_cast<char>(2) + bytesOf(0.25f) + bytesOf(0.75f);
  s += bytesOf(uint16_t{4});
  for (uint32_t id : {0u, 1u, 3u, 2u}) s += bytesOf(id);
  const FileGeometry g = parsePly("quad.ply", s);
  ASSERT_EQ(g.triangles.size(), 2u);
  EXPECT_EQ(g.triangles[0], (Triangle{0, 1, 3}));
  EXPECT_EQ(g.triangles[1], (Triangle{0, 3, 2}));
  EXPECT_TRUE(g.colors.empty());
}

void expectMessage(const std::function<void()>& read, const std::vector<std::string>& parts) {
  try {
    read();
    ADD_FAILURE() << "accepted";
  } catch (const InvalidMesh& e) {
    for (const auto& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "'" << p << "' in " << e.what();
  }
}

TEST(NativePly, BigEndianProblemsNameTheElement) {
  const std::string good = squarePly("binary_big_endian");
  // The last id of face 1 is 3; make it 9 (big-endian int32: the last byte).
  std::string range = good;
  range.back() = 9;
  expectMessage([&] { parsePly("range.ply", range); }, {"range.ply: face 1 refers to vertex 9"});
  expectMessage([&] { parsePly("cut.ply", good.substr(0, good.size() - 2)); },
                {"ends inside element 'face' number 1"});
  // Vertex 1's x (bytes 0..3 of its 19-byte row) set to a big-endian NaN.
  std::string nan = good;
  const size_t row1 = good.find("end_header\n") + 11 + 19;
  nan.replace(row1, 4, bytesOf(std::numeric_limits<float>::quiet_NaN(), true));
  expectMessage([&] { parsePly("nan.ply", nan); }, {"vertex 1 has a non-finite coordinate"});
}

// Binary STL of the given corner triples.
std::string binaryStl(const std::vector<std::array<float, 9>>& facets) {
  std::string s(80, ' ');
  s += bytesOf(static_cast<uint32_t>(facets.size()));
  for (const auto& f : facets) {
    for (int k = 0; k < 3; ++k) s += bytesOf(0.0f);
    for (float x : f) s += bytesOf(x);
    s += std::string(2, '\0');
  }
  return s;
}

TEST(NativeStl, CornersAreWeldedInOrderOfFirstAppearance) {
  // Two triangles sharing an edge (-0 and +0 are one position), then a degenerate one whose
  // point is kept (as vtkSTLReader keeps it) though its triangle is dropped later.
  const std::vector<std::array<float, 9>> facets = {
      {0, 0, 0, 1, 0, 0, 0, 1, 0}, {-0.0f, 1, 0, 1, 0, 0, 1, 1, 0}, {5, 5, 5, 5, 5, 5, 5, 5, 5}};
  for (const std::string& bytes :
       {binaryStl(facets),
        std::string("solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 "
                    "0\n   vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n outer loop\n"
                    "vertex -0 1 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\nfacet normal 0 "
                    "0 0\nouter loop\nvertex 5 5 5\nvertex 5 5 5\nvertex 5 5 5\nendloop\nendfacet\n"
                    "endsolid s\n")}) {
    const FileGeometry g = parseStl("two.stl", bytes);
    EXPECT_TRUE(g.pointsDistinct);
    ASSERT_EQ(g.points.size(), 5u);
    EXPECT_EQ(g.points[3], Vec3(1, 1, 0));
    EXPECT_EQ(g.points[4], Vec3(5, 5, 5));
    ASSERT_EQ(g.triangles.size(), 3u);
    EXPECT_EQ(g.triangles[1], (Triangle{2, 1, 3}));
    EXPECT_EQ(g.triangles[2], (Triangle{4, 4, 4}));
    const LoadedMesh loaded = buildLoadedMesh("two.stl", g, true);
    EXPECT_EQ(loaded.mesh.triangleCount(), 2);
    EXPECT_EQ(loaded.mesh.vertexCount(), 5);
    EXPECT_EQ(loaded.mesh.isolatedVertexCount(), 1);
    for (int64_t i = 0; i < 5; ++i) EXPECT_EQ(loaded.toFileId(*loaded.toVertex(i)), i);
  }
}

TEST(NativeStl, AsciiProblemsNameTheLineAndFacet) {
  expectMessage(
      [] { parseStl("a.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"); },
      {"a.stl: line 4: the file ends inside facet 0"});
  expectMessage(
      [] {
        parseStl("b.stl",
                 "solid b\nfacet normal 0 0 1\nloop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n");
      },
      {"line 3: expected 'outer' in facet 0, found 'loop'"});
}

TEST(Weld, SameResultOnOneThreadAndTwo) {
  // 200k points on a coarse lattice, so about a third repeat an earlier one.
  std::vector<Vec3> points;
  uint32_t state = 12345;
  for (int i = 0; i < 200000; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      state = state * 1664525u + 1013904223u;
      p[k] = static_cast<double>((state >> 8) % 40) * 0.25 - (k == 0 ? 0.0 : 5.0);
    }
    points.push_back(p);
  }
  setenv("MESHWIRE_THREADS", "1", 1);
  const WeldResult one = weldExact(std::span<const Vec3>(points), points.size());
  setenv("MESHWIRE_THREADS", "2", 1);
  const WeldResult two = weldExact(std::span<const Vec3>(points), 16);
  unsetenv("MESHWIRE_THREADS");
  EXPECT_EQ(one.idOf, two.idOf);
  EXPECT_EQ(one.firstOf, two.firstOf);
  // Against the definition: the first index of each position, ids in order of first appearance.
  std::vector<int> firstOf;
  std::map<std::array<double, 3>, int> seen;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const std::array<double, 3> key{points[i].x(), points[i].y() + 0.0, points[i].z() + 0.0};
    auto [it, inserted] = seen.emplace(key, static_cast<int>(firstOf.size()));
    if (inserted) firstOf.push_back(i);
    ASSERT_EQ(one.idOf[i], it->second) << i;
  }
  EXPECT_EQ(one.firstOf, firstOf);
}

}  // namespace
}  // namespace meshwire::core::io
