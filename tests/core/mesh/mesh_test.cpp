// Mesh topology: CSR edges, CCW one-rings, orientation repair, boundaries, components.
#include "core/mesh/mesh.h"

#include <gtest/gtest.h>

#include <set>

#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

TEST(Mesh, IcosphereCountsAndEuler) {
  Mesh mesh(test::icosphere(1.0, 2));
  EXPECT_EQ(mesh.vertexCount(), 162);
  EXPECT_EQ(mesh.triangleCount(), 320);
  EXPECT_EQ(mesh.undirectedEdgeCount(), 480);
  EXPECT_EQ(mesh.vertexCount() - mesh.undirectedEdgeCount() + mesh.triangleCount(), 2);
  EXPECT_EQ(mesh.boundaryEdgeCount(), 0);
  EXPECT_EQ(mesh.nonManifoldEdgeCount(), 0);
  EXPECT_EQ(mesh.componentCount(), 1);
  EXPECT_EQ(mesh.flippedFaceCount(), 0);
}

TEST(Mesh, ReverseEdgesAndSources) {
  Mesh mesh(test::icosphere(1.0, 1));
  for (EdgeId e = 0; e < mesh.directedEdgeCount(); ++e) {
    const EdgeId r = mesh.reverseEdge(e);
    ASSERT_GE(r, 0);
    EXPECT_EQ(mesh.edgeSource(r), mesh.edgeTarget(e));
    EXPECT_EQ(mesh.edgeTarget(r), mesh.edgeSource(e));
    EXPECT_EQ(mesh.edgeFaceCount(e), 2);
  }
}

// Around an outward-oriented sphere vertex, consecutive CCW neighbours a, b satisfy
// ((a - v) x (b - v)) . n > 0 and each consecutive pair spans a face.
TEST(Mesh, OneRingsAreCounterClockwise) {
  Mesh mesh(test::icosphere(2.0, 2));
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    auto ring = mesh.neighbors(v);
    const int k = static_cast<int>(ring.size());
    ASSERT_GE(k, 5);
    for (int i = 0; i < k; ++i) {
      const Vec3 a = mesh.point(ring[i]) - mesh.point(v);
      const Vec3 b = mesh.point(ring[(i + 1) % k]) - mesh.point(v);
      EXPECT_GT(a.cross(b).dot(mesh.point(v)), 0.0) << "vertex " << v;
      EXPECT_TRUE(mesh.ringFaceLinked(v, i));
    }
  }
}

TEST(Mesh, FlippedFacesAreReoriented) {
  MeshGeometry g = test::icosphere(1.0, 1);
  for (size_t f = 0; f < g.triangles.size(); f += 3)
    std::swap(g.triangles[f][1], g.triangles[f][2]);
  Mesh mesh(g);
  EXPECT_GT(mesh.flippedFaceCount(), 0);
  // Every face normal now points the same way relative to the sphere: all outward or all inward.
  int outward = 0;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangle(f);
    const Vec3 c = (mesh.point(t[0]) + mesh.point(t[1]) + mesh.point(t[2])) / 3.0;
    if (mesh.faceNormals()[f].dot(c) > 0) ++outward;
  }
  EXPECT_TRUE(outward == 0 || outward == mesh.triangleCount()) << outward;
  EXPECT_TRUE(mesh.isComponentOrientable(0));
}

TEST(Mesh, GridBoundaryAndMeanEdgeLength) {
  Mesh mesh(test::grid(3, 2));
  // 4x3 vertices, 12 triangles; edges: 3*3 horizontal + 4*2 vertical + 6 diagonals = 23.
  EXPECT_EQ(mesh.vertexCount(), 12);
  EXPECT_EQ(mesh.undirectedEdgeCount(), 23);
  EXPECT_EQ(mesh.boundaryEdgeCount(), 10);
  EXPECT_NEAR(mesh.meanEdgeLength(), (17.0 + 6.0 * std::sqrt(2.0)) / 23.0, 1e-12);
  EXPECT_TRUE(mesh.isBoundaryVertex(0));
  EXPECT_FALSE(mesh.isBoundaryVertex(5));  // interior (1,1)
  EXPECT_DOUBLE_EQ(mesh.bbox().max.x(), 3.0);
  EXPECT_DOUBLE_EQ(mesh.bbox().max.y(), 2.0);
  // A boundary corner's open fan starts at the boundary: (0,0) has faces (0,1,5),(0,5,4).
  auto ring = mesh.neighbors(0);
  ASSERT_EQ(ring.size(), 3u);
  EXPECT_EQ(ring[0], 1);
  EXPECT_EQ(ring[1], 5);
  EXPECT_EQ(ring[2], 4);
}

TEST(Mesh, NonManifoldEdgeAndComponents) {
  // Three triangles on edge 0-1 (a "book"), plus a separate triangle and an isolated vertex.
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1},
              {5, 5, 5}, {6, 5, 5}, {5, 6, 5},   {9, 9, 9}};
  g.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {5, 6, 7}};
  Mesh mesh(g);
  EXPECT_EQ(mesh.nonManifoldEdgeCount(), 1);
  EXPECT_EQ(mesh.componentCount(), 2);
  EXPECT_EQ(mesh.isolatedVertexCount(), 1);
  EXPECT_NE(mesh.componentOf(0), mesh.componentOf(5));
  EXPECT_EQ(mesh.componentOf(0), mesh.componentOf(4));
  EXPECT_TRUE(mesh.isNonManifoldVertex(0));
  EXPECT_EQ(mesh.edgeFaceCount(mesh.findEdge(0, 1)), 3);
  EXPECT_TRUE(mesh.isIsolatedVertex(8));
}

TEST(Mesh, BowtieVertexHasTwoFans) {
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
  g.triangles = {{0, 1, 2}, {0, 4, 3}};
  Mesh mesh(g);
  EXPECT_TRUE(mesh.isNonManifoldVertex(0));
  EXPECT_EQ(mesh.valence(0), 4);
  std::set<int> ring(mesh.neighbors(0).begin(), mesh.neighbors(0).end());
  EXPECT_EQ(ring, (std::set<int>{1, 2, 3, 4}));
}

// Sources and reverse edges are derived (not stored): isolated vertices leave empty CSR
// ranges in front of, between and after the others, and a boundary edge has no reverse.
TEST(Mesh, DerivedSourcesSkipEmptyRanges) {
  MeshGeometry g;
  g.points = {{7, 7, 7}, {0, 0, 0}, {8, 8, 8}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {9, 9, 9}};
  g.triangles = {{1, 3, 4}, {3, 5, 4}};
  Mesh mesh(g);
  int checked = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e, ++checked)
      ASSERT_EQ(mesh.edgeSource(e), v) << e;
  EXPECT_EQ(checked, mesh.directedEdgeCount());
  EXPECT_EQ(checked, 10);
  EXPECT_EQ(mesh.reverseEdge(mesh.findEdge(1, 3)), mesh.findEdge(3, 1));
  EXPECT_EQ(mesh.reverseEdge(mesh.findEdge(3, 4)), mesh.findEdge(4, 3));
  EXPECT_EQ(mesh.edgeSource(mesh.directedEdgeCount() - 1), 5);
}

// Normals and areas are computed on demand; by hand on a tent of two faces meeting at 90
// degrees: faces of area 1 and 2 around the shared vertices.
TEST(Mesh, OnDemandNormalsAndAreas) {
  MeshGeometry g;
  // Face 0 in the plane z = 0 (legs 1 and 2), face 1 in the plane x = 0 (legs 2 and 2).
  g.points = {{0, 0, 0}, {0, 2, 0}, {1, 0, 0}, {0, 0, 2}, {5, 5, 5}};
  g.triangles = {{0, 1, 2}, {0, 3, 1}};
  Mesh mesh(g);
  EXPECT_DOUBLE_EQ(mesh.faceArea(0), 1.0);
  EXPECT_DOUBLE_EQ(mesh.faceArea(1), 2.0);
  EXPECT_TRUE(mesh.faceNormal(0).isApprox(Vec3(0, 0, -1)));
  EXPECT_TRUE(mesh.faceNormal(1).isApprox(Vec3(-1, 0, 0)));
  EXPECT_TRUE(mesh.faceNormals()[1].isApprox(mesh.faceNormal(1)));
  EXPECT_EQ(mesh.faceNormals().size(), 2u);
  // Area-weighted: (0, 0, -2) + (-4, 0, 0) normalised at the shared vertices 0 and 1.
  const Vec3 shared = Vec3(-4, 0, -2).normalized();
  EXPECT_TRUE(mesh.vertexNormal(0).isApprox(shared));
  EXPECT_TRUE(mesh.vertexNormals()[1].isApprox(shared));
  EXPECT_TRUE(mesh.vertexNormal(2).isApprox(Vec3(0, 0, -1)));
  EXPECT_EQ(mesh.vertexNormal(4), Vec3::Zero());  // isolated
  // A degenerate (collinear) face: zero normal and area.
  MeshGeometry d;
  d.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  d.triangles = {{0, 1, 2}};
  Mesh flat(d);
  EXPECT_EQ(flat.faceNormal(0), Vec3::Zero());
  EXPECT_EQ(flat.faceArea(0), 0.0);
  EXPECT_EQ(flat.vertexNormal(1), Vec3::Zero());
}

TEST(Mesh, RejectsBadIndicesAndNonFinitePoints) {
  MeshGeometry g = test::fan(4, 1.0, 0.0);
  g.triangles.push_back({0, 1, 9});
  EXPECT_THROW(Mesh{g}, InvalidMesh);
  MeshGeometry h = test::fan(4, 1.0, 0.0);
  h.triangles.push_back({0, 0, 1});
  EXPECT_THROW(Mesh{h}, InvalidMesh);
  MeshGeometry k = test::fan(4, 1.0, 0.0);
  k.points[2].x() = std::nan("");
  try {
    Mesh{k};
    FAIL();
  } catch (const InvalidMesh& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2"), std::string::npos);
  }
  // Finite but so large that squared lengths would overflow: rejected as well; the limit
  // itself is accepted.
  MeshGeometry big = test::fan(4, 1.0, 0.0);
  big.points[3].y() = -1e190;
  try {
    Mesh{big};
    FAIL();
  } catch (const InvalidMesh& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 3 has a coordinate beyond"), std::string::npos);
  }
  MeshGeometry limit = test::fan(4, 1.0, 0.0);
  limit.points[3].z() = kMaxCoordinate;
  EXPECT_NO_THROW(Mesh{limit});
}

}  // namespace
}  // namespace meshwire::core
