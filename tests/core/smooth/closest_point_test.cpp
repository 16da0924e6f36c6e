// Closest point on triangles: hand-computed Voronoi-region answers, and the BVH against a
// brute-force scan over every triangle.
#include "core/smooth/closest_point.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

const Vec3 kA(0, 0, 0), kB(1, 0, 0), kC(0, 1, 0);

void expectClosest(const Vec3& p, const Vec3& point, const Eigen::Vector3d& bary) {
  const TrianglePoint r = closestPointOnTriangle(p, kA, kB, kC);
  EXPECT_NEAR((r.point - point).norm(), 0.0, 1e-12) << p.transpose();
  EXPECT_NEAR((r.barycentric - bary).norm(), 0.0, 1e-12) << p.transpose();
}

TEST(ClosestPointOnTriangle, VertexRegions) {
  expectClosest({-1, -1, 0.5}, kA, {1, 0, 0});
  expectClosest({2, -0.5, 1}, kB, {0, 1, 0});
  expectClosest({-0.5, 2, 0}, kC, {0, 0, 1});
  expectClosest({1.5, 0.2, -3}, kB, {0, 1, 0});  // beyond B, slightly above the AB line
}

TEST(ClosestPointOnTriangle, EdgeRegions) {
  expectClosest({0.3, -1, 2}, {0.3, 0, 0}, {0.7, 0.3, 0});
  expectClosest({-2, 0.6, 0}, {0, 0.6, 0}, {0.4, 0, 0.6});
  expectClosest({1, 1, 3}, {0.5, 0.5, 0}, {0, 0.5, 0.5});
  expectClosest({1.2, 0.6, 0}, {0.8, 0.2, 0}, {0, 0.8, 0.2});
}

TEST(ClosestPointOnTriangle, FaceRegion) {
  expectClosest({0.2, 0.3, -1.5}, {0.2, 0.3, 0}, {0.5, 0.2, 0.3});
  expectClosest({0.25, 0.25, 7}, {0.25, 0.25, 0}, {0.5, 0.25, 0.25});
}

TEST(ClosestPointOnTriangle, DegenerateTriangleUsesItsEdges) {
  const TrianglePoint r = closestPointOnTriangle({1.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  EXPECT_NEAR((r.point - Vec3(1.5, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.barycentric.sum(), 1.0, 1e-12);
  const TrianglePoint s = closestPointOnTriangle({3, 0, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1});
  EXPECT_NEAR((s.point - Vec3(1, 1, 1)).norm(), 0.0, 1e-12);
}

// Brute force with the same tie rule as the tree (lowest triangle id among equal distances).
ClosestPointResult bruteForce(const Mesh& mesh, const Vec3& p) {
  ClosestPointResult best;
  best.squaredDistance = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangle(f);
    const TrianglePoint tp =
        closestPointOnTriangle(p, mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]));
    const double d2 = (p - tp.point).squaredNorm();
    if (d2 < best.squaredDistance) {
      best = {tp.point, f, tp.barycentric, d2};
    }
  }
  return best;
}

void compareWithBruteForce(const Mesh& mesh, double spread) {
  const TriangleClosestPoint tree(mesh);
  ASSERT_EQ(tree.triangleCount(), mesh.triangleCount());
  const Vec3 centre = (mesh.bbox().min + mesh.bbox().max) / 2.0;
  const double diag = mesh.bbox().diagonal();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int agreeingIds = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p = centre + spread * diag * Vec3(uni(rng), uni(rng), uni(rng));
    const ClosestPointResult fast = tree.query(p);
    const ClosestPointResult slow = bruteForce(mesh, p);
    ASSERT_GE(fast.triangle, 0);
    EXPECT_NEAR(fast.squaredDistance, slow.squaredDistance, 1e-12 * diag * diag) << i;
    EXPECT_NEAR((fast.point - slow.point).norm(), 0.0, 1e-9 * diag) << i;
    agreeingIds += fast.triangle == slow.triangle;
    // The reported triangle and barycentric coordinates reproduce the reported point.
    const Triangle& t = mesh.triangle(fast.triangle);
    const Vec3 q = fast.barycentric[0] * mesh.point(t[0]) + fast.barycentric[1] * mesh.point(t[1]) +
                   fast.barycentric[2] * mesh.point(t[2]);
    EXPECT_NEAR((q - fast.point).norm(), 0.0, 1e-12 * diag);
    EXPECT_NEAR(fast.barycentric.sum(), 1.0, 1e-12);
    EXPECT_GE(fast.barycentric.minCoeff(), -1e-12);
    EXPECT_NEAR(fast.squaredDistance, (p - fast.point).squaredNorm(), 1e-12 * diag * diag);
  }
  // Ids differ only on exact ties (a point closest to a shared edge or vertex).
  EXPECT_GE(agreeingIds, 900);
}

TEST(TriangleClosestPoint, MatchesBruteForceOnIcosphere) {
  const Mesh mesh(test::icosphere(2.0, 3));
  compareWithBruteForce(mesh, 0.8);   // around the sphere, inside and out
  compareWithBruteForce(mesh, 0.25);  // deep inside: every triangle nearly equidistant
}

TEST(TriangleClosestPoint, MatchesBruteForceOnCube) {
  const Mesh mesh(test::cube(3.0, 6));
  compareWithBruteForce(mesh, 0.7);
}

TEST(TriangleClosestPoint, VerticesAreOnTheSurface) {
  const Mesh mesh(test::icosphere(1.0, 2));
  const TriangleClosestPoint tree(mesh);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    const ClosestPointResult r = tree.query(mesh.point(v));
    EXPECT_NEAR(r.squaredDistance, 0.0, 1e-24);
    const Triangle& t = mesh.triangle(r.triangle);
    EXPECT_TRUE(t[0] == v || t[1] == v || t[2] == v);
  }
}

TEST(TriangleClosestPoint, PointAboveAPlaneProjectsStraightDown) {
  const Mesh mesh(test::grid(10, 10));
  const TriangleClosestPoint tree(mesh);
  const ClosestPointResult r = tree.query({3.3, 7.6, 2.5});
  EXPECT_NEAR((r.point - Vec3(3.3, 7.6, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.squaredDistance, 6.25, 1e-12);
  // Outside the grid the closest point is on its border.
  const ClosestPointResult s = tree.query({-2.0, 4.5, 0.0});
  EXPECT_NEAR((s.point - Vec3(0.0, 4.5, 0.0)).norm(), 0.0, 1e-12);
}

TEST(TriangleClosestPoint, EmptyMeshGivesNoTriangle) {
  const TriangleClosestPoint tree;
  EXPECT_TRUE(tree.empty());
  EXPECT_EQ(tree.query({1, 2, 3}).triangle, -1);
}

}  // namespace
}  // namespace meshwire::core
