// Blur (eq. 4, Table 1) and costs (eq. 5) against hand computations on tiny meshes, and
// the change tracking of MeshFields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/fields/curvature_blur.h"
#include "core/fields/edge_costs.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/errors.h"
#include "core/mesh/off_reader.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

TEST(Blur, TableOneSigma) {
  EXPECT_EQ(tableSigma(6), 0.85);
  EXPECT_EQ(tableSigma(7), 0.85);
  EXPECT_EQ(tableSigma(8), 1.7);
  EXPECT_EQ(tableSigma(16), 1.7);
  EXPECT_EQ(tableSigma(17), 2.5);
  EXPECT_EQ(tableSigma(36), 2.5);
  EXPECT_EQ(tableSigma(37), 3.5);
}

TEST(Blur, NormalizedKeepsAConstantField) {
  Mesh mesh(test::icosphere(1.0, 2));
  std::vector<float> ones(mesh.vertexCount(), 1.0f);
  for (int rings : {1, 2, 3}) {
    const auto bac = blurCurvature(mesh, ones, {BlurMode::Normalized, rings, {}});
    for (float x : bac) ASSERT_NEAR(x, 1.0f, 1e-6f);
  }
}

// Eq. 4 by hand on a 7-vertex fan (centre 0 and six ring vertices at distance 1 in the
// plane): k = 6, Table 1 sigma = 0.85, BAC(0) = sum_i AC(i) e^{-1/(2 s^2)} / (sqrt(2 pi) s).
TEST(Blur, PaperMatchesHandComputationOnAFan) {
  Mesh mesh(test::fan(6, 1.0, 0.0));
  std::vector<float> ac = {0.9f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  const auto bac = blurCurvature(mesh, ac, {BlurMode::Paper, 1, {}});
  const double s = 0.85;
  const double w = std::exp(-1.0 / (2 * s * s)) / (std::sqrt(2 * M_PI) * s);
  EXPECT_NEAR(bac[0], (0.1 + 0.2 + 0.3 + 0.4 + 0.5 + 0.6) * w, 1e-6);
  // Ring vertex 1: neighbours 0 (distance 1), 2 and 6 (distance 1 too: a regular hexagon).
  EXPECT_NEAR(bac[1], (0.9 + 0.2 + 0.6) * w, 1e-6);
  // The normalized reading on the same fan (sigma 1 L, L = 1): weights over ring + centre,
  // divided by their sum, then the field rescaled so its maximum is 1.
  const auto normalized = blurCurvature(mesh, ac, {BlurMode::Normalized, 1, 1.0});
  ASSERT_DOUBLE_EQ(mesh.meanEdgeLength(), 1.0);
  const double wn = std::exp(-0.5);
  std::vector<double> expected(7);
  expected[0] = (0.9 + wn * 2.1) / (1 + 6 * wn);
  for (int i = 1; i <= 6; ++i) {
    const int prev = i == 1 ? 6 : i - 1, next = i == 6 ? 1 : i + 1;
    expected[i] = (ac[i] + wn * (ac[0] + ac[prev] + ac[next])) / (1 + 3 * wn);
  }
  const double maxExpected = *std::max_element(expected.begin(), expected.end());
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(normalized[i], expected[i] / maxExpected, 1e-6) << i;
}

TEST(Blur, RejectsBadOptions) {
  Mesh mesh(test::fan(6, 1.0, 0.0));
  std::vector<float> ac(7, 0.5f);
  EXPECT_THROW(blurCurvature(mesh, ac, {BlurMode::Normalized, 0, {}}), InvalidArgument);
  EXPECT_THROW(blurCurvature(mesh, ac, {BlurMode::Normalized, 1, -1.0}), InvalidArgument);
}

// A 4-vertex strip: triangles (0,1,2), (1,3,2). BAC = 0.2, 0.9, 0.5, 0.1.
TEST(Cost, DirectionTermAndCostByHand) {
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  g.triangles = {{0, 1, 2}, {1, 3, 2}};
  Mesh mesh(g);
  std::vector<float> bac = {0.2f, 0.9f, 0.5f, 0.1f};
  // Neighbours of 0: 1 (0.9) and 2 (0.5): o = 1, a = (1, 0, 0).
  EXPECT_EQ(strongestNeighbour(mesh, bac, 0), 1);
  const EdgeId e02 = mesh.findEdge(0, 2);
  // BAC(2) > BAC(0): fd = 1 + cos(a, b) with b = (0, 1, 0): 1.
  EXPECT_NEAR(directionTerm(mesh, bac, 1, e02), 1.0, 1e-12);
  const EdgeId e01 = mesh.findEdge(0, 1);
  EXPECT_NEAR(directionTerm(mesh, bac, 1, e01), 2.0, 1e-12);
  // Edge 1 -> 2 from vertex 1: o(1) = 2 (0.5 beats 0.2 and 0.1), BAC(2) < BAC(1):
  // fd = 1 + cos(a, -b) with a = b = (-1, 1, 0): 0.
  const EdgeId e12 = mesh.findEdge(1, 2);
  EXPECT_NEAR(directionTerm(mesh, bac, 2, e12), 0.0, 1e-12);

  CostOptions options;
  options.mode = CostMode::Paper;
  options.threshold = 0.75;
  const EdgeCosts costs = computeEdgeCosts(mesh, bac, options);
  EXPECT_EQ(costs.featureMask, (std::vector<uint8_t>{0, 1, 0, 0}));
  FieldSet fields;
  fields.bac = bac;
  fields.featureMask = costs.featureMask;
  const std::vector<float> cost = edgeCostArray(mesh, fields);
  // cost(0 -> 1) = 0.43 * 1 + 0.43 * 2 + 0.14 * 0.9; cost(0 -> 2) = 0.43 * 1 + 0.14 * 0.5.
  EXPECT_NEAR(cost[e01], 0.43 + 0.86 + 0.126, 1e-6);
  EXPECT_NEAR(cost[e02], 0.43 + 0.07, 1e-6);
  EXPECT_NEAR(cost[e12], 0.14 * 0.5, 1e-6);
  // W = (MAX - cost) / MAX, directed.
  EXPECT_NEAR(costs.weight[e01], (costs.maxCost - cost[e01]) / costs.maxCost, 1e-6);
  EXPECT_NEAR(costs.weight[e12], (costs.maxCost - cost[e12]) / costs.maxCost, 1e-6);
  EXPECT_NEAR(costs.maxCost, 0.43 + 0.86 + 0.126, 1e-6);
  // The weights eq. 5 enters with: only `paper` reads them through W.
  fields.wz = 0.1;
  fields.wd = 0.2;
  fields.wg = 0.3;
  EXPECT_NEAR(edgeCostArray(mesh, fields)[e01], 0.1 * 1 + 0.2 * 2 + 0.3 * 0.9, 1e-6);
}

// Eq. 5 on demand agrees with the definition on every edge of a real mesh, and the paper
// weights and MAX_COST are exactly the ones it implies.
TEST(Cost, OnDemandCostMatchesEquationFiveAndPaperWeights) {
  const std::string path = test::cgalMesh("fandisk.off");
  if (path.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  Mesh mesh(readOff(path).geometry);
  FieldOptions options;
  options.cost.mode = CostMode::Paper;
  options.cost.wz = 0.3;
  options.cost.wd = 0.5;
  options.cost.wg = 0.2;
  MeshFields fields(mesh, options);
  const FieldSet& f = fields.update();
  EXPECT_TRUE(f.cost.empty());  // not resident: 24 bytes a vertex on a scan
  const std::vector<float> cost = edgeCostArray(mesh, f);
  float maxCost = 0.0f;
  for (VertexId u = 0; u < mesh.vertexCount(); ++u) {
    if (mesh.valence(u) == 0) continue;
    const VertexId o = strongestNeighbour(mesh, f.bac, u);
    const Vec3 a = mesh.point(o) - mesh.point(u);
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const VertexId v = mesh.edgeTarget(e);
      const double expected =
          0.3 * f.featureMask[v] + 0.5 * directionTerm(mesh, f.bac, o, e) + 0.2 * f.bac[v];
      ASSERT_NEAR(cost[e], expected, 1e-6) << e;
      ASSERT_EQ(edgeCost(mesh, f, u, a, e), cost[e]);
      maxCost = std::max(maxCost, cost[e]);
    }
  }
  EXPECT_EQ(f.maxCost, maxCost);
  for (EdgeId e = 0; e < mesh.directedEdgeCount(); ++e)
    ASSERT_EQ(f.weight[e], (maxCost - cost[e]) / maxCost) << e;
}

// Per unit length, every crease edge is cheaper than every face edge, and edges far from
// the creases (at a face centre) cost over 50 times a crease edge.
TEST(Cost, DefaultIsSymmetricPositiveAndPrefersFeatureEdges) {
  Mesh mesh(test::cube(1.0, 6));
  MeshFields fields(mesh);
  const FieldSet& f = fields.update();
  double creaseMax = 0.0, faceMin = 1e30, centreMin = 1e30;
  for (EdgeId e = 0; e < mesh.directedEdgeCount(); ++e) {
    ASSERT_GT(f.weight[e], 0.0f);
    ASSERT_FLOAT_EQ(f.weight[e], f.weight[mesh.reverseEdge(e)]);
    const Vec3 a = mesh.point(mesh.edgeSource(e)), b = mesh.point(mesh.edgeTarget(e));
    const Vec3 mid = (a + b) / 2.0;
    int planes = 0;
    for (int k = 0; k < 3; ++k)
      if (std::abs(mid[k]) < 1e-9 || std::abs(mid[k] - 1.0) < 1e-9) ++planes;
    const double perLength = f.weight[e] / ((a - b).norm() / mesh.meanEdgeLength());
    if (planes >= 2) {
      creaseMax = std::max(creaseMax, perLength);
    } else {
      faceMin = std::min(faceMin, perLength);
      if ((a - Vec3(0.5, 0.5, 0.0)).norm() < 1e-9) centreMin = std::min(centreMin, perLength);
    }
  }
  EXPECT_LT(creaseMax, faceMin);
  EXPECT_LT(creaseMax * 50.0, centreMin);
}

TEST(MeshFields, WeightChangeRecomputesCostsOnly) {
  Mesh mesh(test::icosphere(1.0, 2));
  MeshFields fields(mesh);
  fields.update();
  FieldOptions options = fields.options();
  options.cost.wz = 0.5;
  fields.setOptions(options);
  fields.update();
  EXPECT_EQ(fields.curvatureRuns(), 1);
  EXPECT_EQ(fields.blurRuns(), 1);
  EXPECT_EQ(fields.costRuns(), 2);
  options.blur.rings = 2;
  fields.setOptions(options);
  fields.update();
  EXPECT_EQ(fields.curvatureRuns(), 1);
  EXPECT_EQ(fields.blurRuns(), 2);
  EXPECT_EQ(fields.costRuns(), 3);
  options.curvature.kind = CurvatureKind::Circle;
  fields.setOptions(options);
  fields.update();
  EXPECT_EQ(fields.curvatureRuns(), 2);
}

// An imposed field stands for its stage: the blur reads an imposed AC, the costs an imposed
// BAC; option changes of that stage do nothing; clearing returns to computing.
TEST(MeshFields, ImposedFieldsReplaceTheirStage) {
  Mesh mesh(test::icosphere(1.0, 2));
  std::vector<float> mine(static_cast<size_t>(mesh.vertexCount()));
  for (int v = 0; v < mesh.vertexCount(); ++v) mine[v] = std::abs(mesh.point(v).z());
  MeshFields fields(mesh);
  fields.imposeField(FieldStage::Curvature, mine);
  const FieldSet& imposed = fields.update();
  EXPECT_EQ(imposed.ac, mine);
  EXPECT_EQ(imposed.bac, blurCurvature(mesh, mine, fields.options().blur));
  EXPECT_EQ(fields.curvatureRuns(), 0);
  FieldOptions options = fields.options();
  options.curvature.kind = CurvatureKind::Circle;
  fields.setOptions(options);
  fields.update();
  EXPECT_EQ(fields.curvatureRuns(), 0);
  EXPECT_EQ(fields.blurRuns(), 1);

  // BAC imposed: the feature mask is its threshold, the blur options are ignored.
  std::vector<float> strength(mine.size());
  for (size_t v = 0; v < strength.size(); ++v) strength[v] = v % 3 == 0 ? 1.0f : 0.0f;
  fields.imposeField(FieldStage::Blur, strength);
  options.blur.rings = 3;
  fields.setOptions(options);
  const FieldSet& withBac = fields.update();
  EXPECT_EQ(withBac.bac, strength);
  EXPECT_EQ(fields.blurRuns(), 1);
  for (size_t v = 0; v < strength.size(); ++v)
    EXPECT_EQ(withBac.featureMask[v], strength[v] > 0.5f ? 1 : 0) << v;

  fields.imposeField(FieldStage::Curvature, {});
  fields.imposeField(FieldStage::Blur, {});
  const FieldSet& computed = fields.update();
  EXPECT_EQ(fields.curvatureRuns(), 1);
  MeshFields fresh(mesh, options);
  EXPECT_EQ(computed.bac, fresh.update().bac);
  EXPECT_THROW(fields.imposeField(FieldStage::Blur, {1.0f, 2.0f}), InvalidArgument);
}

TEST(MeshFields, NormalizeImposedFieldNamesTheBadVertex) {
  EXPECT_EQ(normalizeImposedField({-2.0f, 1.0f, 0.0f}, 3, "x"),
            (std::vector<float>{1.0f, 0.5f, 0.0f}));
  EXPECT_EQ(normalizeImposedField({0.0f, 0.0f}, 2, "x"), (std::vector<float>{0.0f, 0.0f}));
  try {
    normalizeImposedField({0.0f, NAN, 1.0f}, 3, "point array 'k'");
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("point array 'k': vertex 1"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(normalizeImposedField({1.0f}, 2, "x"), InvalidArgument);
}

TEST(MeshFields, CancelThrows) {
  Mesh mesh(test::icosphere(1.0, 1));
  MeshFields fields(mesh);
  EXPECT_THROW(fields.update([](double) { return false; }), Cancelled);
}

TEST(MeshFields, OneAndTwoThreadsAgree) {
  Mesh mesh(test::icosphere(1.0, 5));
  setenv("MESHWIRE_THREADS", "1", 1);
  MeshFields one(mesh);
  const FieldSet a = one.update();
  setenv("MESHWIRE_THREADS", "2", 1);
  MeshFields two(mesh);
  const FieldSet b = two.update();
  unsetenv("MESHWIRE_THREADS");
  EXPECT_EQ(a.ac, b.ac);
  EXPECT_EQ(a.bac, b.bac);
  EXPECT_EQ(a.weight, b.weight);
}

}  // namespace
}  // namespace meshwire::core

namespace meshwire::core {
namespace {

// An edited Table 1 changes the blur exactly as the hand formula says: the 7-vertex fan's
// centre has k = 6, so its sigma is the table's first entry.
TEST(Blur, EditedSigmaTableIsUsed) {
  Mesh mesh(test::fan(6, 1.0, 0.0));
  std::vector<float> ac = {0.9f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  BlurOptions options{BlurMode::Paper, 1, {}};
  options.sigmaTable = {0.5, 9.0, 9.0, 9.0};
  const auto bac = blurCurvature(mesh, ac, options);
  const double s = 0.5;
  const double w = std::exp(-1.0 / (2 * s * s)) / (std::sqrt(2 * M_PI) * s);
  EXPECT_NEAR(bac[0], 2.1 * w, 1e-6);
  EXPECT_EQ(tableSigma(20, options.sigmaTable), 9.0);
  options.sigmaTable[0] = 0.0;
  EXPECT_THROW(blurCurvature(mesh, ac, options), InvalidArgument);
  // A table edit invalidates the blur (and costs) but not the curvature.
  MeshFields fields(mesh);
  fields.update();
  FieldOptions next = fields.options();
  next.blur.sigmaTable[1] = 2.0;
  fields.setOptions(next);
  fields.update();
  EXPECT_EQ(fields.curvatureRuns(), 1);
  EXPECT_EQ(fields.blurRuns(), 2);
}

}  // namespace
}  // namespace meshwire::core
