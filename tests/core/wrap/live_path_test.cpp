// LivePath: hand-computed scissors, livewire (several seeds, closed loop) and livelane
// (window crossings and their automatic seeds), edits, determinism and the disconnected case.
#include "core/wrap/live_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "core/mesh/errors.h"
#include "tests/core/wrap/wrap_test_util.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

using test::edgeWeights;
using test::grid;
using Path = std::vector<VertexId>;

int gid(int i, int j) { return 5 * j + i; }  // grid(4, 4)

// grid(4, 4): the boundary is cheap, bottom row and right column 1, top row and left column
// 0.9, interior edges 10. 0 -> 24 and 24 -> 0 go round the top-left (7.2, against 8 round the
// bottom-right); a seed at 4 forces the bottom-right way (4 + 4).
std::vector<float> ringWeights(const Mesh& mesh) {
  return edgeWeights(mesh, [&](int u, int v) {
    const Vec3 a = mesh.point(u), b = mesh.point(v);
    if ((a.y() == 0 && b.y() == 0) || (a.x() == 4 && b.x() == 4)) return 1.0f;
    if ((a.y() == 4 && b.y() == 4) || (a.x() == 0 && b.x() == 0)) return 0.9f;
    return 10.0f;
  });
}

std::vector<float> randomSymmetricWeights(const Mesh& mesh, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.2f, 3.0f);
  std::vector<float> w(mesh.directedEdgeCount(), -1.0f);
  for (int e = 0; e < mesh.directedEdgeCount(); ++e) {
    if (w[e] >= 0) continue;
    w[e] = u(rng);
    w[mesh.reverseEdge(e)] = w[e];
  }
  return w;
}

Path freshRoute(const Mesh& mesh, const std::vector<float>& w, VertexId a, VertexId b) {
  ShortestPathTree t(mesh);
  t.reset(w, a);
  t.growUntilSettled(b);
  return t.pathTo(b);
}

// The simple-path rule of ALGORITHMS.md section 5, re-derived: the fresh route, or where its
// interior touches a vertex of `others`, the route with those vertices blocked (a, b open).
Path simpleRoute(const Mesh& mesh, const std::vector<float>& w, VertexId a, VertexId b,
                 const std::vector<Path>& others) {
  Path plain = freshRoute(mesh, w, a, b);
  std::vector<uint8_t> blocked(static_cast<size_t>(mesh.vertexCount()), 0);
  for (const Path& p : others)
    for (VertexId v : p) blocked[static_cast<size_t>(v)] = 1;
  bool touches = false;
  for (size_t i = 1; i + 1 < plain.size(); ++i) touches = touches || blocked[plain[i]] != 0;
  if (!touches) return plain;
  blocked[static_cast<size_t>(a)] = blocked[static_cast<size_t>(b)] = 0;
  ShortestPathTree t(mesh);
  t.setBlocked(blocked);
  t.reset(w, a);
  return t.growUntilSettled(b) ? t.pathTo(b) : plain;
}

TEST(LivePath, ScissorsHoverWalksTheFullTree) {
  Mesh mesh(grid(4, 4));
  auto w = ringWeights(mesh);
  LivePath live(mesh, w, {.method = WrapMethod::Scissors});
  ASSERT_TRUE(live.start(0));
  auto p = live.hover(gid(4, 4));
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, (Path{0, 5, 10, 15, 20, 21, 22, 23, 24}));  // 7.2 beats 8 round the bottom
  EXPECT_EQ(*live.hover(4), (Path{0, 1, 2, 3, 4}));
  EXPECT_EQ(*live.hover(gid(2, 2)), (Path{0, 6, 12}));
  EXPECT_EQ(*live.hover(gid(0, 4)), (Path{0, 5, 10, 15, 20}));
  EXPECT_EQ(*live.hover(0), (Path{0}));
  EXPECT_FALSE(live.commit());  // a one-vertex live path
  EXPECT_EQ(live.reason(), NoPathReason::NothingToCommit);
}

TEST(LivePath, LivewireSeveralSeedsAndClosedLoop) {
  Mesh mesh(grid(4, 4));
  auto w = ringWeights(mesh);
  LivePath live(mesh, w);  // livewire is the default
  ASSERT_TRUE(live.start(0));
  ASSERT_TRUE(live.hover(4));
  ASSERT_TRUE(live.commit());
  ASSERT_TRUE(live.hover(24));
  ASSERT_TRUE(live.commit());
  ASSERT_EQ(live.segments().size(), 2u);
  EXPECT_EQ(live.segments()[0], (Path{0, 1, 2, 3, 4}));
  EXPECT_EQ(live.segments()[1], (Path{4, 9, 14, 19, 24}));
  ASSERT_TRUE(live.closeLoop());
  EXPECT_TRUE(live.closed());
  EXPECT_FALSE(live.active());
  EXPECT_EQ(live.segments()[2], (Path{24, 23, 22, 21, 20, 15, 10, 5, 0}));
  const Path loop{0, 1, 2, 3, 4, 9, 14, 19, 24, 23, 22, 21, 20, 15, 10, 5, 0};
  EXPECT_EQ(live.featurePath(), loop);
  EXPECT_DOUBLE_EQ(pathLength(mesh, live.featurePath()), 16.0);
  EXPECT_FALSE(live.hover(12));
  EXPECT_EQ(live.reason(), NoPathReason::Finished);

  // The CLI's one-shot trace gives the same feature.
  TraceResult r = traceFeature(mesh, w, {.seeds = {0, 4, 24}, .closed = true});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.vertexPath, loop);
  EXPECT_EQ(r.seeds, (Path{0, 4, 24}));
  EXPECT_TRUE(r.autoSeeds.empty());
  EXPECT_TRUE(r.closed);
  EXPECT_DOUBLE_EQ(r.length, 16.0);
  // Scissors with several seeds: each segment from its start seed's tree, same feature.
  TraceResult s =
      traceFeature(mesh, w, {.method = WrapMethod::Scissors, .seeds = {0, 4, 24}, .closed = true});
  EXPECT_EQ(s.vertexPath, loop);
}

TEST(LivePath, UndoReopensThenRemovesSeeds) {
  Mesh mesh(grid(4, 4));
  auto w = ringWeights(mesh);
  LivePath live(mesh, w);
  live.start(0);
  live.hover(4);
  live.commit();
  live.hover(24);
  live.commit();
  live.closeLoop();
  ASSERT_TRUE(live.undoLastSeed());  // reopens
  EXPECT_FALSE(live.closed());
  EXPECT_EQ(live.segments().size(), 2u);
  ASSERT_TRUE(live.undoLastSeed());  // removes 24
  EXPECT_EQ(live.seeds().size(), 2u);
  EXPECT_EQ(live.featurePath(), (Path{0, 1, 2, 3, 4}));
  // Live tracing resumes from 4.
  EXPECT_EQ(*live.hover(14), (Path{4, 9, 14}));
  ASSERT_TRUE(live.undoLastSeed());
  EXPECT_FALSE(live.undoLastSeed());
  EXPECT_EQ(live.seeds().size(), 1u);
}

// grid(10, 2): vertex (i, j) has id 11 j + i; the middle row is cheap (1), the rest 10.
std::vector<float> middleRowWeights(const Mesh& mesh) {
  return edgeWeights(mesh, [&](int u, int v) {
    return mesh.point(u).y() == 1 && mesh.point(v).y() == 1 ? 1.0f : 10.0f;
  });
}

TEST(LivePath, LivelaneCommitsAtWindowCrossings) {
  Mesh mesh(grid(10, 2));
  auto w = middleRowWeights(mesh);
  auto mid = [](int i) { return 11 + i; };
  LivePath live(mesh, w, {.method = WrapMethod::Livelane, .window = 3.5});
  ASSERT_TRUE(live.start(mid(0)));
  EXPECT_EQ(*live.hover(mid(2)), (Path{11, 12, 13}));
  EXPECT_EQ(*live.hover(mid(3)), (Path{11, 12, 13, 14}));
  EXPECT_EQ(live.seeds().size(), 1u);
  // (6, 1) lies 6 from the seed: commit to the last inside cursor (3, 1), automatic seed there;
  // in its window (6, 1) is inside.
  EXPECT_EQ(*live.hover(mid(6)), (Path{14, 15, 16, 17}));
  ASSERT_EQ(live.seeds().size(), 2u);
  EXPECT_EQ(live.seeds()[1].vertex, mid(3));
  EXPECT_EQ(live.seeds()[1].kind, SeedKind::Automatic);
  EXPECT_EQ(live.segments()[0], (Path{11, 12, 13, 14}));
  // (10, 1) lies 7 from (3, 1): commit to (6, 1); from (6, 1) it lies 4 > 3.5 with no inside
  // cursor since: the reached window vertex nearest to it, (9, 1), becomes automatic too.
  EXPECT_EQ(*live.hover(mid(10)), (Path{20, 21}));
  ASSERT_EQ(live.seeds().size(), 4u);
  EXPECT_EQ(live.seeds()[2].vertex, mid(6));
  EXPECT_EQ(live.seeds()[3].vertex, mid(9));
  EXPECT_EQ(live.seeds()[3].kind, SeedKind::Automatic);
  live.finish();
  EXPECT_EQ(live.seeds().back().vertex, mid(10));
  EXPECT_EQ(live.seeds().back().kind, SeedKind::User);
  Path row;
  for (int i = 0; i <= 10; ++i) row.push_back(mid(i));
  EXPECT_EQ(live.featurePath(), row);

  TraceResult r = traceFeature(mesh, w,
                               {.method = WrapMethod::Livelane,
                                .cursor = {mid(0), mid(2), mid(3), mid(6), mid(10)},
                                .window = 3.5});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.vertexPath, row);
  EXPECT_EQ(r.seeds, (Path{mid(0), mid(10)}));
  EXPECT_EQ(r.autoSeeds, (Path{mid(3), mid(6), mid(9)}));
  EXPECT_DOUBLE_EQ(r.length, 10.0);
}

TEST(LivePath, LivelaneFirstCursorOutsideUsesNearestWindowVertex) {
  Mesh mesh(grid(10, 2));
  auto w = middleRowWeights(mesh);
  // Window 2.5 around (0, 1); the cursor jumps straight to (10, 1): no inside cursor, so the
  // nearest reached vertex (2, 1), then (4, 1), (6, 1), (8, 1) become automatic seeds.
  TraceResult r =
      traceFeature(mesh, w, {.method = WrapMethod::Livelane, .cursor = {11, 21}, .window = 2.5});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.autoSeeds, (Path{13, 15, 17, 19}));
  EXPECT_EQ(r.seeds, (Path{11, 21}));
  EXPECT_EQ(r.vertexPath.front(), 11);
  EXPECT_EQ(r.vertexPath.back(), 21);
  EXPECT_EQ(r.vertexPath.size(), 11u);
}

TEST(LivePath, DisconnectedSeedsGiveAReasonNotAnException) {
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  g.triangles = {{0, 1, 2}, {3, 4, 5}};
  Mesh mesh(g);
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });
  for (WrapMethod m : {WrapMethod::Scissors, WrapMethod::Livewire, WrapMethod::Livelane}) {
    LivePath live(mesh, w, {.method = m});
    live.start(0);
    EXPECT_FALSE(live.hover(4));
    EXPECT_EQ(live.reason(), NoPathReason::DifferentComponent);
    EXPECT_FALSE(live.reasonText().empty());
    ASSERT_TRUE(live.hover(2));
    ASSERT_TRUE(live.commit());
    // Moving a seed into the other triangle fails and changes nothing.
    EXPECT_FALSE(live.moveSeed(1, 5));
    EXPECT_EQ(live.seeds()[1].vertex, 2);
    EXPECT_EQ(live.featurePath(), (Path{0, 2}));
    TraceResult r = traceFeature(mesh, w, {.method = m, .seeds = {0, 4}, .cursor = {0, 4}});
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.reason, NoPathReason::DifferentComponent);
    EXPECT_FALSE(r.noPathReason.empty());
  }
  EXPECT_THROW(traceFeature(mesh, w, {.seeds = {0, 9}}), InvalidArgument);
  EXPECT_THROW(traceFeature(mesh, w, {.seeds = {0}}), InvalidArgument);
}

TEST(LivePath, EditsRerouteOnlyTheAffectedSegments) {
  Mesh mesh(grid(12, 12, true));
  auto w = randomSymmetricWeights(mesh, 11);
  const int n = 13;
  const Path seeds{0 * n + 1, 3 * n + 10, 10 * n + 11, 11 * n + 2};
  LivePath live(mesh, w);
  live.start(seeds[0]);
  for (size_t i = 1; i < seeds.size(); ++i) {
    ASSERT_TRUE(live.hover(seeds[i]));
    ASSERT_TRUE(live.commit());
  }
  const auto before = live.segments();
  // Change the weights under the LivePath's feet: a fresh route of segment 2 now differs, so
  // an unchanged segment 2 after the move proves it was not re-routed.
  std::vector<float> old = w;
  for (VertexId v : before[2])
    for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e)
      w[e] = w[mesh.reverseEdge(e)] = 50.0f;
  ASSERT_NE(freshRoute(mesh, w, seeds[2], seeds[3]), before[2]);

  const VertexId moved = 5 * n + 6;
  ASSERT_TRUE(live.moveSeed(1, moved));
  EXPECT_EQ(live.seeds()[1].vertex, moved);
  EXPECT_EQ(live.segments()[0], freshRoute(mesh, w, seeds[0], moved));
  EXPECT_EQ(live.segments()[1], freshRoute(mesh, w, moved, seeds[2]));
  EXPECT_EQ(live.segments()[2], before[2]);

  // Delete seed 2: segments 1 and 2 merge into one fresh route, segment 0 stays.
  const auto beforeDelete = live.segments();
  ASSERT_TRUE(live.deleteSeed(2));
  ASSERT_EQ(live.segments().size(), 2u);
  EXPECT_EQ(live.segments()[0], beforeDelete[0]);
  EXPECT_EQ(live.segments()[1], freshRoute(mesh, w, moved, seeds[3]));

  // Insert a seed inside segment 1: split without re-routing, the feature is unchanged.
  const Path feature = live.featurePath();
  const Path seg1 = live.segments()[1];
  ASSERT_GE(seg1.size(), 3u);
  const VertexId mid = seg1[seg1.size() / 2];
  auto index = live.insertSeed(mid);
  ASSERT_TRUE(index);
  EXPECT_EQ(*index, 2);
  EXPECT_EQ(live.seeds()[2].vertex, mid);
  EXPECT_EQ(live.segments().size(), 3u);
  EXPECT_EQ(live.segments()[1].back(), mid);
  EXPECT_EQ(live.segments()[2].front(), mid);
  EXPECT_EQ(live.featurePath(), feature);
  EXPECT_FALSE(live.insertSeed(seeds[0]));  // already a seed
  EXPECT_EQ(live.reason(), NoPathReason::NotOnPath);

  // Closed loop: moving the first seed re-routes segment 0 and the closing segment.
  ASSERT_TRUE(live.closeLoop());
  const auto closedBefore = live.segments();
  const VertexId first = 1 * n + 1;
  ASSERT_TRUE(live.moveSeed(0, first));
  // Segment 0 is routed first (avoiding the untouched 1 and 2), then the closing one.
  const Path seg0 =
      simpleRoute(mesh, w, first, live.seeds()[1].vertex, {closedBefore[1], closedBefore[2]});
  EXPECT_EQ(live.segments()[0], seg0);
  EXPECT_EQ(live.segments()[1], closedBefore[1]);
  EXPECT_EQ(live.segments()[2], closedBefore[2]);
  EXPECT_EQ(live.segments()[3], simpleRoute(mesh, w, live.seeds()[3].vertex, first,
                                            {seg0, closedBefore[1], closedBefore[2]}));
  EXPECT_TRUE(live.feature().repeatedVertices().empty());
  // Deleting the first seed of a loop: the closing segment goes to the new first seed.
  const auto beforeLoopDelete = live.segments();
  ASSERT_TRUE(live.deleteSeed(0));
  EXPECT_EQ(live.seeds().size(), 3u);
  EXPECT_EQ(live.segments().size(), 3u);
  EXPECT_EQ(live.segments().back(),
            simpleRoute(mesh, w, live.seeds()[2].vertex, live.seeds()[0].vertex,
                        {beforeLoopDelete[1], beforeLoopDelete[2]}));
  EXPECT_EQ(live.featurePath().front(), live.featurePath().back());
  EXPECT_TRUE(live.feature().repeatedVertices().empty());
}

TEST(LivePath, LivelaneRemovesTheAutomaticSeedsOfASpike) {
  // A strip; the cursor runs right far past the small window, then comes back: the automatic
  // seeds placed on the way out would make spikes (u -> a -> u). They go, and the segments
  // they joined are routed again as one; the user's first and last seeds stay.
  Mesh mesh(grid(40, 2));
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });
  auto middle = [](int x) { return 41 + x; };
  std::vector<VertexId> cursor;
  for (int x = 5; x <= 25; ++x) cursor.push_back(middle(x));
  for (int x = 24; x >= 12; --x) cursor.push_back(middle(x));
  TraceResult r =
      traceFeature(mesh, w, {.method = WrapMethod::Livelane, .cursor = cursor, .windowEdges = 3.0});
  ASSERT_TRUE(r.found) << r.noPathReason;
  EXPECT_TRUE(r.repeatedVertices.empty());
  EXPECT_EQ(r.vertexPath.front(), middle(5));
  EXPECT_EQ(r.vertexPath.back(), middle(12));
  // No seed is left beyond where the feature ends: those were the spikes' tips.
  for (VertexId a : r.autoSeeds) EXPECT_LE(mesh.point(a).x(), 12.0) << a;
  for (size_t i = 1; i + 1 < r.vertexPath.size(); ++i)
    EXPECT_NE(r.vertexPath[i - 1], r.vertexPath[i + 1]);
  // The path itself does not go past x = 12 either.
  for (VertexId v : r.vertexPath) EXPECT_LE(mesh.point(v).x(), 12.0 + 1e-9) << v;
}

TEST(LivePath, ReportsTheRepeatWhereNoSimpleRouteExists) {
  // Seed 17 sits between the diagonal 0 -> 255 and the way back 255 -> 17: the two walls
  // enclose it, so the path on to 200 cannot avoid the first segment.
  Mesh mesh(grid(15, 15));
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });
  TraceResult r = traceFeature(mesh, w, {.seeds = {0, 255, 17, 200}});
  ASSERT_TRUE(r.found);
  std::map<VertexId, int> visits;
  for (VertexId v : r.vertexPath) ++visits[v];
  std::vector<VertexId> repeated;
  for (const auto& [v, n] : visits)
    if (n > 1) repeated.push_back(v);
  EXPECT_FALSE(repeated.empty());
  EXPECT_EQ(r.repeatedVertices, repeated);
  // A simple route exists for an open feature 0 -> 255 -> 240: none is reported.
  EXPECT_TRUE(traceFeature(mesh, w, {.seeds = {0, 255, 240}}).repeatedVertices.empty());
}

TEST(LivePath, ReversedSeedsGiveTheReversedPathForSymmetricWeights) {
  Mesh mesh(grid(20, 20, true));
  auto w = randomSymmetricWeights(mesh, 5);
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> pick(0, mesh.vertexCount() - 1);
  for (int k = 0; k < 100; ++k) {
    const VertexId a = pick(rng), b = pick(rng);
    if (a == b) continue;
    TraceResult ab = traceFeature(mesh, w, {.seeds = {a, b}});
    TraceResult ba = traceFeature(mesh, w, {.seeds = {b, a}});
    ASSERT_TRUE(ab.found && ba.found);
    Path reversed(ba.vertexPath.rbegin(), ba.vertexPath.rend());
    EXPECT_EQ(ab.vertexPath, reversed) << a << " -> " << b;
  }
}

TEST(LivePath, LivewireOnTheFlyEqualsScissorsFullTree) {
  Mesh mesh(grid(25, 25, true));
  auto w = randomSymmetricWeights(mesh, 21);
  LivePath wire(mesh, w, {.method = WrapMethod::Livewire});
  LivePath scissors(mesh, w, {.method = WrapMethod::Scissors});
  wire.start(338);
  scissors.start(338);
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> pick(0, mesh.vertexCount() - 1);
  for (int k = 0; k < 300; ++k) {
    const VertexId c = pick(rng);
    auto a = wire.hover(c), b = scissors.hover(c);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(*a, *b);
    if (k % 50 == 49) {  // new seeds now and then
      ASSERT_TRUE(wire.commit());
      ASSERT_TRUE(scissors.commit());
    }
  }
  EXPECT_EQ(wire.featurePath(), scissors.featurePath());
}

TEST(LivePath, DeterministicWithTies) {
  Mesh mesh(grid(15, 15));
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });  // ties everywhere
  TraceOptions o{.seeds = {0, 255, 240, 200}, .closed = true};
  TraceResult first = traceFeature(mesh, w, o);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(traceFeature(mesh, w, o).vertexPath, first.vertexPath);
  // Every open segment is the reference tree's path (ties: the lowest (distance, id) parent)
  // unless that path runs over an earlier segment: then it is routed around it.
  ASSERT_EQ(first.segments.size(), 4u);
  std::vector<Path> earlier;
  for (size_t i = 0; i + 1 < first.segments.size(); ++i) {
    const Path& seg = first.segments[i];
    auto ref = test::referenceTree(mesh, w, seg.front());
    const Path reference = test::referencePath(ref, seg.back());
    bool touches = false;
    for (size_t k = 1; k + 1 < reference.size(); ++k)
      for (const Path& p : earlier)
        touches = touches || std::count(p.begin(), p.end(), reference[k]);
    if (!touches) {
      EXPECT_EQ(seg, reference) << i;
    }
    EXPECT_EQ(seg, simpleRoute(mesh, w, seg.front(), seg.back(), earlier)) << i;
    earlier.push_back(seg);
  }
  EXPECT_TRUE(first.repeatedVertices.empty());
  // The closing segment avoids the feature's own vertices (a loop does not run back on itself).
  std::set<VertexId> used;
  for (size_t i = 0; i + 1 < first.segments.size(); ++i)
    used.insert(first.segments[i].begin(), first.segments[i].end());
  const Path& closing = first.segments.back();
  for (size_t i = 1; i + 1 < closing.size(); ++i) EXPECT_EQ(used.count(closing[i]), 0u) << i;
}

// A drag's moves route the segment leaving the moved seed from its fixed far end (reversed):
// with ties everywhere that is the far end's tree path, not the moved seed's, at the same
// cost, and plain (no simple-path re-route); the release (moveSeed) gives the exact routes.
TEST(LivePath, DragSeedRoutesFromTheFixedEnds) {
  Mesh mesh(grid(15, 15, true));
  // Symmetric weights of 1 or 2: ties everywhere, and irregular.
  std::vector<float> w = randomSymmetricWeights(mesh, 3);
  for (float& x : w) x = x < 1.6f ? 1.0f : 2.0f;
  const int n = 16;
  const VertexId a = 1 * n + 1, b = 7 * n + 8, c = 13 * n + 14;
  auto reversed = [](Path p) { return Path(p.rbegin(), p.rend()); };
  // Moves where the tie rule tells the two directions apart (moved -> c is not c -> moved
  // reversed), so the test sees which tree routed.
  Path moves;
  for (VertexId v = 3 * n; v < 12 * n && moves.size() < 4; ++v)
    if (v != a && freshRoute(mesh, w, v, c) != reversed(freshRoute(mesh, w, c, v)))
      moves.push_back(v);
  ASSERT_EQ(moves.size(), 4u);
  LivePath live(mesh, w);
  live.start(a);
  for (VertexId v : {b, c}) {
    ASSERT_TRUE(live.hover(v));
    ASSERT_TRUE(live.commit());
  }
  live.finish();
  for (VertexId moved : moves) {
    ASSERT_TRUE(live.dragSeed(1, moved));
    const Path& in = live.segments()[0];
    EXPECT_EQ(in, freshRoute(mesh, w, a, moved));
    // The far end's plain route, even where it runs over segment 0 (the release fixes that).
    EXPECT_EQ(live.segments()[1], reversed(freshRoute(mesh, w, c, moved)));
  }
  // The release: moveSeed's exact routes.
  const VertexId last = live.seeds()[1].vertex;
  ASSERT_TRUE(live.moveSeed(1, last));
  EXPECT_EQ(live.segments()[1], simpleRoute(mesh, w, last, c, {live.segments()[0]}));
}

// Two seeds and --closed: the closing segment is not the first one reversed but a second
// route, so the loop encloses area; it cannot be shorter (in edges) than the first.
TEST(LivePath, TwoSeedLoopIsARealLoop) {
  Mesh mesh(grid(10, 10));
  auto w = edgeWeights(mesh, [](int, int) { return 1.0f; });
  TraceOptions o{.seeds = {0, 120}, .closed = true};  // (0,0) and (10,10)
  const TraceResult r = traceFeature(mesh, w, o);
  ASSERT_TRUE(r.found);
  ASSERT_EQ(r.segments.size(), 2u);
  std::set<VertexId> first(r.segments[0].begin() + 1, r.segments[0].end() - 1);
  for (size_t i = 1; i + 1 < r.segments[1].size(); ++i)
    EXPECT_EQ(first.count(r.segments[1][i]), 0u);
  EXPECT_GE(r.segments[1].size(), r.segments[0].size());
  EXPECT_GT(r.segments[1].size(), 2u);
  // Where the only way back is the path itself (a strip one triangle wide), it is used.
  Mesh strip(grid(5, 1));
  auto ws = edgeWeights(strip, [](int, int) { return 1.0f; });
  EXPECT_TRUE(traceFeature(strip, ws, TraceOptions{.seeds = {0, 5}, .closed = true}).found);
}

}  // namespace
}  // namespace meshwire::core
