// Point-to-polyline distances by a scan over every segment: curves of a few thousand points
// each compare in milliseconds, so no spatial index is worth its code here.
#include "core/measure/curve_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

// Squared distance from p to segment [a, b] and the closest point.
double segmentDistance2(const Vec3& p, const Vec3& a, const Vec3& b, Vec3& closest) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  // The ends exactly, not a + 1 * (b - a): a curve's own points must be 0 away from it.
  closest = t <= 0.0 ? a : t >= 1.0 ? b : Vec3(a + t * ab);
  return (p - closest).squaredNorm();
}

DirectedDistance directed(const Curve& from, const Curve& to,
                          const std::optional<double>& tolerance) {
  DirectedDistance result;
  result.perPoint.reserve(static_cast<size_t>(pointCount(from)));
  double sum = 0.0, sum2 = 0.0;
  int within = 0;
  for (const Polyline& line : from) {
    for (const Vec3& p : line) {
      const double d = closestPointOnCurve(p, to).distance;
      result.perPoint.push_back(d);
      sum += d;
      sum2 += d * d;
      result.max = std::max(result.max, d);
      if (tolerance && d <= *tolerance) ++within;
    }
  }
  const double n = static_cast<double>(result.perPoint.size());
  result.mean = sum / n;
  result.rms = std::sqrt(sum2 / n);
  if (tolerance) result.withinTolerance = within / n;
  return result;
}

}  // namespace

int pointCount(const Curve& curve) {
  size_t n = 0;
  for (const Polyline& line : curve) n += line.size();
  return static_cast<int>(n);
}

PolylinePoint closestPointOnCurve(const Vec3& p, const Curve& curve) {
  PolylinePoint best;
  double best2 = std::numeric_limits<double>::infinity();
  Vec3 closest;
  for (size_t l = 0; l < curve.size(); ++l) {
    const Polyline& line = curve[l];
    if (line.size() == 1) {
      const double d2 = (p - line[0]).squaredNorm();
      if (d2 < best2) {
        best2 = d2;
        best = {0.0, line[0], static_cast<int>(l), 0};
      }
      continue;
    }
    for (size_t s = 0; s + 1 < line.size(); ++s) {
      const double d2 = segmentDistance2(p, line[s], line[s + 1], closest);
      if (d2 < best2) {
        best2 = d2;
        best = {0.0, closest, static_cast<int>(l), static_cast<int>(s)};
      }
    }
  }
  if (best.polyline >= 0) best.distance = std::sqrt(best2);
  return best;
}

CurveDistance compareCurves(const Curve& curve, const Curve& reference,
                            const CurveDistanceOptions& options) {
  if (pointCount(curve) == 0) throw InvalidArgument("the curve has no points");
  if (pointCount(reference) == 0) throw InvalidArgument("the reference has no points");
  if (options.tolerance && !(*options.tolerance >= 0.0))
    throw InvalidArgument("the tolerance must be a non-negative distance");
  CurveDistance result;
  result.curveToReference = directed(curve, reference, options.tolerance);
  result.referenceToCurve = directed(reference, curve, options.tolerance);
  result.hausdorff = std::max(result.curveToReference.max, result.referenceToCurve.max);
  return result;
}

}  // namespace meshwire::core
