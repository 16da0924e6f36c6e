// Region of a closed feature: hand-counted triangles on a grid, the two halves of a sphere,
// and the loops that do not separate (a slit, a torus meridian).
#include "core/region/region_cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include "core/mesh/errors.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

constexpr int kN = 8;
VertexId gridId(int i, int j) { return j * (kN + 1) + i; }

// Boundary of the square [a, b]^2 of grid vertices, counter-clockwise.
std::vector<VertexId> squareLoop(int a, int b) {
  std::vector<VertexId> loop;
  for (int i = a; i < b; ++i) loop.push_back(gridId(i, a));
  for (int j = a; j < b; ++j) loop.push_back(gridId(b, j));
  for (int i = b; i > a; --i) loop.push_back(gridId(i, b));
  for (int j = b; j > a; --j) loop.push_back(gridId(a, j));
  return loop;
}

std::vector<int> trianglesWithCentroidIn(const Mesh& mesh, double lo, double hi) {
  std::vector<int> out;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangle(f);
    const Vec3 c = (mesh.point(t[0]) + mesh.point(t[1]) + mesh.point(t[2])) / 3.0;
    if (c.x() > lo && c.x() < hi && c.y() > lo && c.y() < hi) out.push_back(f);
  }
  return out;
}

std::vector<int> complementOf(const Mesh& mesh, const std::vector<int>& faces) {
  std::vector<int> out;
  for (int f = 0; f < mesh.triangleCount(); ++f)
    if (!std::binary_search(faces.begin(), faces.end(), f)) out.push_back(f);
  return out;
}

TEST(RegionInside, SquareLoopOnAGridCutsOutItsCells) {
  for (bool alternate : {false, true}) {
    const Mesh mesh(test::grid(kN, kN, alternate));
    const auto loop = squareLoop(2, 5);
    ASSERT_EQ(loop.size(), 12u);
    const RegionResult in = regionInside(mesh, loop, gridId(3, 4));
    ASSERT_TRUE(in.ok()) << in.error;
    EXPECT_EQ(in.triangles.size(), 18u);  // 3 x 3 cells, two triangles each
    EXPECT_EQ(in.triangles, trianglesWithCentroidIn(mesh, 2.0, 5.0));

    const RegionResult out = regionInside(mesh, loop, gridId(0, 7));
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.triangles.size(), 128u - 18u);
    EXPECT_EQ(out.triangles, complementOf(mesh, in.triangles));

    // Repeating the first vertex at the end, or walking the loop the other way: same region.
    auto repeated = loop;
    repeated.push_back(loop.front());
    EXPECT_EQ(regionInside(mesh, repeated, gridId(3, 4)).triangles, in.triangles);
    auto reversed = loop;
    std::reverse(reversed.begin(), reversed.end());
    EXPECT_EQ(regionInside(mesh, reversed, gridId(4, 3)).triangles, in.triangles);
  }
}

TEST(RegionInside, LoopThroughTheBoundaryStillSeparates) {
  // A U through the open border: x = 2 and x = 5 up to y = 3, closed along the bottom edge.
  const Mesh mesh(test::grid(kN, kN));
  std::vector<VertexId> loop;
  for (int j = 0; j < 3; ++j) loop.push_back(gridId(2, j));
  for (int i = 2; i < 5; ++i) loop.push_back(gridId(i, 3));
  for (int j = 3; j > 0; --j) loop.push_back(gridId(5, j));
  for (int i = 5; i > 2; --i) loop.push_back(gridId(i, 0));
  const RegionResult in = regionInside(mesh, loop, gridId(3, 1));
  ASSERT_TRUE(in.ok()) << in.error;
  EXPECT_EQ(in.triangles.size(), 18u);
}

TEST(RegionInside, InsideOnTheLoopIsReported) {
  const Mesh mesh(test::grid(kN, kN));
  const RegionResult r = regionInside(mesh, squareLoop(2, 5), gridId(5, 3));
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.triangles.empty());
  EXPECT_NE(r.error.find("lies on the closed feature"), std::string::npos) << r.error;
}

TEST(RegionInside, SlitDoesNotSeparate) {
  // An open curve closed by walking back along itself: a loop of edges that cuts nothing off.
  const Mesh mesh(test::grid(kN, kN));
  const std::vector<VertexId> slit{gridId(2, 4), gridId(3, 4), gridId(4, 4),
                                   gridId(5, 4), gridId(4, 4), gridId(3, 4)};
  const RegionResult r = regionInside(mesh, slit, gridId(0, 0));
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.triangles.empty());
  EXPECT_NE(r.error.find("does not separate the mesh"), std::string::npos) << r.error;
}

TEST(RegionInside, NonAdjacentLoopVerticesThrow) {
  const Mesh mesh(test::grid(kN, kN));
  EXPECT_THROW(regionInside(mesh, {gridId(0, 0), gridId(3, 0), gridId(3, 3)}, gridId(6, 6)),
               InvalidArgument);
  EXPECT_THROW(regionInside(mesh, squareLoop(2, 5), 10000), InvalidArgument);
}

// Torus with nu x nv quads split in two; vertex (i, j): i around the axis, j around the tube.
MeshGeometry torus(int nu, int nv) {
  MeshGeometry g;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      g.points.emplace_back((3 + std::cos(v)) * std::cos(u), (3 + std::cos(v)) * std::sin(u),
                            std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      g.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      g.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return g;
}

TEST(RegionInside, TorusMeridianDoesNotSeparateButAOneRingDoes) {
  const int nu = 16, nv = 8;
  const Mesh mesh(torus(nu, nv));
  ASSERT_EQ(mesh.boundaryEdgeCount(), 0);
  std::vector<VertexId> meridian;
  for (int j = 0; j < nv; ++j) meridian.push_back(0 * nv + j);
  const RegionResult r = regionInside(mesh, meridian, 5 * nv + 2);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error.find("does not separate the mesh"), std::string::npos) << r.error;

  // The link of a vertex (its one-ring, in order) cuts off exactly the triangles around it.
  const VertexId centre = 5 * nv + 2;
  std::vector<VertexId> ring(mesh.neighbors(centre).begin(), mesh.neighbors(centre).end());
  const RegionResult small = regionInside(mesh, ring, centre);
  ASSERT_TRUE(small.ok()) << small.error;
  std::vector<int> expected(mesh.ringFaces(centre).begin(), mesh.ringFaces(centre).end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(small.triangles, expected);
  const RegionResult rest = regionInside(mesh, ring, 12 * nv + 6);
  ASSERT_TRUE(rest.ok()) << rest.error;
  EXPECT_EQ(rest.triangles.size() + expected.size(), static_cast<size_t>(mesh.triangleCount()));
}

TEST(RegionInside, EquatorLikeLoopSplitsTheSphere) {
  const Mesh mesh(test::icosphere(1.0, 3));
  VertexId north = 0, south = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (mesh.point(v).z() > mesh.point(north).z()) north = v;
    if (mesh.point(v).z() < mesh.point(south).z()) south = v;
  }
  // Hop distance from the north pole; the cap is every triangle touching a vertex closer than
  // `radius` hops, and its border (ground truth) is walked into the loop.
  std::vector<int> hops(mesh.vertexCount(), -1);
  std::queue<VertexId> q;
  hops[north] = 0;
  q.push(north);
  while (!q.empty()) {
    const VertexId v = q.front();
    q.pop();
    for (VertexId u : mesh.neighbors(v))
      if (hops[u] < 0) {
        hops[u] = hops[v] + 1;
        q.push(u);
      }
  }
  const int radius = hops[south] / 2;
  std::vector<int> cap;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangle(f);
    if (std::min({hops[t[0]], hops[t[1]], hops[t[2]]}) < radius) cap.push_back(f);
  }
  std::vector<uint8_t> inCap(mesh.triangleCount(), 0);
  for (int f : cap) inCap[f] = 1;
  // Border edges: one cap triangle on one side, a non-cap triangle on the other.
  std::map<VertexId, std::vector<VertexId>> border;
  for (int f : cap) {
    const Triangle& t = mesh.triangle(f);
    for (int k = 0; k < 3; ++k) {
      const VertexId a = t[k], b = t[(k + 1) % 3];
      for (int g : mesh.ringFaces(a)) {
        const Triangle& s = mesh.triangle(g);
        if (g != f && !inCap[g] && (s[0] == b || s[1] == b || s[2] == b)) {
          border[a].push_back(b);
          border[b].push_back(a);
        }
      }
    }
  }
  for (const auto& [v, nbrs] : border) ASSERT_EQ(nbrs.size(), 2u) << "border is not simple";
  std::vector<VertexId> loop{border.begin()->first};
  VertexId prev = -1;
  while (true) {
    const auto& nbrs = border[loop.back()];
    const VertexId next = nbrs[0] != prev ? nbrs[0] : nbrs[1];
    if (next == loop.front()) break;
    prev = loop.back();
    loop.push_back(next);
  }
  ASSERT_EQ(loop.size(), border.size());

  const RegionResult top = regionInside(mesh, loop, north);
  const RegionResult bottom = regionInside(mesh, loop, south);
  ASSERT_TRUE(top.ok()) << top.error;
  ASSERT_TRUE(bottom.ok()) << bottom.error;
  EXPECT_EQ(top.triangles, cap);
  EXPECT_EQ(bottom.triangles, complementOf(mesh, cap));
  EXPECT_EQ(top.triangles.size() + bottom.triangles.size(),
            static_cast<size_t>(mesh.triangleCount()));
  // Roughly halves: the loop is near the equator.
  EXPECT_GT(top.triangles.size(), mesh.triangleCount() / 4u);
  EXPECT_GT(bottom.triangles.size(), mesh.triangleCount() / 4u);
}

}  // namespace
}  // namespace meshwire::core
