// AC kinds against analytic answers: 1/R on spheres, 2/L for the paper's midpoint circles,
// eq. 1 on cubes and icosahedra, finite values on boundaries and non-manifold vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/fields/approximate_curvature.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

TEST(Curvature, CircleGivesInverseRadiusOnSpheres) {
  for (double radius : {0.5, 1.0, 7.0}) {
    Mesh mesh(test::icosphere(radius, 4));
    const auto raw = rawCurvature(mesh, CurvatureKind::Circle);
    for (VertexId v = 0; v < mesh.vertexCount(); ++v)
      ASSERT_NEAR(raw[v] * radius, 1.0, 0.02) << "vertex " << v << " radius " << radius;
  }
}

// The printed reading measures spoke density: on a regular planar hexagon fan it is exactly
// 2/L although the surface is flat, where the tangent-circle reading gives 0.
TEST(Curvature, CirclePaperTracksTwoOverLNotBending) {
  Mesh flat(test::fan(6, 1.0, 0.0));
  EXPECT_NEAR(rawCurvature(flat, CurvatureKind::CirclePaper)[0], 2.0 / 1.0, 1e-9);
  EXPECT_NEAR(rawCurvature(flat, CurvatureKind::Circle)[0], 0.0, 1e-12);
  // On spheres of any radius it stays within 25% of 2/L, far from 1/R; halving L doubles it.
  for (int level : {3, 4}) {
    const double radius = 3.0;
    Mesh sphere(test::icosphere(radius, level));
    const double L = sphere.meanEdgeLength();
    const auto raw = rawCurvature(sphere, CurvatureKind::CirclePaper);
    for (VertexId v = 0; v < sphere.vertexCount(); ++v) {
      ASSERT_NEAR(raw[v] * L / 2.0, 1.0, 0.25) << v;
      ASSERT_GT(raw[v], 5.0 / radius);
    }
  }
}

TEST(Curvature, NormalIsUniformOnARegularSphere) {
  Mesh icosahedron(test::icosphere(1.0, 0));
  const auto raw = rawCurvature(icosahedron, CurvatureKind::Normal);
  // Adjacent icosahedron faces meet at the dihedral angle acos(-sqrt(5)/3): f.f = sqrt(5)/3.
  for (double x : raw) EXPECT_NEAR(x, 1.0 - std::sqrt(5.0) / 3.0, 1e-12);
  const auto ac = approximateCurvature(icosahedron, CurvatureKind::Normal);
  for (float x : ac) EXPECT_FLOAT_EQ(x, 1.0f);
}

TEST(Curvature, NormalIsMaximalOnCubeEdgesAndZeroOnFaces) {
  const int n = 4;
  Mesh mesh(test::cube(2.0, n));
  const auto ac = approximateCurvature(mesh, CurvatureKind::Normal);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    const Vec3& p = mesh.point(v);
    int onBoundaryPlanes = 0;
    for (int k = 0; k < 3; ++k)
      if (std::abs(p[k]) < 1e-9 || std::abs(p[k] - 2.0) < 1e-9) ++onBoundaryPlanes;
    if (onBoundaryPlanes >= 2)
      EXPECT_FLOAT_EQ(ac[v], 1.0f) << "edge vertex " << v;
    else
      EXPECT_NEAR(ac[v], 0.0f, 1e-6) << "face vertex " << v;
  }
}

TEST(Curvature, MeanAndGaussOnSphere) {
  const double radius = 2.0;
  Mesh mesh(test::icosphere(radius, 4));
  const auto gauss = rawCurvature(mesh, CurvatureKind::Gauss);
  const auto mean = rawCurvature(mesh, CurvatureKind::Mean);
  double gaussSum = 0.0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    // vtkCurvatures' area weighting (sum of incident areas / 3) gives K = 1/R^2 on average.
    double area = 0.0;
    for (int f : mesh.ringFaces(v)) area += mesh.faceArea(f);
    gaussSum += gauss[v] * area / 3.0;
    // vtkCurvatures' edge-based estimator reads about 15% high on icospheres; the exact
    // agreement with VTK itself is checked in the vtkfilters tests.
    EXPECT_NEAR(std::abs(mean[v]) * radius, 1.0, 0.2) << v;
  }
  // Gauss-Bonnet: the total angle deficit of a sphere is 4 pi.
  EXPECT_NEAR(gaussSum, 4.0 * M_PI, 1e-9);
}

TEST(Curvature, FiniteOnBoundaryNonManifoldAndIsolatedVertices) {
  MeshGeometry g = test::grid(4, 4);
  g.points.emplace_back(2.0, 2.0, 3.0);  // a fin on interior edge (1,1)-(2,2): non-manifold
  g.triangles.push_back({6, 12, 25});
  g.points.emplace_back(9.0, 9.0, 9.0);  // isolated
  Mesh mesh(g);
  ASSERT_EQ(mesh.nonManifoldEdgeCount(), 1);
  for (auto kind : {CurvatureKind::Normal, CurvatureKind::Circle, CurvatureKind::CirclePaper,
                    CurvatureKind::Mean, CurvatureKind::Gauss}) {
    const auto ac = approximateCurvature(mesh, kind);
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
      ASSERT_TRUE(std::isfinite(ac[v])) << toString(kind) << " vertex " << v;
      ASSERT_GE(ac[v], 0.0f);
      ASSERT_LE(ac[v], 1.0f);
    }
    EXPECT_EQ(ac.back(), 0.0f) << "isolated vertex, " << toString(kind);
  }
}

TEST(Curvature, EdgeDihedralTermOnCube) {
  Mesh mesh(test::cube(1.0, 2));
  const auto term = edgeDihedralTerm(mesh);
  for (EdgeId e = 0; e < mesh.directedEdgeCount(); ++e) {
    const Vec3 a = mesh.point(mesh.edgeSource(e)), b = mesh.point(mesh.edgeTarget(e));
    const Vec3 mid = (a + b) / 2.0;
    int planes = 0;
    for (int k = 0; k < 3; ++k)
      if (std::abs(mid[k]) < 1e-9 || std::abs(mid[k] - 1.0) < 1e-9) ++planes;
    EXPECT_NEAR(term[e], planes >= 2 ? 1.0 : 0.0, 1e-6) << e;  // 90 degrees: 1 - cos = 1
  }
}

// Face normals read from an array or computed ring by ring (what MeshFields does, no array
// held): every kind and the dihedral term give the same bits either way (a bumpy,
// non-manifold, flipped input exercises all branches), and the array holds exactly
// Mesh::faceNormal.
TEST(Curvature, SharedFaceNormalsGiveTheSameBits) {
  MeshGeometry g = test::icosphere(1.0, 3);
  for (size_t v = 0; v < g.points.size(); ++v) g.points[v] *= 1.0 + 0.05 * std::sin(7.0 * v);
  g.points.push_back({3, 3, 3});  // a fin on an existing edge makes it non-manifold
  g.triangles.push_back(
      {g.triangles[0][0], g.triangles[0][1], static_cast<int>(g.points.size()) - 1});
  Mesh mesh(g);
  ASSERT_GT(mesh.nonManifoldEdgeCount(), 0);
  const HugePageVector<Vec3> normals = faceNormalArray(mesh);
  ASSERT_EQ(static_cast<int>(normals.size()), mesh.triangleCount());
  for (int f = 0; f < mesh.triangleCount(); ++f) ASSERT_EQ(normals[f], mesh.faceNormal(f));
  for (CurvatureKind kind : {CurvatureKind::Normal, CurvatureKind::Circle,
                             CurvatureKind::CirclePaper, CurvatureKind::Mean, CurvatureKind::Gauss})
    EXPECT_EQ(approximateCurvature(mesh, kind, normals), approximateCurvature(mesh, kind))
        << toString(kind);
  const std::vector<float> term = edgeDihedralTerm(mesh, normals);
  EXPECT_EQ(term, edgeDihedralTerm(mesh));
  EXPECT_GT(*std::max_element(term.begin(), term.end()), 0.0f);
}

}  // namespace
}  // namespace meshwire::core
