// Dijkstra engine: hand-computed paths, the reference tree with its tie rule, resuming,
// windows and stamps reused across many searches.
#include "core/wrap/shortest_path_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <span>

#include "core/fields/mesh_fields.h"
#include "core/mesh/errors.h"
#include "core/sample/molar_generator.h"
#include "tests/core/wrap/wrap_test_util.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

using test::edgeWeights;
using test::grid;

// grid(4, 4): vertex (i, j) has id 5 j + i; each quad is split by the (i, j)-(i+1, j+1) diagonal.
int gid(int i, int j) { return 5 * j + i; }

// Weight 1 along the bottom row and the right column (both directions), 10 elsewhere.
std::vector<float> laneWeights(const Mesh& mesh) {
  return edgeWeights(mesh, [&](int u, int v) {
    const Vec3 a = mesh.point(u), b = mesh.point(v);
    const bool bottom = a.y() == 0 && b.y() == 0;
    const bool right = a.x() == 4 && b.x() == 4;
    return bottom || right ? 1.0f : 10.0f;
  });
}

// Integer weights drawn uniformly from [lo, hi] (ties everywhere; zeros when lo is 0).
std::vector<float> integerWeights(const Mesh& mesh, uint32_t seed, int lo, int hi) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> draw(lo, hi);
  std::vector<float> w(mesh.directedEdgeCount());
  for (float& x : w) x = static_cast<float>(draw(rng));
  return w;
}

// Weights of 1-3 with rare ones of 10^7, off the stride (3) of the sample that sets the bucket
// width, so the width stays about 1 and they land 10^7 buckets ahead (the sums stay exact
// below 2^24).
std::vector<float> farOutlierWeights(const Mesh& mesh) {
  std::vector<float> w = integerWeights(mesh, 11, 1, 3);
  for (size_t e = 0; e < w.size(); ++e)
    if (e % 3 == 1 && e % 11 == 5) w[e] = 1.0e7f;
  return w;
}

TEST(ShortestPathTree, HandComputedLanePaths) {
  Mesh mesh(grid(4, 4));
  auto w = laneWeights(mesh);
  ShortestPathTree tree(mesh);
  tree.reset(w, gid(0, 0));
  tree.growAll();
  EXPECT_EQ(tree.pathTo(gid(4, 4)), (std::vector<VertexId>{0, 1, 2, 3, 4, 9, 14, 19, 24}));
  EXPECT_FLOAT_EQ(tree.distance(gid(4, 4)), 8.0f);
  // The centre: the diagonal 0-6-12 (20) beats every route using the lane (>= 21).
  EXPECT_EQ(tree.pathTo(gid(2, 2)), (std::vector<VertexId>{0, 6, 12}));
  EXPECT_FLOAT_EQ(tree.distance(gid(2, 2)), 20.0f);
  EXPECT_EQ(tree.pathTo(0), (std::vector<VertexId>{0}));
  EXPECT_EQ(tree.settledVertices().size(), 25u);
  EXPECT_EQ(tree.settledVertices().front(), 0);
}

TEST(ShortestPathTree, TiesGoToTheLowestIdSettledFirst) {
  Mesh mesh(grid(4, 4));
  auto unit = edgeWeights(mesh, [](int, int) { return 1.0f; });
  ShortestPathTree tree(mesh);
  tree.reset(unit, 0);
  tree.growAll();
  // (2, 1) is 2 hops away via (1, 0) or (1, 1): (1, 0) = 1 has the lower id.
  EXPECT_EQ(tree.pathTo(gid(2, 1)), (std::vector<VertexId>{0, 1, 7}));
  // (1, 2) via (0, 1) = 5 or (1, 1) = 6: 5.
  EXPECT_EQ(tree.pathTo(gid(1, 2)), (std::vector<VertexId>{0, 5, 11}));
}

TEST(ShortestPathTree, MatchesReferenceTreeWithManyTies) {
  Mesh mesh(grid(9, 7, true));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(1, 3);
  std::vector<float> w(mesh.directedEdgeCount());
  for (float& x : w) x = static_cast<float>(pick(rng));  // directed, small integers
  ShortestPathTree tree(mesh);
  for (int source : {0, 37, 79}) {
    auto ref = test::referenceTree(mesh, w, source);
    tree.reset(w, source);
    tree.growAll();
    for (int v = 0; v < mesh.vertexCount(); ++v) {
      ASSERT_EQ(tree.distance(v), static_cast<float>(ref.dist[v])) << "vertex " << v;
      ASSERT_EQ(tree.parent(v), ref.parent[v]) << "vertex " << v << " from " << source;
    }
  }
}

TEST(ShortestPathTree, ResumedGrowthEqualsFullTree) {
  Mesh mesh(grid(20, 20, true));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.5f, 2.0f);
  std::vector<float> w(mesh.directedEdgeCount());
  for (float& x : w) x = u(rng);
  ShortestPathTree full(mesh), lazy(mesh);
  full.reset(w, 210);
  full.growAll();
  lazy.reset(w, 210);
  std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
  size_t settledBefore = 0;
  for (int k = 0; k < 200; ++k) {
    const int t = vertex(rng);
    ASSERT_TRUE(lazy.growUntilSettled(t));
    ASSERT_EQ(lazy.pathTo(t), full.pathTo(t));
    ASSERT_EQ(lazy.distance(t), full.distance(t));
    ASSERT_GE(lazy.settledVertices().size(), settledBefore);
    settledBefore = lazy.settledVertices().size();
  }
  // Growth stops at the target: a near target settles only a few vertices.
  lazy.reset(w, 210);
  lazy.growUntilSettled(211);
  EXPECT_LT(lazy.settledVertices().size(), 30u);
  EXPECT_FALSE(lazy.isSettled(0));
  EXPECT_FALSE(lazy.exhausted());
}

TEST(ShortestPathTree, WindowKeepsTheSearchInsideTheSphere) {
  Mesh mesh(grid(20, 20));
  auto w = edgeWeights(mesh, [&](int a, int b) {
    return static_cast<float>((mesh.point(a) - mesh.point(b)).norm());
  });
  ShortestPathTree tree(mesh);
  const VertexId s = 10 * 21 + 10;
  tree.reset(w, s, SphereWindow{mesh.point(s), 3.5});
  tree.growAll();
  // Disc of radius 3.5 around (10, 10) on the unit lattice: 37 lattice points.
  EXPECT_EQ(tree.settledVertices().size(), 37u);
  for (VertexId v : tree.settledVertices()) EXPECT_LE((mesh.point(v) - mesh.point(s)).norm(), 3.5);
  EXPECT_FALSE(tree.isSettled(10 * 21 + 14));
  EXPECT_FALSE(tree.growUntilSettled(10 * 21 + 14));
  EXPECT_TRUE(tree.exhausted());
}

TEST(ShortestPathTree, StampsIsolateConsecutiveSearches) {
  Mesh mesh(grid(6, 6));
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });
  ShortestPathTree tree(mesh);
  tree.reset(w, 0);
  tree.growAll();
  tree.reset(w, 48);
  EXPECT_FALSE(tree.isSettled(48));  // reached, on the heap, not yet settled
  EXPECT_TRUE(tree.isReached(48));
  EXPECT_TRUE(tree.settledVertices().empty());
  EXPECT_FALSE(tree.isReached(0));  // nothing of the old search survives
  EXPECT_TRUE(tree.growUntilSettled(47));
  EXPECT_EQ(tree.pathTo(47), (std::vector<VertexId>{48, 47}));
  EXPECT_TRUE(tree.pathTo(0).empty());  // not settled in this search
  EXPECT_EQ(tree.distance(0), ShortestPathTree::kInfinity);
}

TEST(ShortestPathTree, DisconnectedAndBadInput) {
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  g.triangles = {{0, 1, 2}, {3, 4, 5}};
  Mesh mesh(g);
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });
  ShortestPathTree tree(mesh);
  tree.reset(w, 0);
  EXPECT_FALSE(tree.growUntilSettled(4));
  EXPECT_TRUE(tree.exhausted());
  EXPECT_EQ(tree.settledVertices().size(), 3u);
  EXPECT_TRUE(tree.pathTo(4).empty());
  EXPECT_THROW(tree.reset(w, 6), InvalidArgument);
  std::vector<float> shortWeights(3, 1.0f);
  EXPECT_THROW(tree.reset(shortWeights, 0), InvalidArgument);
}

// Dijkstra over the whole mesh: settling the source first makes growAll continue Dijkstra
// instead of starting the bucketed search.
void growByDijkstra(ShortestPathTree& tree, std::span<const float> w, VertexId source,
                    std::optional<SphereWindow> window = std::nullopt) {
  tree.reset(w, source, window);
  ASSERT_TRUE(tree.growUntilSettled(source));
  tree.growAll();
}

void expectSameTree(const ShortestPathTree& buckets, const ShortestPathTree& dijkstra) {
  const Mesh& mesh = buckets.mesh();
  int reached = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    ASSERT_EQ(buckets.isSettled(v), dijkstra.isSettled(v)) << "vertex " << v;
    // Bit-identical floats, not nearly equal: both searches reach the same fixpoint.
    ASSERT_EQ(buckets.distance(v), dijkstra.distance(v)) << "vertex " << v;
    ASSERT_EQ(buckets.parent(v), dijkstra.parent(v)) << "vertex " << v;
    reached += buckets.isSettled(v);
  }
  EXPECT_EQ(static_cast<int>(buckets.settledVertices().size()), reached);
  EXPECT_EQ(buckets.settledVertices().front(), buckets.source());
}

TEST(ShortestPathTree, WholeTreeEqualsDijkstraOnTheMolarsCosts) {
  const Mesh mesh(generateMolar({.resolution = 60}).geometry);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  ShortestPathTree buckets(mesh), dijkstra(mesh);
  for (VertexId source : {0, 1830, mesh.vertexCount() - 1}) {
    SCOPED_TRACE(source);
    buckets.reset(set.weight, source);
    buckets.growAll();
    growByDijkstra(dijkstra, set.weight, source);
    expectSameTree(buckets, dijkstra);
    EXPECT_TRUE(buckets.exhausted());
    EXPECT_EQ(static_cast<int>(buckets.settledVertices().size()), mesh.vertexCount());
  }
}

// Rare weights of 10^7 (farOutlierWeights) put entries far beyond the bucket array and
// exercise its clamp.
TEST(ShortestPathTree, WholeTreeEqualsDijkstraWithFarOutlierWeights) {
  const Mesh mesh(test::icosphere(1.0, 4));
  const std::vector<float> w = farOutlierWeights(mesh);
  ShortestPathTree buckets(mesh), dijkstra(mesh);
  for (VertexId source : {0, 77, 2000}) {
    SCOPED_TRACE(source);
    buckets.reset(w, source);
    buckets.growAll();
    growByDijkstra(dijkstra, w, source);
    expectSameTree(buckets, dijkstra);
  }
}

// Zero weights make plateaus of equal distance: the distances still equal Dijkstra's, and
// the parents form a shortest-path tree (tight and acyclic) there.
TEST(ShortestPathTree, WholeTreeOnZeroWeightPlateausIsAShortestPathTree) {
  const Mesh mesh(test::icosphere(1.0, 3));
  const std::vector<float> w = integerWeights(mesh, 13, 0, 2);  // a third weigh nothing
  ShortestPathTree buckets(mesh), dijkstra(mesh);
  for (VertexId source : {0, 77, 500}) {
    SCOPED_TRACE(source);
    buckets.reset(w, source);
    buckets.growAll();
    growByDijkstra(dijkstra, w, source);
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
      ASSERT_EQ(buckets.distance(v), dijkstra.distance(v)) << "vertex " << v;
      // Walked by hand with a bound: pathTo would never return on a cycle.
      VertexId root = v;
      for (int steps = 0; steps < mesh.vertexCount() && buckets.parent(root) >= 0; ++steps)
        root = buckets.parent(root);
      ASSERT_EQ(root, source) << "a cycle above vertex " << v;
      if (v == source) continue;
      const VertexId p = buckets.parent(v);
      ASSERT_EQ(buckets.distance(p) + w[mesh.findEdge(p, v)], buckets.distance(v));
    }
  }
}

// Every vertex settled by both trees has the same distance (bit for bit) and parent, and
// `switched` settled at least what `dijkstra` did.
void expectAgreeingPrefix(const ShortestPathTree& switched, const ShortestPathTree& dijkstra) {
  const Mesh& mesh = switched.mesh();
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (!dijkstra.isSettled(v)) continue;
    ASSERT_TRUE(switched.isSettled(v)) << "vertex " << v;
    ASSERT_EQ(switched.distance(v), dijkstra.distance(v)) << "vertex " << v;
    ASSERT_EQ(switched.parent(v), dijkstra.parent(v)) << "vertex " << v;
  }
  int settled = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) settled += switched.isSettled(v);
  EXPECT_EQ(static_cast<int>(switched.settledVertices().size()), settled);
}

// A livewire session on one tree: far and near hovers, then the whole tree. The tree that
// switches to the bounded bucketed search after `after` settled vertices answers every
// hover as Dijkstra alone does, and its prefix stays Dijkstra's tree where both settled.
void expectSwitchChangesNothing(const Mesh& mesh, std::span<const float> w, VertexId source,
                                size_t after, std::optional<SphereWindow> window = std::nullopt,
                                std::span<const uint8_t> blocked = {}, bool growsFurther = true) {
  ShortestPathTree switched(mesh), dijkstra(mesh);
  switched.setBucketSwitch(after);
  dijkstra.setBucketSwitch(0);
  switched.setBlocked(blocked);
  dijkstra.setBlocked(blocked);
  switched.reset(w, source, window);
  dijkstra.reset(w, source, window);
  std::mt19937 rng(static_cast<uint32_t>(source) + 1);
  std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
  bool grewFurther = false;
  for (int k = 0; k < 40; ++k) {
    const VertexId t = vertex(rng);
    const bool found = dijkstra.growUntilSettled(t);
    ASSERT_EQ(switched.growUntilSettled(t), found) << "hover " << k;
    if (found) {
      ASSERT_EQ(switched.pathTo(t), dijkstra.pathTo(t)) << "hover " << k;
      ASSERT_EQ(switched.distance(t), dijkstra.distance(t)) << "hover " << k;
    }
    grewFurther =
        grewFurther || switched.settledVertices().size() > dijkstra.settledVertices().size();
    expectAgreeingPrefix(switched, dijkstra);
  }
  // The bounded search settles beyond the target (Dijkstra stops at it): it ran. In a small
  // window it may take in the whole window before it stops.
  if (growsFurther) {
    EXPECT_TRUE(grewFurther) << "the bucketed search never ran";
  }
  switched.growAll();
  dijkstra.growAll();
  expectSameTree(switched, dijkstra);
}

TEST(ShortestPathTree, WholeTreeEqualsDijkstraInsideWindowAndAroundBlockedVertices) {
  Mesh mesh(grid(30, 30, true));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.1f, 3.0f);
  std::vector<float> w(mesh.directedEdgeCount());
  for (float& x : w) x = u(rng);
  std::vector<uint8_t> blocked(mesh.vertexCount(), 0);
  for (int j = 0; j < 25; ++j) blocked[31 * j + 15] = 1;  // a wall with a gap at the top
  const VertexId s = 31 * 10 + 5;
  const SphereWindow window{mesh.point(s), 12.0};
  ShortestPathTree buckets(mesh), dijkstra(mesh);
  buckets.setBlocked(blocked);
  dijkstra.setBlocked(blocked);
  buckets.reset(w, s, window);
  buckets.growAll();
  growByDijkstra(dijkstra, w, s, window);
  expectSameTree(buckets, dijkstra);
  EXPECT_FALSE(buckets.isSettled(31 * 10 + 15));  // on the wall
  EXPECT_FALSE(buckets.isSettled(31 * 10 + 20));  // beyond the wall: the gap is outside
  buckets.reset(w, s);
  buckets.growAll();
  EXPECT_TRUE(buckets.isSettled(31 * 10 + 20));  // unwindowed, round the wall's end
  EXPECT_FALSE(buckets.isSettled(31 * 10 + 15));
  // The bucket switch of growUntilSettled, in the window (which it may take in whole before
  // it stops) and without it.
  expectSwitchChangesNothing(mesh, w, s, 20, window, blocked, false);
  expectSwitchChangesNothing(mesh, w, s, 20, std::nullopt, blocked);
}

// pathTo reuses the previous path's prefix; every answer must still be the parent walk.
TEST(ShortestPathTree, RepeatedPathQueriesEqualTheParentWalk) {
  const Mesh mesh(grid(25, 25, true));
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(0.5f, 2.0f);
  std::vector<float> w(mesh.directedEdgeCount());
  for (float& x : w) x = u(rng);
  auto parentWalk = [](const ShortestPathTree& tree, VertexId v) {
    std::vector<VertexId> path;
    for (VertexId x = v; x >= 0; x = tree.parent(x)) path.insert(path.begin(), x);
    return path;
  };
  ShortestPathTree tree(mesh);
  std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
  for (VertexId source : {0, 300, 675}) {
    tree.reset(w, source);
    tree.growAll();
    // A walk of neighbouring cursors (shared prefixes), then random jumps, then repeats.
    VertexId cursor = vertex(rng);
    for (int k = 0; k < 300; ++k) {
      if (k % 50 == 49) {
        cursor = vertex(rng);
      } else {
        const auto ring = mesh.neighbors(cursor);
        cursor = ring[k % ring.size()];
      }
      ASSERT_EQ(tree.pathTo(cursor), parentWalk(tree, cursor)) << "query " << k;
      ASSERT_EQ(tree.pathTo(cursor), parentWalk(tree, cursor)) << "repeat " << k;
    }
    EXPECT_EQ(tree.pathTo(source), std::vector<VertexId>{source});
  }
  // A resumed search answers from its growing prefix, and a reset forgets the old tree.
  tree.reset(w, 600);
  for (VertexId t : {601, 550, 4, 601, 100}) {
    ASSERT_TRUE(tree.growUntilSettled(t));
    ASSERT_EQ(tree.pathTo(t), parentWalk(tree, t));
  }
}

TEST(ShortestPathTree, BucketSwitchGivesDijkstrasPathsOnTheMolarsCosts) {
  const Mesh mesh(generateMolar({.resolution = 60}).geometry);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  for (VertexId source : {0, 1830, mesh.vertexCount() - 1}) {
    SCOPED_TRACE(source);
    expectSwitchChangesNothing(mesh, set.weight, source, 50);
  }
}

// Small integer weights: many equal distances, so the tie rule (the predecessor of smallest
// (distance, id)) decides most parents in both searches.
TEST(ShortestPathTree, BucketSwitchKeepsTheTieRule) {
  const Mesh mesh(grid(40, 40, true));
  const std::vector<float> w = integerWeights(mesh, 23, 1, 3);
  for (VertexId source : {0, 820, 1680}) {
    SCOPED_TRACE(source);
    expectSwitchChangesNothing(mesh, w, source, 30);
  }
}

// Weights of 10^7 are queued far nearer than their distance (the bucket array's clamp): such
// vertices are drained early and must go back to the frontier where the search stops.
TEST(ShortestPathTree, BucketSwitchWithFarOutlierWeights) {
  const Mesh mesh(test::icosphere(1.0, 4));
  const std::vector<float> w = farOutlierWeights(mesh);
  for (VertexId source : {0, 77, 2000}) {
    SCOPED_TRACE(source);
    expectSwitchChangesNothing(mesh, w, source, 40);
  }
}

// Weights spread over six decades: light edges re-scanned inside a bucket, heavy ones queued
// many buckets ahead, at several switch points.
TEST(ShortestPathTree, BucketSwitchWithWeightsOverSixDecades) {
  const Mesh mesh(test::icosphere(1.0, 4));
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> exponent(-3.0f, 3.0f);
  std::vector<float> w(mesh.directedEdgeCount());
  for (float& x : w) x = std::pow(10.0f, exponent(rng));
  for (size_t after : {1, 7, 100, 1000})
    for (VertexId source : {5, 1234}) {
      SCOPED_TRACE(testing::Message() << "switch after " << after << ", source " << source);
      expectSwitchChangesNothing(mesh, w, source, after);
    }
}

// With a zero weight anywhere the search stays Dijkstra (on plateaus the bucketed search
// may choose other parents): the whole tree is Dijkstra's, parent for parent.
TEST(ShortestPathTree, NoBucketSwitchWithZeroWeights) {
  const Mesh mesh(test::icosphere(1.0, 3));
  const std::vector<float> w = integerWeights(mesh, 13, 0, 2);
  ShortestPathTree switched(mesh), dijkstra(mesh);
  switched.setBucketSwitch(10);
  dijkstra.setBucketSwitch(0);
  switched.reset(w, 0);
  dijkstra.reset(w, 0);
  const VertexId far = mesh.vertexCount() - 1;
  ASSERT_TRUE(switched.growUntilSettled(far));
  ASSERT_TRUE(dijkstra.growUntilSettled(far));
  ASSERT_EQ(
      std::vector<VertexId>(switched.settledVertices().begin(), switched.settledVertices().end()),
      std::vector<VertexId>(dijkstra.settledVertices().begin(), dijkstra.settledVertices().end()));
  switched.growAll();
  dijkstra.growAll();
  expectSameTree(switched, dijkstra);
}

// Weights rewritten in place (new fields in the same storage): after forgetWeights() the tree
// reads them again, so zeros written since keep the search Dijkstra's.
TEST(ShortestPathTree, ForgetWeightsReadsRewrittenWeightsAgain) {
  const Mesh mesh(test::icosphere(1.0, 3));
  std::vector<float> w(mesh.directedEdgeCount(), 1.0f);
  ShortestPathTree tree(mesh), dijkstra(mesh);
  tree.setBucketSwitch(10);
  dijkstra.setBucketSwitch(0);
  const VertexId far = mesh.vertexCount() - 1;
  tree.reset(w, 0);
  ASSERT_TRUE(tree.growUntilSettled(far));  // switched: every weight was positive
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> small(0, 2);
  for (float& x : w) x = static_cast<float>(small(rng));
  tree.forgetWeights();
  tree.reset(w, 0);
  dijkstra.reset(w, 0);
  ASSERT_TRUE(tree.growUntilSettled(far));
  ASSERT_TRUE(dijkstra.growUntilSettled(far));
  EXPECT_EQ(
      std::vector<VertexId>(tree.settledVertices().begin(), tree.settledVertices().end()),
      std::vector<VertexId>(dijkstra.settledVertices().begin(), dijkstra.settledVertices().end()));
}

// The default: a 32nd of the mesh, at least 65,536, which a mesh below that never reaches.
TEST(ShortestPathTree, BucketSwitchDefault) {
  const Mesh small(grid(10, 10, true));
  EXPECT_EQ(ShortestPathTree(small).bucketSwitch(), size_t{1} << 16);
}

}  // namespace
}  // namespace meshwire::core
