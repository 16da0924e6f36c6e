// Sign-consistent snapping (paper 3.4.1 with MeshWire's featureSign): curvatureSign on height
// fields of known curvature, and a climb kept off a convex crest that outranks the groove.
#include <gtest/gtest.h>

#include "core/wrap/snapping.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

constexpr int kNx = 8, kNy = 4;
int gid(int i, int j) { return (kNx + 1) * j + i; }

// grid(8, 4) with column heights z(i): a crest (+0.5) at i = 2, a groove (-0.5) at i = 4.
Mesh crestAndGroove() {
  MeshGeometry g = test::grid(kNx, kNy);
  for (Vec3& p : g.points) {
    const int i = static_cast<int>(std::lround(p.x()));
    p.z() = i == 2 ? 0.5 : i == 4 ? -0.5 : 0.0;
  }
  return Mesh(g);
}

TEST(SnappingSign, CurvatureSignOfGrooveCrestAndPlane) {
  const Mesh flat(test::grid(kNx, kNy));
  ASSERT_GT(flat.vertexNormal(gid(4, 2)).z(), 0.9);  // the grid faces +z
  EXPECT_EQ(curvatureSign(flat, gid(4, 2)), 0);
  const Mesh mesh = crestAndGroove();
  for (int j = 1; j < kNy; ++j) {
    EXPECT_EQ(curvatureSign(mesh, gid(4, j)), 1) << j;   // the ring lies above: concave
    EXPECT_EQ(curvatureSign(mesh, gid(2, j)), -1) << j;  // below: convex
    EXPECT_EQ(curvatureSign(mesh, gid(7, j)), 0) << j;   // flat, away from both
  }
}

TEST(SnappingSign, FeatureSignKeepsTheClimbOnTheFeaturesKind) {
  const Mesh mesh = crestAndGroove();
  FieldSet f;
  f.ac.assign(mesh.vertexCount(), 0.0f);
  f.bac.assign(mesh.vertexCount(), 0.0f);
  f.featureMask.assign(mesh.vertexCount(), 0);
  f.cost.assign(mesh.directedEdgeCount(), 0.0f);  // ties: the lowest id wins
  f.weight.assign(mesh.directedEdgeCount(), 1.0f);
  // |curvature| alike on both, the crest ranked higher (as an unsigned potential does).
  for (int j = 0; j <= kNy; ++j) {
    f.bac[gid(2, j)] = 0.7f;
    f.bac[gid(4, j)] = 0.5f;
  }
  const VertexId start = gid(3, 2);
  const VertexId plain = snapVertex(mesh, f, start).end;
  EXPECT_EQ(mesh.point(plain).x(), 2.0);  // the paper's rule: onto the crest
  EXPECT_EQ(snapVertex(mesh, f, start, {}, 0).end, plain);
  const VertexId concave = snapVertex(mesh, f, start, {}, 1).end;
  EXPECT_EQ(mesh.point(concave).x(), 4.0);  // a groove's seed stays on a groove
  EXPECT_EQ(curvatureSign(mesh, concave), 1);
  EXPECT_EQ(mesh.point(snapVertex(mesh, f, start, {}, -1).end).x(), 2.0);
  // Every strategy honours it.
  for (SnapStrategy s : {SnapStrategy::Euclidean, SnapStrategy::Hops})
    EXPECT_EQ(mesh.point(snapVertex(mesh, f, start, {.strategy = s}, 1).end).x(), 4.0);
}

}  // namespace
}  // namespace meshwire::core
