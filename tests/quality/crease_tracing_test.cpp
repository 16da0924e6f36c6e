// Crease tracing quality on real CAD meshes from Debian's CGAL data: for the
// twelve longest crease chains, scissors between the second and second-to-last chain vertex
// with the default parameters; the share of path length on crease edges (dihedral > 30 deg).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/fields/mesh_fields.h"
#include "core/mesh/off_reader.h"
#include "core/retrace/profile_retrace.h"
#include "core/wrap/live_path.h"
#include "tests/quality/crease_ground_truth.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

struct CreaseScore {
  double mean = 0.0;
  int chains = 0;
};

CreaseScore scoreCreases(const Mesh& mesh, std::span<const float> weights) {
  const auto crease = test::creaseEdges(mesh, 30.0);
  const auto chains = test::creaseChains(mesh, crease);
  CreaseScore score;
  for (size_t c = 0; c < chains.size() && c < 12; ++c) {
    const auto& chain = chains[c];
    if (chain.size() < 4) continue;
    TraceOptions options;
    options.method = WrapMethod::Scissors;
    options.seeds = {chain[1], chain[chain.size() - 2]};
    const TraceResult result = traceFeature(mesh, weights, options);
    EXPECT_TRUE(result.found);
    score.mean += test::creaseShare(mesh, crease, result.vertexPath);
    ++score.chains;
  }
  if (score.chains > 0) score.mean /= score.chains;
  return score;
}

Mesh loadCgal(const std::string& name) {
  const std::string path = test::cgalMesh(name);
  if (path.empty()) return Mesh();
  return Mesh(readOff(path).geometry);
}

std::vector<float> weightsFor(const Mesh& mesh, CostMode mode) {
  FieldOptions options;
  options.cost.mode = mode;
  MeshFields fields(mesh, options);
  return fields.update().weight;
}

TEST(CreaseTracing, FandiskDefaultCostFollowsCreases) {
  const Mesh mesh = loadCgal("fandisk.off");
  if (mesh.vertexCount() == 0) GTEST_SKIP() << "libcgal-demo is not installed";
  const CreaseScore defaults = scoreCreases(mesh, weightsFor(mesh, CostMode::Default));
  const CreaseScore length = scoreCreases(mesh, weightsFor(mesh, CostMode::Length));
  const CreaseScore paper = scoreCreases(mesh, weightsFor(mesh, CostMode::Paper));
  EXPECT_EQ(defaults.chains, 12);
  EXPECT_GE(defaults.mean, 0.9995);
  // The anchors of the issue, measured here on the same protocol.
  EXPECT_NEAR(length.mean, 0.63, 0.02);
  EXPECT_LT(paper.mean, length.mean);
  EXPECT_GT(defaults.mean, length.mean);
}

// Meshes the default cost was not designed on: CAD parts with coarse triangulations, where
// vertex curvature alone cannot separate a crease from its neighbours.
class UnseenCadMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(UnseenCadMesh, DefaultCostBeatsLengthAndStaysOnCreases) {
  const Mesh mesh = loadCgal(GetParam());
  if (mesh.vertexCount() == 0) GTEST_SKIP() << "libcgal-demo is not installed";
  const CreaseScore defaults = scoreCreases(mesh, weightsFor(mesh, CostMode::Default));
  const CreaseScore length = scoreCreases(mesh, weightsFor(mesh, CostMode::Length));
  ASSERT_GT(defaults.chains, 0);
  EXPECT_GE(defaults.mean, 0.95) << GetParam();
  EXPECT_GE(defaults.mean, length.mean) << GetParam();
  // README's table: 1.000 on every mesh the default was chosen on.
  EXPECT_GE(defaults.mean, 0.9995) << GetParam();
}

// README's held-out row: the default must not drop below the figures measured before the
// noise-scaled default (the scale reads no noise on these, so the weights are unchanged).
struct HeldOut {
  const char* name;
  double share;
};

class HeldOutCadMesh : public ::testing::TestWithParam<HeldOut> {};

TEST_P(HeldOutCadMesh, DefaultKeepsItsFigure) {
  const Mesh mesh = loadCgal(GetParam().name);
  if (mesh.vertexCount() == 0) GTEST_SKIP() << "libcgal-demo is not installed";
  const CreaseScore defaults = scoreCreases(mesh, weightsFor(mesh, CostMode::Default));
  ASSERT_GT(defaults.chains, 0);
  EXPECT_GE(defaults.mean, GetParam().share - 0.0005) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Cgal, HeldOutCadMesh,
                         ::testing::Values(HeldOut{"rotor_small.off", 1.0},
                                           HeldOut{"ALSTOM_TEST4.off", 1.0},
                                           HeldOut{"fandisk_large.off", 1.0},
                                           HeldOut{"b9_mesh.off", 0.949},
                                           HeldOut{"mech-holes-shark.off", 0.250}));

INSTANTIATE_TEST_SUITE_P(Cgal, UnseenCadMesh,
                         ::testing::Values("anchor.off", "joint.off", "part.off",
                                           "couplingdown.off", "turbine.off", "spool.off",
                                           "rotor.off", "cheese.off"));

// Every CAD mesh of this file: the chosen-on, unseen and held-out rows of README's table.
constexpr const char* kCadMeshes[] = {"fandisk.off",     "anchor.off",          "joint.off",
                                      "part.off",        "couplingdown.off",    "turbine.off",
                                      "spool.off",       "rotor.off",           "cheese.off",
                                      "rotor_small.off", "ALSTOM_TEST4.off",    "fandisk_large.off",
                                      "b9_mesh.off",     "mech-holes-shark.off"};

// The second pass of `trace` (--retrace auto) on these noise-free CAD meshes: their creases are
// chains of mesh edges the first path follows exactly, so every chain's path is kept bit for
// bit (forced on, it moved paths off them: fandisk 0.883, anchor 0.521, b9_mesh 0.670).
TEST(CreaseTracing, SecondPassKeepsEveryCadPath) {
  int chains = 0;
  for (const char* name : kCadMeshes) {
    const Mesh mesh = loadCgal(name);
    if (mesh.vertexCount() == 0) GTEST_SKIP() << "libcgal-demo is not installed";
    ASSERT_EQ(retraceScope(mesh, RetraceMode::Auto), RetraceScope::RunsAcrossTriangles) << name;
    const std::vector<float> weights = weightsFor(mesh, CostMode::Default);
    const auto crease = test::creaseEdges(mesh, 30.0);
    const auto all = test::creaseChains(mesh, crease);
    for (size_t c = 0; c < all.size() && c < 12; ++c) {
      if (all[c].size() < 4) continue;
      TraceOptions options;
      options.method = WrapMethod::Scissors;
      options.seeds = {all[c][1], all[c][all[c].size() - 2]};
      const TraceResult first = traceFeature(mesh, weights, options);
      ASSERT_TRUE(first.found) << name;
      EXPECT_EQ(retraceFeature(mesh, first.feature), first.feature) << name << " chain " << c;
      ++chains;
    }
  }
  EXPECT_GT(chains, 100);
}

// Every cost variant on every CAD mesh above, as README and docs/scan-accuracy.md report them
// (run with --gtest_also_run_disabled_tests; prints markdown rows).
TEST(CreaseTracing, DISABLED_VariantTable) {
  const auto& meshes = kCadMeshes;
  std::printf("| variant |");
  for (const char* name : meshes) std::printf(" %s |", name);
  std::printf("\n");
  std::vector<Mesh> loaded;
  for (const char* name : meshes) loaded.push_back(loadCgal(name));
  for (CostMode mode : {CostMode::Length, CostMode::EdgeBac, CostMode::Robust, CostMode::Scaled,
                        CostMode::ScaledRobust, CostMode::Aniso, CostMode::MultiScale,
                        CostMode::Peak, CostMode::Default}) {
    std::printf("| %s |", toString(mode).c_str());
    for (const Mesh& mesh : loaded) {
      if (mesh.vertexCount() == 0) {
        std::printf(" - |");
        continue;
      }
      std::printf(" %.3f |", scoreCreases(mesh, weightsFor(mesh, mode)).mean);
    }
    std::printf("\n");
  }
}

}  // namespace
}  // namespace meshwire::core
