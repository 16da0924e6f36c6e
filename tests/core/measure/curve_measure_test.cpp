// Arc length, turning angles and surface interpolation on shapes with known answers: a square
// loop turns pi/2 at each corner (2 pi in all), a straight run turns 0, a blend is linear.
#include "core/measure/curve_measure.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CurveMeasure, ArcLengthAccumulates) {
  const Polyline p{{0, 0, 0}, {3, 4, 0}, {3, 4, 2}};
  const std::vector<double> s = arcLengths(p);
  EXPECT_EQ(s, (std::vector<double>{0, 5, 7}));
}

TEST(CurveMeasure, SquareLoopTurnsAQuarterAtEachCorner) {
  const Polyline square{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0},
                        {2, 2, 0}, {0, 2, 0}, {0, 0, 0}};
  const std::vector<double> a = turningAngles(square, true);
  EXPECT_NEAR(a[0], kPi / 2, 1e-15);  // the joint of the loop
  EXPECT_NEAR(a[1], 0.0, 1e-15);
  EXPECT_NEAR(a[2], kPi / 2, 1e-15);
  EXPECT_NEAR(a[3], 0.0, 1e-15);
  EXPECT_NEAR(a[4], kPi / 2, 1e-15);
  EXPECT_NEAR(a[5], kPi / 2, 1e-15);
  EXPECT_NEAR(a[6], kPi / 2, 1e-15);
  EXPECT_NEAR(totalTurning(a, true), 2 * kPi, 1e-14);
}

TEST(CurveMeasure, OpenEndsTurnZeroAndRepeatsAreSkipped) {
  const Polyline p{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::vector<double> a = turningAngles(p, false);
  EXPECT_EQ(a[0], 0.0);
  EXPECT_NEAR(a[1], kPi / 2, 1e-15);
  EXPECT_NEAR(a[2], kPi / 2, 1e-15);
  EXPECT_NEAR(a[3], kPi / 2, 1e-15);
  EXPECT_NEAR(a[4], kPi, 1e-15);  // a reversal
  EXPECT_EQ(a[5], 0.0);
  EXPECT_NEAR(totalTurning(a, false), 2.5 * kPi, 1e-14);
}

TEST(CurveMeasure, FieldAtVerticesAndInsideTriangles) {
  const Mesh mesh(MeshGeometry{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}});
  const std::vector<float> field{0.0f, 1.0f, 0.5f};
  EXPECT_EQ(fieldAt(mesh, field, {.vertex = 1}), 1.0);
  const Triangle& t = mesh.triangle(0);
  // Weights on the triangle's own corner order; the value is the same linear blend.
  Eigen::Vector3d w;
  for (int k = 0; k < 3; ++k) w[k] = t[k] == 0 ? 0.5 : (t[k] == 1 ? 0.25 : 0.25);
  EXPECT_NEAR(fieldAt(mesh, field, {.triangle = 0, .barycentric = w}), 0.25 + 0.125, 1e-12);
  EXPECT_THROW(fieldAt(mesh, field, {.triangle = 3}), InvalidArgument);
  EXPECT_THROW(fieldAt(mesh, field, {.vertex = 7}), InvalidArgument);
  EXPECT_THROW(fieldAt(mesh, std::vector<float>{1.0f}, {.vertex = 0}), InvalidArgument);
}

}  // namespace
}  // namespace meshwire::core
