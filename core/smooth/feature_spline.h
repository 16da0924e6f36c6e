// Post-processing of a traced feature (paper 3.4.3, ALGORITHMS.md section 6): a B-spline over
// the vertex path (bspline) or through every seed (seed-spline), sampled and put back on the mesh.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/surface_point.h"
#include "core/smooth/closest_point.h"

namespace meshwire::core {

enum class SmoothMode { None, BSpline, SeedSpline };

// "none", "bspline", "seed-spline" (the CLI's --smooth values).
std::optional<SmoothMode> parseSmoothMode(std::string_view name);
std::string smoothModeName(SmoothMode mode);

struct SmoothOptions {
  SmoothMode mode = SmoothMode::None;
  // Target distance between samples along the curve, model units (> 0). Unset: as many
  // samples as the path has vertices.
  std::optional<double> sampleSpacing;
};

// Samples in curve order. A closed curve does not repeat its first sample at the end.
// The per-sample vectors all have points.size() entries.
struct SmoothedCurve {
  std::vector<Vec3> points;
  std::vector<int> meshVertex;  // the vertex a pinned sample sits on, -1 for projected samples
  std::vector<int> pathIndex;   // index into the (de-duplicated) path for pinned samples, else -1
  std::vector<uint8_t> isSeed;  // 1 for pinned seeds (and the two ends of an open feature)
  std::vector<int> triangle;    // surface triangle holding the sample (-1: isolated vertex)
  std::vector<Eigen::Vector3d> barycentric;  // weights of triangle(t)[0..2]
  double length = 0.0;                       // polylineLength(points, closed)
  bool closed = false;
};

// path: consecutive vertices adjacent (a closed path may or may not repeat its first vertex at
// the end). seedPositions: indices into path of the user and automatic seeds (any order).
// None: the vertex path itself. BSpline: clamped cubic B-spline with the path vertices as
// control points (ends pinned on their vertices); closed: periodic, pins nothing.
// SeedSpline: passes exactly through every seed (and the ends of an open feature), G1 at each.
// Sample order: an open curve runs from path[0] to path.back(); a closed bspline starts at
// (P[n-1] + 4 P[0] + P[1]) / 6, beside path[0]; a closed seed-spline starts at its lowest seed.
// With None the samples are the path vertices and sampleSpacing is ignored.
// Every sample that is not pinned is projected onto the surface with `surface`.
// Throws InvalidArgument on ids or seed positions out of range, a non-positive spacing, or a
// closed path with fewer than 3 distinct vertices.
SmoothedCurve smoothFeature(const Mesh& mesh, const TriangleClosestPoint& surface,
                            const std::vector<VertexId>& path,
                            const std::vector<int>& seedPositions, bool closed,
                            const SmoothOptions& options);

// The same over a polyline of surface points (a refined curve): `meshVertex` per point (-1 off
// vertices); pinned samples keep their point's triangle and weights. A closed curve may
// repeat its first point at the end.
SmoothedCurve smoothCurve(const Mesh& mesh, const TriangleClosestPoint& surface,
                          const std::vector<SurfacePoint>& points,
                          const std::vector<int>& meshVertex,
                          const std::vector<int>& seedPositions, bool closed,
                          const SmoothOptions& options);

// Sum of segment lengths; closed adds the segment from the last point back to the first.
double polylineLength(const std::vector<Vec3>& points, bool closed);
// Sum over interior points (every point if closed) of the angle between incoming and outgoing
// segments, radians; zero-length segments are skipped.
double totalTurningAngle(const std::vector<Vec3>& points, bool closed);

}  // namespace meshwire::core
