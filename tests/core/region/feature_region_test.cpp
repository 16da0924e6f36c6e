// featureRegion (the CLI's --region-out and the GUI's region export): the cut along a refined
// curve where it works, else the edge loop's triangles with the reason, on a 6 x 6 unit grid.
#include "core/region/feature_region.h"

#include <gtest/gtest.h>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

constexpr int kN = 6;
int at(int i, int j) { return j * (kN + 1) + i; }

Mesh grid() {
  MeshGeometry g;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) g.points.emplace_back(i, j, 0.0);
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      g.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      g.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return Mesh(std::move(g));
}

// The square (1, 1)-(5, 5) as a closed vertex loop (16 vertices, the first repeated).
std::vector<VertexId> squareLoop() {
  std::vector<VertexId> loop;
  for (int i = 1; i < 5; ++i) loop.push_back(at(i, 1));
  for (int j = 1; j < 5; ++j) loop.push_back(at(5, j));
  for (int i = 5; i > 1; --i) loop.push_back(at(i, 5));
  for (int j = 5; j > 1; --j) loop.push_back(at(1, j));
  loop.push_back(loop.front());
  return loop;
}

double area(const MeshGeometry& g) {
  double sum = 0.0;
  for (const Triangle& t : g.triangles)
    sum += 0.5 * (g.points[t[1]] - g.points[t[0]]).cross(g.points[t[2]] - g.points[t[0]]).norm();
  return sum;
}

TEST(FeatureRegion, WithoutACurveItIsTheEdgeLoopRegion) {
  const Mesh mesh = grid();
  const FeatureRegion region = featureRegion(mesh, squareLoop(), nullptr, at(3, 3));
  ASSERT_TRUE(region.ok()) << region.error;
  EXPECT_FALSE(region.cut);
  EXPECT_TRUE(region.fallback.empty());
  EXPECT_EQ(region.triangles, regionInside(mesh, squareLoop(), at(3, 3)).triangles);
  EXPECT_EQ(region.triangleCount(), 32u);  // 4 x 4 cells
}

TEST(FeatureRegion, CurveOnTheLoopCutsTheSameSquare) {
  const Mesh mesh = grid();
  std::vector<SurfacePoint> curve;
  for (VertexId v : squareLoop()) curve.push_back(SurfacePoint::atVertex(mesh, v));
  const FeatureRegion region = featureRegion(mesh, squareLoop(), &curve, at(3, 3));
  ASSERT_TRUE(region.ok()) << region.error;
  ASSERT_TRUE(region.cut) << region.fallback;
  EXPECT_NEAR(area(region.cut->geometry), 16.0, 1e-12);
  EXPECT_EQ(region.triangleCount(), 32u);
  for (int v : region.cut->sourceVertex) EXPECT_GE(v, 0);  // no point off the mesh's vertices
  // `inside` next to the curve: its own fan is touched, the cut starts from the edge region.
  const FeatureRegion near = featureRegion(mesh, squareLoop(), &curve, at(2, 2));
  ASSERT_TRUE(near.cut) << near.fallback;
  EXPECT_NEAR(area(near.cut->geometry), 16.0, 1e-12);
}

TEST(FeatureRegion, FailedCutFallsBackToTheEdgeLoopWithTheReason) {
  const Mesh mesh = grid();
  const std::vector<VertexId> loop = squareLoop();
  const std::vector<int> edge = regionInside(mesh, loop, at(3, 3)).triangles;
  // Too few points to cut.
  const std::vector<SurfacePoint> two{SurfacePoint::atVertex(mesh, at(1, 1)),
                                      SurfacePoint::atVertex(mesh, at(2, 1))};
  const FeatureRegion degenerate = featureRegion(mesh, loop, &two, at(3, 3));
  ASSERT_TRUE(degenerate.ok());
  EXPECT_FALSE(degenerate.cut);
  EXPECT_FALSE(degenerate.fallback.empty());
  EXPECT_EQ(degenerate.triangles, edge);
  // Consecutive points sharing no triangle: cutAlongCurve throws, featureRegion does not.
  const std::vector<SurfacePoint> far{SurfacePoint::atVertex(mesh, at(0, 0)),
                                      SurfacePoint::atVertex(mesh, at(6, 0)),
                                      SurfacePoint::atVertex(mesh, at(6, 6))};
  const FeatureRegion bad = featureRegion(mesh, loop, &far, at(3, 3));
  ASSERT_TRUE(bad.ok());
  EXPECT_FALSE(bad.cut);
  EXPECT_NE(bad.fallback.find("share no triangle"), std::string::npos) << bad.fallback;
  EXPECT_EQ(bad.triangles, edge);
  // `inside` on the loop: neither the cut nor the edge loop has a side.
  std::vector<SurfacePoint> curve;
  for (VertexId v : loop) curve.push_back(SurfacePoint::atVertex(mesh, v));
  const FeatureRegion onLoop = featureRegion(mesh, loop, &curve, at(1, 3));
  EXPECT_FALSE(onLoop.ok());
  EXPECT_FALSE(onLoop.fallback.empty());
}

}  // namespace
}  // namespace meshwire::core
