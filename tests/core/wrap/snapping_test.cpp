// Snapping: exact trajectories on a hand-built potential for each strategy, the local-maximum
// invariant on random fields, and crease snapping on real fields (CGAL's fandisk).
#include "core/wrap/snapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "core/fields/mesh_fields.h"
#include "core/mesh/errors.h"
#include "core/mesh/off_reader.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

using Path = std::vector<VertexId>;

int gid(int i, int j) { return 5 * j + i; }  // grid(4, 4)

// All-zero fields (F = 0, cost 0) of the right sizes; tests then set what they need.
FieldSet zeroFields(const Mesh& mesh) {
  FieldSet f;
  f.ac.assign(mesh.vertexCount(), 0.0f);
  f.bac.assign(mesh.vertexCount(), 0.0f);
  f.featureMask.assign(mesh.vertexCount(), 0);
  f.cost.assign(mesh.directedEdgeCount(), 0.0f);
  f.weight.assign(mesh.directedEdgeCount(), 1.0f);
  return f;
}

void setCost(const Mesh& mesh, FieldSet& f, VertexId u, VertexId v, float c) {
  const EdgeId e = mesh.findEdge(u, v);
  ASSERT_GE(e, 0);
  f.cost[e] = c;
}

// Around the centre 12 = (2, 2): BAC 0.5 at (3, 2), 0.6 at (2, 3), 0.3 at (3, 3), 0.7 at (4, 2).
FieldSet handField(const Mesh& mesh) {
  FieldSet f = zeroFields(mesh);
  f.bac[gid(3, 2)] = 0.5f;
  f.bac[gid(2, 3)] = 0.6f;
  f.bac[gid(3, 3)] = 0.3f;
  f.bac[gid(4, 2)] = 0.7f;
  return f;
}

TEST(Snapping, AdjacentFollowsTheCostNotThePotential) {
  Mesh mesh(test::grid(4, 4));
  FieldSet f = handField(mesh);
  f.featureMask[gid(2, 3)] = 1;  // the largest potential by far, but the cheapest direction
  setCost(mesh, f, 12, gid(3, 2), 0.9f);
  setCost(mesh, f, 12, gid(3, 3), 0.9f);  // ties with (3, 2): the lower id 13 wins
  setCost(mesh, f, 12, gid(2, 3), 0.5f);
  SnapResult r = snapVertex(mesh, f, 12);
  // From 13 only (4, 2) has a larger potential; there the climb ends (a local maximum).
  EXPECT_EQ(r.trajectory, (Path{12, 13, 14}));
  EXPECT_EQ(r.start, 12);
  EXPECT_EQ(r.end, 14);
  EXPECT_EQ(r.moves, 2);
}

TEST(Snapping, HopsUsesTheEq5CostOnNonAdjacentPairs) {
  Mesh mesh(test::grid(4, 4));
  FieldSet f = handField(mesh);
  setCost(mesh, f, 12, gid(3, 2), 0.3f);
  setCost(mesh, f, 12, gid(3, 3), 0.3f);
  setCost(mesh, f, 12, gid(2, 3), 0.5f);
  // (4, 2) is two hops from 12. o = (2, 3) (largest BAC around 12), a = (0, 1), b = (2, 0):
  // fd = 1 + cos 90deg = 1, cost = F + wd fd = 0.14 * 0.7 + 0.43 = 0.528 > 0.5.
  SnapResult r = snapVertex(mesh, f, 12, {.strategy = SnapStrategy::Hops, .hops = 2});
  EXPECT_EQ(r.trajectory, (Path{12, 14}));
  // With wd = 0 the pair cost is F alone (0.098) and the adjacent (2, 3) wins; (2, 3) has
  // no larger potential within two hops.
  f.wd = 0.0;  // the weights live in the fields
  SnapResult r0 = snapVertex(mesh, f, 12, {.strategy = SnapStrategy::Hops, .hops = 2});
  EXPECT_EQ(r0.trajectory, (Path{12, 17}));
}

TEST(Snapping, EuclideanDefaultRadiusIsTheFarthestNeighbour) {
  Mesh mesh(test::grid(4, 4));
  FieldSet f = handField(mesh);
  setCost(mesh, f, 12, gid(3, 2), 0.3f);
  setCost(mesh, f, 12, gid(3, 3), 0.3f);
  setCost(mesh, f, 12, gid(2, 3), 0.5f);
  // Radius sqrt 2 around (2, 2) does not hold (4, 2): (2, 3) wins, and around (2, 3) nothing
  // within sqrt 2 has a larger potential.
  SnapResult r = snapVertex(mesh, f, 12, {.strategy = SnapStrategy::Euclidean});
  EXPECT_EQ(r.trajectory, (Path{12, 17}));
  // Radius 2 holds (4, 2) (cost 0.528 as in the hops case).
  SnapResult r2 = snapVertex(mesh, f, 12, {.strategy = SnapStrategy::Euclidean, .radius = 2.0});
  EXPECT_EQ(r2.trajectory.at(1), 14);
  // radiusEdges is in units of L.
  const double L = mesh.meanEdgeLength();
  SnapResult r3 =
      snapVertex(mesh, f, 12, {.strategy = SnapStrategy::Euclidean, .radiusEdges = 2.0 / L});
  EXPECT_EQ(r3.trajectory, r2.trajectory);
}

TEST(Snapping, ConnectedWithinRadiusOnly) {
  // Two triangles 0.5 apart: the other one is within any radius but not connected.
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.5}, {1, 0, 0.5}, {0, 1, 0.5}};
  g.triangles = {{0, 1, 2}, {3, 4, 5}};
  Mesh mesh(g);
  FieldSet f = zeroFields(mesh);
  f.bac[3] = 1.0f;
  SnapResult r = snapVertex(mesh, f, 0, {.strategy = SnapStrategy::Euclidean, .radius = 5.0});
  EXPECT_EQ(r.trajectory, (Path{0}));
  EXPECT_EQ(r.moves, 0);
}

TEST(Snapping, BadInputThrows) {
  Mesh mesh(test::grid(2, 2));
  FieldSet f = zeroFields(mesh);
  EXPECT_THROW(snapVertex(mesh, f, 9), InvalidArgument);
  EXPECT_THROW(snapVertex(mesh, f, 0, {.strategy = SnapStrategy::Hops, .hops = 0}),
               InvalidArgument);
  EXPECT_THROW(snapVertex(mesh, f, 0, {.strategy = SnapStrategy::Euclidean, .radius = -1.0}),
               InvalidArgument);
  EXPECT_EQ(parseSnapStrategy("hops"), SnapStrategy::Hops);
  EXPECT_THROW(parseSnapStrategy("nearest"), InvalidArgument);
}

TEST(Snapping, AlwaysEndsAtALocalMaximumOfThePotential) {
  Mesh mesh(test::icosphere(1.0, 3));
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  FieldSet f = zeroFields(mesh);
  for (float& b : f.bac) b = u(rng);
  for (auto& m : f.featureMask) m = u(rng) > 0.8f;
  for (float& c : f.cost) c = u(rng);
  for (SnapStrategy s : {SnapStrategy::Adjacent, SnapStrategy::Euclidean, SnapStrategy::Hops}) {
    for (VertexId start = 0; start < mesh.vertexCount(); start += 7) {
      SnapResult r = snapVertex(mesh, f, start, {.strategy = s});
      ASSERT_EQ(r.trajectory.front(), start);
      ASSERT_EQ(r.trajectory.back(), r.end);
      ASSERT_EQ(r.moves + 1, static_cast<int>(r.trajectory.size()));
      for (size_t i = 1; i < r.trajectory.size(); ++i)
        ASSERT_GT(f.potential(r.trajectory[i]), f.potential(r.trajectory[i - 1]));
      // Every strategy's candidates contain the one-ring, so the end is a one-ring maximum.
      for (VertexId w : mesh.neighbors(r.end)) ASSERT_LE(f.potential(w), f.potential(r.end));
    }
  }
}

// Ground truth creases: vertices on an edge whose faces meet at more than 30 degrees.
std::vector<uint8_t> creaseVertices(const Mesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.triangle(t)[k], b = mesh.triangle(t)[(k + 1) % 3];
      edgeFaces[std::minmax(a, b)].push_back(t);
    }
  std::vector<uint8_t> crease(mesh.vertexCount(), 0);
  const double limit = std::cos(30.0 * M_PI / 180.0);
  for (const auto& [edge, faces] : edgeFaces)
    if (faces.size() == 2 && mesh.faceNormals()[faces[0]].dot(mesh.faceNormals()[faces[1]]) < limit)
      crease[edge.first] = crease[edge.second] = 1;
  return crease;
}

// Hop distance of every vertex to the nearest crease vertex.
std::vector<int> ringsOff(const Mesh& mesh, const std::vector<uint8_t>& crease) {
  std::vector<int> d(mesh.vertexCount(), -1);
  std::vector<int> queue;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (crease[v]) {
      d[v] = 0;
      queue.push_back(v);
    }
  for (size_t i = 0; i < queue.size(); ++i)
    for (VertexId w : mesh.neighbors(queue[i]))
      if (d[w] < 0) {
        d[w] = d[queue[i]] + 1;
        queue.push_back(w);
      }
  return d;
}

struct SnapStats {
  int starts = 0, hits = 0, moves = 0;
  double share() const { return double(hits) / starts; }
};

SnapStats snapFrom(const Mesh& mesh, const FieldSet& f, const std::vector<uint8_t>& crease,
                   const std::vector<int>& rings, int minRing, int maxRing,
                   const SnapOptions& options) {
  SnapStats s;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (rings[v] < minRing || rings[v] > maxRing) continue;
    SnapResult r = snapVertex(mesh, f, v, options);
    ++s.starts;
    s.hits += crease[r.end];
    s.moves += r.moves;
  }
  return s;
}

// Measured here (fandisk, 712 crease vertices): default fields (normal AC, 1-ring blur), the
// paper's rule alone: ring 2 0.990 (3.24 moves), ring 3 only 0.377, because the 1-ring blur
// leaves BAC = 0 three rings off a crease on flat faces and the climb cannot start. Circle AC: ring
// 2 0.980, ring 3 0.954; moves adjacent 3.46 / 4.64, hops 2.75 / 2.94, euclidean 3 L 2.75 / 3.14.
TEST(Snapping, FandiskStartsOffACreaseEndOnIt) {
  const std::string path = test::cgalMesh("fandisk.off");
  if (path.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  Mesh mesh(readOff(path).geometry);
  const auto crease = creaseVertices(mesh);
  const auto rings = ringsOff(mesh, crease);
  const SnapOptions adjacent{}, hops{.strategy = SnapStrategy::Hops},
      euclidean{.strategy = SnapStrategy::Euclidean, .radiusEdges = 3.0};

  MeshFields defaults(mesh);
  const FieldSet& f = defaults.update();
  SnapOptions paperRule;
  paperRule.coarseToFine = false;
  SnapStats two = snapFrom(mesh, f, crease, rings, 2, 2, paperRule);
  ASSERT_GT(two.starts, 500);
  EXPECT_GE(two.share(), 0.95);
  SnapOptions paperHops = hops, paperEuclidean = euclidean;
  paperHops.coarseToFine = paperEuclidean.coarseToFine = false;
  EXPECT_LT(snapFrom(mesh, f, crease, rings, 2, 2, paperHops).moves, two.moves);
  EXPECT_LT(snapFrom(mesh, f, crease, rings, 2, 2, paperEuclidean).moves, two.moves);
  // Rings 2 and 3 together: the paper's rule alone stalls three rings out (BAC is 0 on the
  // flat faces there); the default coarse-to-fine climb reaches the crease.
  EXPECT_LT(snapFrom(mesh, f, crease, rings, 3, 3, paperRule).share(), 0.6);
  EXPECT_GE(snapFrom(mesh, f, crease, rings, 2, 3, adjacent).share(), 0.95);

  FieldOptions circleOptions;
  circleOptions.curvature.kind = CurvatureKind::Circle;
  MeshFields circle(mesh, circleOptions);
  const FieldSet& fc = circle.update();
  SnapStats both = snapFrom(mesh, fc, crease, rings, 2, 3, paperRule);
  EXPECT_GE(both.share(), 0.95);
  EXPECT_LT(snapFrom(mesh, fc, crease, rings, 2, 3, paperHops).moves, both.moves);
  EXPECT_LT(snapFrom(mesh, fc, crease, rings, 2, 3, paperEuclidean).moves, both.moves);
}

// keepFeatureSign on a CAD mesh (fandisk: 601 convex, 111 concave crease vertices by
// curvatureSign, none flat). Measured: of 2,010 starts two or three rings off a crease, 1,750
// climb to a convex end and 260 to a concave one; with their own end's sign every climb is
// unchanged; with the opposite sign 1,712 ends move, only 127 of them onto a crease of that
// kind, the rest off every crease: on a feature mixing convex and concave creases the rule
// would pull a seed off its crease, so it is opt-in (SnapOptions::keepFeatureSign).
TEST(Snapping, FandiskFeatureSignRedirectsOnlyTheOppositeKind) {
  const std::string path = test::cgalMesh("fandisk.off");
  if (path.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  Mesh mesh(readOff(path).geometry);
  const auto crease = creaseVertices(mesh);
  const auto rings = ringsOff(mesh, crease);
  MeshFields defaults(mesh);
  const FieldSet& f = defaults.update();
  int starts = 0, redirected = 0, onCrease = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (rings[v] < 2 || rings[v] > 3) continue;
    ++starts;
    const SnapResult plain = snapVertex(mesh, f, v);
    const int s = curvatureSign(mesh, plain.end);
    ASSERT_NE(s, 0) << v;
    ASSERT_EQ(snapVertex(mesh, f, v, {}, s).trajectory, plain.trajectory) << v;
    const SnapResult other = snapVertex(mesh, f, v, {}, -s);
    if (other.end == plain.end) continue;
    ++redirected;
    ASSERT_NE(curvatureSign(mesh, other.end), s) << v;
    onCrease += crease[other.end];
  }
  EXPECT_EQ(starts, 2010);
  EXPECT_EQ(onCrease, 127);
  EXPECT_EQ(redirected, 1712);
}

}  // namespace
}  // namespace meshwire::core
