// summarizeMesh (the figures of `info` without the full build) against Mesh's own figures, bit
// for bit, and against analytic counts, on consistent meshes (one pass) and flipped ones (the
// full build behind it).
#include "core/mesh/mesh_summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "core/mesh/errors.h"
#include "core/mesh/mesh.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// The summary equals the full mesh's figures exactly (the mean edge length to the bit).
MeshSummary expectSameAsMesh(const MeshGeometry& geometry) {
  const MeshSummary full = summaryOf(Mesh(geometry));
  const MeshSummary s = summarizeMesh(geometry);
  EXPECT_EQ(s.vertices, full.vertices);
  EXPECT_EQ(s.triangles, full.triangles);
  EXPECT_EQ(s.edges, full.edges);
  EXPECT_EQ(s.boundaryEdges, full.boundaryEdges);
  EXPECT_EQ(s.nonManifoldEdges, full.nonManifoldEdges);
  EXPECT_EQ(s.components, full.components);
  EXPECT_EQ(s.isolatedVertices, full.isolatedVertices);
  EXPECT_EQ(s.meanEdgeLength, full.meanEdgeLength);  // same rounding: same summation order
  EXPECT_EQ(s.bbox.min, full.bbox.min);
  EXPECT_EQ(s.bbox.max, full.bbox.max);
  EXPECT_EQ(s.flippedFaces, full.flippedFaces);
  return s;
}

// Triangles shuffled and their corners rotated (orientation kept), so ring walks start at
// arbitrary faces and corners.
MeshGeometry shuffled(MeshGeometry g, unsigned seed) {
  std::mt19937 rng(seed);
  std::shuffle(g.triangles.begin(), g.triangles.end(), rng);
  for (Triangle& t : g.triangles) std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
  return g;
}

TEST(MeshSummary, ClosedSphereInOnePass) {
  // 10 * 4^5 + 2 vertices: past parallelFor's split and the summary's 16384-vertex blocks.
  const MeshGeometry g = shuffled(test::icosphere(1.0, 5), 7);
  const MeshSummary s = expectSameAsMesh(g);
  EXPECT_FALSE(s.fromFullMesh);
  EXPECT_EQ(s.vertices, 10242);
  EXPECT_EQ(s.triangles, 20480);
  EXPECT_EQ(s.edges, 3 * 20480 / 2);
  EXPECT_EQ(s.vertices - s.edges + s.triangles, 2);  // Euler: a sphere
  EXPECT_EQ(s.boundaryEdges, 0);
  EXPECT_EQ(s.nonManifoldEdges, 0);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.flippedFaces, 0);
}

TEST(MeshSummary, GridBoundaryAndComponents) {
  MeshGeometry g = test::grid(150, 120, true);
  // A second, disjoint grid and two isolated points.
  const MeshGeometry other = test::grid(3, 2);
  const int base = static_cast<int>(g.points.size());
  for (const Vec3& p : other.points) g.points.push_back(p + Vec3(0, 0, 5));
  for (const Triangle& t : other.triangles)
    g.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  g.points.push_back(Vec3(-1, -1, -1));
  g.points.push_back(Vec3(9, 9, 9));
  const MeshSummary s = expectSameAsMesh(shuffled(g, 3));
  EXPECT_FALSE(s.fromFullMesh);
  EXPECT_EQ(s.boundaryEdges, 2 * (150 + 120) + 2 * (3 + 2));
  EXPECT_EQ(s.components, 2);
  EXPECT_EQ(s.isolatedVertices, 2);
  EXPECT_EQ(s.bbox.min, Vec3(-1, -1, -1));
  EXPECT_EQ(s.bbox.max, Vec3(150, 120, 9));
  // Unit grid edges and diagonals of length sqrt 2: one diagonal per cell.
  const int cells = 150 * 120 + 3 * 2;
  EXPECT_NEAR(s.meanEdgeLength * s.edges, (s.edges - cells) + cells * std::sqrt(2.0), 1e-6);
}

TEST(MeshSummary, FinBowtieAndLargeFanInOnePass) {
  MeshGeometry g = test::grid(40, 30, true);
  auto add = [&](const Vec3& p) {
    g.points.push_back(p);
    return static_cast<int>(g.points.size()) - 1;
  };
  const MeshGeometry fan = test::fan(40, 1.0, 0.2);  // a ring past the linear-scan limit of 16
  const int base = static_cast<int>(g.points.size());
  for (const Vec3& p : fan.points) add(p + Vec3(200, 0, 0));
  for (const Triangle& t : fan.triangles)
    g.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const Triangle first = g.triangles[0];
  // Two fins against face 0's first edge (a grid boundary edge): three faces on it.
  g.triangles.push_back({first[1], first[0], add(Vec3(0.3, 0.3, 1.0))});
  g.triangles.push_back({first[1], first[0], add(Vec3(0.3, 0.3, -1.0))});
  const int hub = add(Vec3(300, 0, 0));  // a bowtie at hub
  const int a = add(Vec3(301, 0, 0)), b = add(Vec3(301, 1, 0));
  const int c = add(Vec3(299, 0, 0)), d = add(Vec3(299, 1, 0));
  g.triangles.push_back({hub, a, b});
  g.triangles.push_back({hub, c, d});
  const MeshSummary s = expectSameAsMesh(g);
  EXPECT_FALSE(s.fromFullMesh);
  EXPECT_EQ(s.nonManifoldEdges, 1);
  EXPECT_EQ(s.components, 3);  // grid with fin, fan, bowtie
}

TEST(MeshSummary, FlippedFacesGoThroughTheFullMesh) {
  MeshGeometry g = test::icosphere(2.0, 4);
  for (size_t f = 0; f < g.triangles.size(); f += 7)
    std::swap(g.triangles[f][1], g.triangles[f][2]);
  const MeshSummary s = expectSameAsMesh(g);
  EXPECT_TRUE(s.fromFullMesh);
  EXPECT_GT(s.flippedFaces, 0);
}

TEST(MeshSummary, SameErrorsAsMesh) {
  MeshGeometry g = test::grid(4, 4);
  g.triangles[5][1] = 999;
  std::string expected;
  try {
    Mesh{MeshGeometry(g)};
  } catch (const InvalidMesh& e) {
    expected = e.what();
  }
  ASSERT_FALSE(expected.empty());
  try {
    summarizeMesh(g);
    FAIL() << "no error";
  } catch (const InvalidMesh& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

}  // namespace
}  // namespace meshwire::core
