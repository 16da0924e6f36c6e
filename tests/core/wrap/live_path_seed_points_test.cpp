// LivePath with seeds at exact surface points (Seed::point): every call that places a user seed
// takes the point, a point off the seed vertex's triangles is refused, routes use the vertex
// only, and every later edit keeps the points; traceFeature hands them to the same calls.
#include <gtest/gtest.h>

#include "core/mesh/errors.h"
#include "core/wrap/live_path.h"
#include "tests/core/wrap/wrap_test_util.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

int gid(int i, int j) { return 5 * j + i; }  // grid(4, 4)

// Inside the lowest triangle of v, weight 0.7 on v and 0.15 on the other two corners.
SurfacePoint inFanOf(const Mesh& mesh, VertexId v) {
  const int t = lowestTriangleOfVertex(mesh, v);
  Eigen::Vector3d w = Eigen::Vector3d::Constant(0.15);
  for (int k = 0; k < 3; ++k)
    if (mesh.triangle(t)[static_cast<size_t>(k)] == v) w[k] = 0.7;
  return SurfacePoint::inTriangle(mesh, t, w);
}

class SeedPoints : public ::testing::Test {
 protected:
  Mesh mesh_{test::grid(4, 4)};
  std::vector<float> weights_ = test::edgeWeights(mesh_, [](int, int) { return 1.0f; });
};

TEST_F(SeedPoints, PlacedSeedsCarryTheirPointsAndRoutesUseTheVertex) {
  const SurfacePoint a = inFanOf(mesh_, gid(0, 0)), b = inFanOf(mesh_, gid(4, 0)),
                     c = inFanOf(mesh_, gid(4, 4));
  LivePath withPoints(mesh_, weights_), plain(mesh_, weights_);
  ASSERT_TRUE(withPoints.start(gid(0, 0), a));
  ASSERT_TRUE(plain.start(gid(0, 0)));
  for (auto [v, p] : {std::pair{gid(4, 0), b}, std::pair{gid(4, 4), c}}) {
    ASSERT_TRUE(withPoints.hover(v));
    ASSERT_TRUE(plain.hover(v));
    ASSERT_TRUE(withPoints.commit(p));
    ASSERT_TRUE(plain.commit());
  }
  EXPECT_EQ(withPoints.segments(), plain.segments());
  ASSERT_EQ(withPoints.seeds().size(), 3u);
  EXPECT_EQ(withPoints.seeds()[0].point->position, a.position);
  EXPECT_EQ(withPoints.seeds()[1].point->position, b.position);
  EXPECT_EQ(withPoints.seeds()[2].point->position, c.position);
  EXPECT_FALSE(plain.seeds()[1].point.has_value());
  EXPECT_FALSE(withPoints.feature() == plain.feature());  // the point is part of the value

  // Re-route and close keep every point.
  ASSERT_TRUE(withPoints.reroute());
  ASSERT_TRUE(withPoints.closeLoop());
  EXPECT_EQ(withPoints.seeds()[1].point->position, b.position);
  EXPECT_EQ(withPoints.seeds()[2].point->position, c.position);
  // Undo the close and the last seed: the others keep theirs.
  ASSERT_TRUE(withPoints.undoLastSeed());
  ASSERT_TRUE(withPoints.undoLastSeed());
  ASSERT_EQ(withPoints.seeds().size(), 2u);
  EXPECT_EQ(withPoints.seeds()[1].point->position, b.position);
}

TEST_F(SeedPoints, MoveAndInsertTakeAPointAndRefuseOneOffTheVertex) {
  LivePath live(mesh_, weights_);
  ASSERT_TRUE(live.start(gid(0, 0)));
  ASSERT_TRUE(live.hover(gid(4, 4)));
  ASSERT_TRUE(live.commit());
  live.finish();
  const FeaturePath before = live.feature();
  // A point of a triangle not touching the vertex: refused, nothing changes.
  EXPECT_FALSE(live.moveSeed(1, gid(4, 4), inFanOf(mesh_, gid(0, 0))));
  EXPECT_EQ(live.reason(), NoPathReason::PointOffSeed);
  EXPECT_EQ(live.feature(), before);
  EXPECT_FALSE(live.start(gid(2, 2), inFanOf(mesh_, gid(0, 0))));
  EXPECT_EQ(live.feature(), before);

  const SurfacePoint moved = inFanOf(mesh_, gid(3, 4));
  ASSERT_TRUE(live.moveSeed(1, gid(3, 4), moved));
  EXPECT_EQ(live.seeds()[1].point->position, moved.position);
  EXPECT_EQ(live.segments()[0].back(), gid(3, 4));

  const std::vector<VertexId> segment = live.segments()[0];
  ASSERT_GE(segment.size(), 3u);
  const VertexId middle = segment[segment.size() / 2];
  EXPECT_FALSE(live.insertSeed(middle, inFanOf(mesh_, gid(0, 0))).has_value());
  EXPECT_EQ(live.reason(), NoPathReason::PointOffSeed);
  const SurfacePoint inserted = inFanOf(mesh_, middle);
  const auto at = live.insertSeed(middle, inserted);
  ASSERT_EQ(at, std::optional<int>(1));
  EXPECT_EQ(live.seeds()[1].point->position, inserted.position);
  EXPECT_EQ(live.seeds()[2].point->position, moved.position);  // the moved end keeps its point
}

TEST_F(SeedPoints, TraceFeatureGivesEachPointToItsSeed) {
  TraceOptions options;
  options.seeds = {gid(0, 0), gid(0, 0), gid(4, 0), gid(4, 4)};
  const SurfacePoint first = inFanOf(mesh_, gid(0, 0)), end = inFanOf(mesh_, gid(4, 4));
  options.points = {first, inFanOf(mesh_, gid(0, 0)), std::nullopt, end};
  const TraceResult traced = traceFeature(mesh_, weights_, options);
  ASSERT_TRUE(traced.found);
  // The repeated seed adds nothing and drops its point; the vertex seed has none.
  ASSERT_EQ(traced.feature.seeds.size(), 3u);
  EXPECT_EQ(traced.feature.seeds[0].point->position, first.position);
  EXPECT_FALSE(traced.feature.seeds[1].point.has_value());
  EXPECT_EQ(traced.feature.seeds[2].point->position, end.position);
  // The routes are those of the vertices alone.
  options.points.clear();
  EXPECT_EQ(traceFeature(mesh_, weights_, options).feature.segments, traced.feature.segments);
  // A point that does not fit its id is bad input.
  options.points = {end, std::nullopt, std::nullopt, std::nullopt};
  EXPECT_THROW(traceFeature(mesh_, weights_, options), InvalidArgument);
}

}  // namespace
}  // namespace meshwire::core
