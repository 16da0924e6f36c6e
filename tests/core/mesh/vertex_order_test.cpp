// The Morton order and the merge against a plain reference: keys interleaved bit by bit and one
// std::sort of (key, index), on clouds big enough for the bucketed parallel sort, with exact
// duplicates, a far outlier (most points in one bucket) and a flat cloud (one axis constant).
#include "core/mesh/vertex_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace meshwire::core {
namespace {

// newOfOld by the definition: 21 bits an axis over the cloud's largest extent, x in bit 0.
std::vector<int> referenceOrder(const std::vector<Vec3>& points) {
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double scale = double((1 << 21) - 1) / std::max((hi - lo).maxCoeff(), 1e-300);
  std::vector<std::pair<uint64_t, int>> keys;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Vec3 q = (points[i] - lo) * scale;
    const uint64_t c[3] = {uint64_t(q.x()), uint64_t(q.y()), uint64_t(q.z())};
    uint64_t key = 0;
    for (int bit = 0; bit < 21; ++bit)
      for (int axis = 0; axis < 3; ++axis) key |= ((c[axis] >> bit) & 1) << (3 * bit + axis);
    keys.push_back({key, i});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<int> newOfOld(points.size());
  for (size_t k = 0; k < keys.size(); ++k) newOfOld[keys[k].second] = static_cast<int>(k);
  return newOfOld;
}

std::vector<Vec3> cloud(int n, uint32_t seed, bool outlier, bool flat) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) points.push_back({u(rng), u(rng), flat ? 0.25 : u(rng)});
  for (int i = 0; i < n / 10; ++i) points.push_back(points[rng() % n]);  // exact duplicates
  if (outlier) points.push_back({1e6, -3e5, 2e5});
  return points;
}

TEST(VertexOrder, MortonOrderEqualsOneSortOfTheKeys) {
  for (bool outlier : {false, true})
    for (bool flat : {false, true}) {
      const std::vector<Vec3> points = cloud(200000, 7u + outlier + 2 * flat, outlier, flat);
      EXPECT_EQ(mortonOrder(points), referenceOrder(points)) << outlier << flat;
    }
}

TEST(VertexOrder, MergeKeepsFirstPointsNumberedAlongTheCurve) {
  const std::vector<Vec3> points = cloud(150000, 3u, true, false);
  const MergedOrder merged = mergeInMortonOrder(points);
  ASSERT_EQ(merged.vertexOfPoint.size(), points.size());
  // As many vertices as distinct positions.
  std::vector<std::array<double, 3>> sorted;
  for (const Vec3& p : points) sorted.push_back({p.x(), p.y(), p.z()});
  std::sort(sorted.begin(), sorted.end());
  const size_t distinct = std::unique(sorted.begin(), sorted.end()) - sorted.begin();
  ASSERT_EQ(merged.points.size(), distinct);
  // Each point's vertex is at its position and keeps the smallest index merged into it.
  std::vector<int64_t> smallest(distinct, -1);
  for (size_t i = 0; i < points.size(); ++i) {
    const int v = merged.vertexOfPoint[i];
    ASSERT_EQ(merged.points[v], points[i]) << i;
    if (smallest[v] < 0) smallest[v] = static_cast<int64_t>(i);
  }
  EXPECT_EQ(merged.firstPointOfVertex, smallest);
  // The vertices follow the curve: the reference order of their points is the identity.
  const std::vector<int> order = referenceOrder(merged.points);
  for (size_t v = 0; v < order.size(); ++v) ASSERT_EQ(order[v], static_cast<int>(v)) << v;
}

}  // namespace
}  // namespace meshwire::core
