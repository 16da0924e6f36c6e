// compareCurves against answers worked out by hand: parallel lines, concentric polygons whose
// distances follow from their chords, a curve against itself and against a resampled copy.
#include "core/measure/curve_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

Polyline line(const Vec3& a, const Vec3& b, int points) {
  Polyline out;
  for (int i = 0; i < points; ++i) out.push_back(a + (b - a) * (double(i) / (points - 1)));
  return out;
}

Polyline circle(double radius, int n) {
  Polyline out;
  for (int i = 0; i <= n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    out.emplace_back(radius * std::cos(t), radius * std::sin(t), 0.0);
  }
  return out;  // closed: the first point repeated
}

TEST(CurveDistance, ParallelLinesAreOneApartEverywhere) {
  const Curve curve{line({0, 0, 0}, {10, 0, 0}, 11)};
  const Curve reference{line({0, 1, 0}, {10, 1, 0}, 2)};
  const CurveDistance d = compareCurves(curve, reference, {.tolerance = 1.0});
  ASSERT_EQ(d.curveToReference.perPoint.size(), 11u);
  for (double x : d.curveToReference.perPoint) EXPECT_NEAR(x, 1.0, 1e-15);
  EXPECT_NEAR(d.curveToReference.mean, 1.0, 1e-15);
  EXPECT_NEAR(d.curveToReference.rms, 1.0, 1e-15);
  EXPECT_NEAR(d.referenceToCurve.max, 1.0, 1e-15);
  EXPECT_NEAR(d.hausdorff, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(*d.curveToReference.withinTolerance, 1.0);
  const CurveDistance tight = compareCurves(curve, reference, {.tolerance = 0.5});
  EXPECT_DOUBLE_EQ(*tight.curveToReference.withinTolerance, 0.0);
  EXPECT_FALSE(compareCurves(curve, reference).curveToReference.withinTolerance);
}

// Reference x in [5, 15] at y = 1: curve points with x < 5 reach its end point, at
// sqrt((5 - x)^2 + 1); the rest are 1 away.
TEST(CurveDistance, ShiftedLinesClampAtTheSegmentEnd) {
  const Curve curve{line({0, 0, 0}, {10, 0, 0}, 11)};
  const Curve reference{line({5, 1, 0}, {15, 1, 0}, 2)};
  const CurveDistance d = compareCurves(curve, reference, {.tolerance = 1.5});
  double sum = 0, sum2 = 0;
  for (int x = 0; x <= 10; ++x) {
    const double expected = x < 5 ? std::hypot(5.0 - x, 1.0) : 1.0;
    EXPECT_NEAR(d.curveToReference.perPoint[x], expected, 1e-14) << x;
    sum += expected;
    sum2 += expected * expected;
  }
  EXPECT_NEAR(d.curveToReference.mean, sum / 11, 1e-14);
  EXPECT_NEAR(d.curveToReference.rms, std::sqrt(sum2 / 11), 1e-14);
  EXPECT_NEAR(d.curveToReference.max, std::hypot(5.0, 1.0), 1e-14);
  // Within 1.5: x = 4 (sqrt 2) and x = 5..10, 7 of 11 points.
  EXPECT_NEAR(*d.curveToReference.withinTolerance, 7.0 / 11, 1e-15);
  // Back: (5,1) and (15,1) to the curve: 1 and hypot(5, 1).
  EXPECT_NEAR(d.referenceToCurve.perPoint[0], 1.0, 1e-14);
  EXPECT_NEAR(d.referenceToCurve.perPoint[1], std::hypot(5.0, 1.0), 1e-14);
  EXPECT_NEAR(d.hausdorff, std::hypot(5.0, 1.0), 1e-14);
}

// Two regular N-gons on radii R and R + delta with vertices at the same angles. An inner vertex
// projects inside the outer chord's span, onto its line: delta cos(pi/N). An outer vertex
// projects beyond the shorter inner chord, so its nearest point is the inner vertex: delta.
TEST(CurveDistance, CircleAndItsOffsetFollowTheChords) {
  const int n = 64;
  const double r = 10.0, delta = 0.25;
  const Curve inner{circle(r, n)}, outer{circle(r + delta, n)};
  const CurveDistance d = compareCurves(inner, outer);
  const double chordDistance = delta * std::cos(std::numbers::pi / n);
  for (double x : d.curveToReference.perPoint) EXPECT_NEAR(x, chordDistance, 1e-12);
  for (double x : d.referenceToCurve.perPoint) EXPECT_NEAR(x, delta, 1e-12);
  EXPECT_NEAR(d.curveToReference.rms, chordDistance, 1e-12);
  EXPECT_NEAR(d.referenceToCurve.mean, delta, 1e-12);
  EXPECT_NEAR(d.hausdorff, delta, 1e-12);
}

TEST(CurveDistance, ACurveAndItselfAreZeroApart) {
  const Curve curve{circle(3.0, 40)};
  const CurveDistance d = compareCurves(curve, curve, {.tolerance = 0.0});
  EXPECT_EQ(d.curveToReference.max, 0.0);
  EXPECT_EQ(d.referenceToCurve.max, 0.0);
  EXPECT_EQ(d.hausdorff, 0.0);
  EXPECT_DOUBLE_EQ(*d.curveToReference.withinTolerance, 1.0);
}

// Distances are to the polyline, not its points: a finely sampled segment against its two ends.
TEST(CurveDistance, PointsOnTheReferenceSegmentsAreZeroApart) {
  const Curve fine{line({0, 0, 0}, {3, 4, 0}, 101)};
  const Curve coarse{line({0, 0, 0}, {3, 4, 0}, 2)};
  EXPECT_NEAR(compareCurves(fine, coarse).curveToReference.max, 0.0, 1e-14);
  EXPECT_NEAR(compareCurves(coarse, fine).curveToReference.max, 0.0, 1e-14);
}

// A point's distance to a curve of several lines is to the nearest of them.
TEST(CurveDistance, SeveralPolylinesTakeTheNearest) {
  const Curve reference{line({0, 2, 0}, {10, 2, 0}, 2), line({0, -0.5, 0}, {10, -0.5, 0}, 2),
                        Polyline{Vec3(5, 0.1, 0)}};
  const PolylinePoint p = closestPointOnCurve(Vec3(1, 0, 0), reference);
  EXPECT_NEAR(p.distance, 0.5, 1e-15);
  EXPECT_EQ(p.polyline, 1);
  EXPECT_TRUE(p.closest.isApprox(Vec3(1, -0.5, 0)));
  const PolylinePoint single = closestPointOnCurve(Vec3(5, 0, 0), reference);
  EXPECT_NEAR(single.distance, 0.1, 1e-15);
  EXPECT_EQ(single.polyline, 2);
}

TEST(CurveDistance, EmptyCurvesAndNegativeTolerancesAreRejected) {
  const Curve curve{line({0, 0, 0}, {1, 0, 0}, 2)};
  EXPECT_THROW(compareCurves(Curve{}, curve), InvalidArgument);
  EXPECT_THROW(compareCurves(curve, Curve{Polyline{}}), InvalidArgument);
  EXPECT_THROW(compareCurves(curve, curve, {.tolerance = -1.0}), InvalidArgument);
}

}  // namespace
}  // namespace meshwire::core
