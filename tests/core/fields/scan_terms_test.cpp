// The scan terms beyond the paper (sections 3.2-3.3 read at a noise-chosen scale, and the
// colour edge field): the noise estimate, the scaled modes' identity on clean meshes, the
// colour field's shape and the symmetry of every mode with colours on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/fields/approximate_curvature.h"
#include "core/fields/color_field.h"
#include "core/fields/edge_costs.h"
#include "core/fields/mesh_fields.h"
#include "core/fields/noise_scale.h"
#include "core/mesh/errors.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

MeshGeometry noisyGrid(int n, double sigma, uint32_t seed) {
  MeshGeometry g = test::grid(n, n, true);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double L = (2.0 + std::sqrt(2.0)) / 3.0;  // unit grid with one diagonal per cell
  for (Vec3& p : g.points) p.z() += sigma * L * noise(rng);
  return g;
}

TEST(NoiseScale, ReadsGaussianHeightNoiseOnAPlane) {
  for (double sigma : {0.05, 0.10, 0.15}) {
    const Mesh mesh(noisyGrid(80, sigma, 3));
    const double estimate = estimateNoise(mesh);
    // About 0.7 sigma (the header's figure), whatever the level.
    EXPECT_NEAR(estimate / sigma, 0.7, 0.15) << sigma;
    EXPECT_GT(smoothingPasses(estimate), 0);
  }
}

// MeshFields hands no face-normal array any more: the estimate computes the ring's normals
// itself, and must read the same bits as from the array (the passes, and so every scaled
// weight, follow from it).
TEST(NoiseScale, FaceNormalArrayChangesNoBit) {
  for (double sigma : {0.05, 0.15}) {
    const Mesh mesh(noisyGrid(40, sigma, 7));
    const double estimate = estimateNoise(mesh);
    ASSERT_GT(estimate, 0.0) << sigma;
    EXPECT_EQ(estimate, estimateNoise(mesh, faceNormalArray(mesh))) << sigma;
  }
}

TEST(NoiseScale, CleanSurfacesReadNoNoise) {
  EXPECT_EQ(estimateNoise(Mesh(test::cube(2.0, 8))), 0.0);
  EXPECT_EQ(estimateNoise(Mesh(test::grid(20, 20))), 0.0);
  // A sphere bends every ring the same way: curvature, not noise.
  EXPECT_EQ(smoothingPasses(estimateNoise(Mesh(test::icosphere(1.0, 3)))), 0);
}

TEST(NoiseScale, SmoothingKeepsUnitNormalsAndZeroPassesIsTheInput) {
  const Mesh mesh(noisyGrid(20, 0.1, 5));
  const auto normals = faceNormalArray(mesh);
  const auto same = smoothFaceNormals(mesh, normals, 0);
  ASSERT_EQ(same.size(), normals.size());
  for (size_t f = 0; f < normals.size(); ++f) EXPECT_EQ(same[f], normals[f]);
  const auto smooth = smoothFaceNormals(mesh, normals, 3);
  double before = 0, after = 0;
  for (size_t f = 0; f < normals.size(); ++f) {
    EXPECT_NEAR(smooth[f].norm(), 1.0, 1e-9);
    before += 1.0 - normals[f].z();
    after += 1.0 - smooth[f].z();
  }
  EXPECT_LT(after, 0.25 * before);  // the plane's normal comes back
}

std::vector<float> weights(const Mesh& mesh, CostMode mode, double colorWeight = 0.0,
                           std::vector<Rgb> colors = {}) {
  FieldOptions options;
  options.cost.mode = mode;
  options.cost.colorWeight = colorWeight;
  MeshFields fields(mesh, options);
  fields.setVertexColors(std::move(colors));
  return fields.update().weight;
}

TEST(ScaledCost, IsTheUnscaledModeBitForBitWithoutNoise) {
  const Mesh mesh(test::cube(2.0, 6));
  EXPECT_EQ(weights(mesh, CostMode::Scaled), weights(mesh, CostMode::EdgeBac));
  EXPECT_EQ(weights(mesh, CostMode::ScaledRobust), weights(mesh, CostMode::Robust));
  EXPECT_EQ(weights(mesh, CostMode::MultiScale), weights(mesh, CostMode::Robust));
  EXPECT_EQ(weights(mesh, CostMode::Peak), weights(mesh, CostMode::Robust));
  EXPECT_EQ(weights(mesh, CostMode::Default), weights(mesh, CostMode::Peak));
}

// On a noisy mesh the local peak does change the scaled-robust weights (a test of the identity
// above that could not tell the two apart would pass with the step left out).
TEST(ScaledCost, PeakReadsTheNoisyEdgeTermOverItsLocalPeak) {
  const Mesh mesh(noisyGrid(30, 0.10, 4));
  ASSERT_GT(smoothingPasses(estimateNoise(mesh)), 0);
  EXPECT_NE(weights(mesh, CostMode::Peak), weights(mesh, CostMode::ScaledRobust));
}

// A stripe of paint two cells wide across a grid.
std::vector<Rgb> stripe(const Mesh& mesh, double y0, double halfWidth) {
  std::vector<Rgb> colors(mesh.vertexCount(), Rgb{230, 220, 200});
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (std::abs(mesh.point(v).y() - y0) <= halfWidth) colors[v] = Rgb{40, 70, 200};
  return colors;
}

class ColorFieldBlur : public ::testing::TestWithParam<ColorBlur> {};

TEST_P(ColorFieldBlur, OneColourIsZeroAndAStripePeaksOnItsCentreLine) {
  const Mesh mesh(test::grid(30, 30, true));
  const std::vector<Rgb> plain(mesh.vertexCount(), Rgb{200, 10, 10});
  for (float x : colorEdgeField(mesh, plain, GetParam())) EXPECT_EQ(x, 0.0f);
  const std::vector<float> field = colorEdgeField(mesh, stripe(mesh, 15.0, 1.0), GetParam());
  // Along a column, the largest value sits on the stripe's centre row, which has no colour
  // gradient of its own: the two borders' gradients merged.
  for (int column : {5, 15, 25}) {
    int best = 0;
    for (int row = 0; row <= 30; ++row)
      if (field[row * 31 + column] > field[best * 31 + column]) best = row;
    EXPECT_EQ(best, 15) << column;
    EXPECT_GT(field[15 * 31 + column], field[16 * 31 + column]) << column;
  }
  EXPECT_THROW(colorEdgeField(mesh, std::vector<Rgb>(3), GetParam()), InvalidArgument);
}

// CIE 1976 Delta E from sRGB in double precision, the reference for the field's float Lab.
double deltaE(const Rgb& p, const Rgb& q) {
  auto lab = [](const Rgb& c) {
    double rgb[3];
    for (int i = 0; i < 3; ++i) {
      const double x = c[i] / 255.0;
      rgb[i] = x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
    }
    const double X = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
    const double Y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    const double Z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
    auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
    return Vec3(116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z)));
  };
  return (lab(p) - lab(q)).norm();
}

// The field is linear in the colour difference: a stripe of one paint on the left half and of
// another on the right (same geometry, two columns of the grid's period apart) read in the
// ratio of their Delta E to the background, to the float Lab conversion's precision.
TEST_P(ColorFieldBlur, ReadsTheStripesInTheRatioOfTheirDeltaE) {
  const Mesh mesh(test::grid(30, 30, true));
  const Rgb background{230, 220, 200}, left{40, 70, 200}, right{200, 90, 30};
  std::vector<Rgb> colors(mesh.vertexCount(), background);
  for (VertexId v = 0; v < mesh.vertexCount(); ++v)
    if (std::abs(mesh.point(v).y() - 15.0) <= 1.0)
      colors[v] = mesh.point(v).x() < 15.0 ? left : right;
  const std::vector<float> field = colorEdgeField(mesh, colors, GetParam());
  const double expected = deltaE(left, background) / deltaE(right, background);
  ASSERT_GT(std::abs(expected - 1.0), 0.05);  // the two paints do differ in contrast
  for (int row : {13, 14, 15, 16, 17})
    EXPECT_NEAR(field[row * 31 + 5] / field[row * 31 + 25], expected, 1e-4 * expected) << row;
}

// The field reads distances in mean edge lengths: the same painted grid 1e20 times smaller
// (squared edge lengths below float's range) or 1e13 times larger gives the same field. The
// default spread only: the Gaussian one shares the BAC blur's float exponent.
TEST(ColorField, DoesNotDependOnTheModelsUnits) {
  const MeshGeometry unit = test::grid(30, 30, true);
  const std::vector<Rgb> colors = stripe(Mesh(unit), 15.0, 1.0);
  const std::vector<float> reference = colorEdgeField(Mesh(unit), colors);
  for (double scale : {1e-20, 1e13}) {  // the mesh refuses coordinates beyond 1e15
    MeshGeometry g = unit;
    for (Vec3& p : g.points) p *= scale;
    const std::vector<float> field = colorEdgeField(Mesh(g), colors);
    ASSERT_EQ(field.size(), reference.size());
    for (size_t v = 0; v < field.size(); ++v) EXPECT_NEAR(field[v], reference[v], 1e-5) << scale;
  }
}

INSTANTIATE_TEST_SUITE_P(Blurs, ColorFieldBlur,
                         ::testing::Values(ColorBlur::TwoPass, ColorBlur::GaussianTwoRing));

TEST(ColorTerm, EveryModeStaysSymmetricAndTheStripeGetsCheaper) {
  const Mesh mesh(noisyGrid(30, 0.05, 9));
  const std::vector<Rgb> colors = stripe(mesh, 15.0, 1.0);
  for (CostMode mode :
       {CostMode::Default, CostMode::Length, CostMode::EdgeBac, CostMode::Robust, CostMode::Scaled,
        CostMode::ScaledRobust, CostMode::Aniso, CostMode::MultiScale, CostMode::Peak}) {
    const std::vector<float> w = weights(mesh, mode, 1.0, colors);
    const std::vector<float> off = weights(mesh, mode, 0.0, colors);
    for (VertexId u = 0; u < mesh.vertexCount(); ++u)
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
        const VertexId v = mesh.edgeTarget(e);
        ASSERT_EQ(w[e], w[mesh.findEdge(v, u)]) << toString(mode);
        ASSERT_GT(w[e], 0.0f) << toString(mode);
        ASSERT_LE(w[e], off[e]) << toString(mode);  // paint only attracts
      }
    // On the stripe's centre row the colour term makes edges cheaper.
    const VertexId a = 15 * 31 + 10, b = a + 1;
    EXPECT_LT(w[mesh.findEdge(a, b)], off[mesh.findEdge(a, b)]) << toString(mode);
  }
}

TEST(ColorTerm, FieldIsKeptOnlyWhileTheTermIsOn) {
  const Mesh mesh(test::grid(10, 10, true));
  FieldOptions options;
  options.cost.colorWeight = 1.0;
  MeshFields fields(mesh, options);
  fields.setVertexColors(stripe(mesh, 5.0, 1.0));
  EXPECT_EQ(fields.update().colorEdge.size(), static_cast<size_t>(mesh.vertexCount()));
  EXPECT_EQ(fields.colorRuns(), 1);
  options.cost.colorWeight = 2.0;
  fields.setOptions(options);
  fields.update();
  EXPECT_EQ(fields.colorRuns(), 1);  // a weight change re-costs only
  options.cost.colorWeight = 0.0;
  fields.setOptions(options);
  EXPECT_TRUE(fields.update().colorEdge.empty());
}

}  // namespace
}  // namespace meshwire::core
