// Euclidean distances between two curves, point to polyline, in model units: mean, RMS and
// max each way, Hausdorff, and the share of points within a tolerance (accuracy reports).
#pragma once

#include <optional>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// A curve is one or more polylines (a feature file may hold several lines); the distance of a
// point to the curve is its distance to the nearest segment of any of them. A polyline of one
// point is that point. A closed line repeats its first point at the end, as exports write it.
using Curve = std::vector<Polyline>;

struct PolylinePoint {
  double distance = 0.0;
  Vec3 closest = Vec3::Zero();
  int polyline = -1;  // -1 only for an empty curve
  int segment = -1;   // index of the segment's first point (0 for a single point)
};

// Exact nearest point of the curve to p (segments clamped at their ends); ties go to the
// first polyline and segment, so the answer is deterministic.
PolylinePoint closestPointOnCurve(const Vec3& p, const Curve& curve);

struct DirectedDistance {
  // Per point of the source curve, polylines in order: distance to the other curve.
  std::vector<double> perPoint;
  // Per point (not length-weighted): each point counts once, as published accuracy studies
  // count measured points; resample first for a length-weighted figure.
  double mean = 0.0;
  double rms = 0.0;
  double max = 0.0;
  // Share of points with distance <= tolerance, when a tolerance was given.
  std::optional<double> withinTolerance;
};

struct CurveDistanceOptions {
  std::optional<double> tolerance;  // model units
};

struct CurveDistance {
  DirectedDistance curveToReference;
  DirectedDistance referenceToCurve;
  // max of the two maxima: the Hausdorff distance taken from the points of each curve to the
  // other's polylines (a measured curve is its points; between points a segment is assumed).
  double hausdorff = 0.0;
};

// Throws core::InvalidArgument when either curve has no point or the tolerance is negative.
CurveDistance compareCurves(const Curve& curve, const Curve& reference,
                            const CurveDistanceOptions& options = {});

// Points of a curve, in order.
int pointCount(const Curve& curve);

}  // namespace meshwire::core
