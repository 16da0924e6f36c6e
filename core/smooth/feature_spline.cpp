// B-spline and seed-spline smoothing: splines built from control points and knots, evaluated
// with Eigen's Spline, sampled by arc length and projected back onto the triangles.
#include "core/smooth/feature_spline.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <unsupported/Eigen/Splines>

#include "core/mesh/errors.h"

namespace meshwire::core {

namespace {

using Spline3 = Eigen::Spline<double, 3>;

// One spline piece with an arc-length table (parameter u_i -> length s_i from the piece start).
struct Piece {
  Spline3 spline;
  std::vector<double> u;
  std::vector<double> s;
  int startPath = -1;  // path index pinned at the piece's start, -1 if none
  int endPath = -1;    // likewise at its end
  double length() const { return s.back(); }
};

// Dense enough that the chord table measures the curve to well below a sample spacing.
constexpr int kTableStepsPerSpan = 24;

void buildTable(Piece& piece, double u0, double u1, int spans) {
  const int steps = kTableStepsPerSpan * std::max(1, spans);
  piece.u.resize(steps + 1);
  piece.s.resize(steps + 1);
  Vec3 prev = piece.spline(u0);
  piece.u[0] = u0;
  piece.s[0] = 0.0;
  for (int i = 1; i <= steps; ++i) {
    const double u = i == steps ? u1 : u0 + (u1 - u0) * i / steps;
    const Vec3 q = piece.spline(u);
    piece.u[i] = u;
    piece.s[i] = piece.s[i - 1] + (q - prev).norm();
    prev = q;
  }
}

// Parameter at arc length `target` from the piece start (linear between table entries).
double parameterAt(const Piece& piece, double target) {
  if (target <= 0.0) return piece.u.front();
  if (target >= piece.s.back()) return piece.u.back();
  const auto it = std::upper_bound(piece.s.begin(), piece.s.end(), target);
  const size_t hi = static_cast<size_t>(it - piece.s.begin());
  const size_t lo = hi - 1;
  const double span = piece.s[hi] - piece.s[lo];
  const double t = span > 0.0 ? (target - piece.s[lo]) / span : 0.0;
  return piece.u[lo] + t * (piece.u[hi] - piece.u[lo]);
}

Spline3::ControlPointVectorType toMatrix(const std::vector<Vec3>& ctrl) {
  Spline3::ControlPointVectorType m(3, static_cast<Eigen::Index>(ctrl.size()));
  for (size_t i = 0; i < ctrl.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = ctrl[i];
  return m;
}

// Clamped B-spline of degree min(3, c - 1) over c >= 2 control points, uniform interior knots:
// interpolates the first and last control point.
Piece clampedPiece(const std::vector<Vec3>& ctrl) {
  const int c = static_cast<int>(ctrl.size());
  const int p = std::min(3, c - 1);
  const int spans = c - p;
  Spline3::KnotVectorType knots(c + p + 1);
  for (int i = 0; i < c + p + 1; ++i) knots(i) = std::clamp(i - p, 0, spans);
  Piece piece{Spline3(knots, toMatrix(ctrl)), {}, {}, -1, -1};
  buildTable(piece, 0.0, spans, spans);
  return piece;
}

// Uniform periodic cubic over a loop of n >= 3 control points: wrapping three of them makes the
// curve close with matching position, tangent and curvature. The wrap starts one point early so
// the curve starts beside the loop's first vertex rather than its second.
Piece periodicPiece(const std::vector<Vec3>& loop) {
  const int n = static_cast<int>(loop.size());
  constexpr int p = 3;
  std::vector<Vec3> ctrl(n + p);
  for (int i = 0; i < n + p; ++i) ctrl[i] = loop[(i - 1 + n) % n];
  Spline3::KnotVectorType knots(n + 2 * p + 1);
  for (int i = 0; i < n + 2 * p + 1; ++i) knots(i) = i;
  Piece piece{Spline3(knots, toMatrix(ctrl)), {}, {}, -1, -1};
  buildTable(piece, p, n + p, n);
  return piece;
}

// Seed-spline pieces. Each seed-to-seed stretch V_0..V_m of the path is one clamped B-spline
// through V_0 and V_m, so every seed is interpolated exactly. To join the pieces smoothly, each
// interior seed S gets one tangent direction T (the chord between the path vertices two steps
// before and after it), and both pieces meeting at S get an extra control point on that line:
// S + h T as the second control point of the piece leaving S, S - h' T as the second-to-last of
// the piece arriving at S. A clamped B-spline's end tangent points from its end control point
// to its neighbour, so the two tangents are collinear (G1 at every seed). h = |V_1 - V_0| / 3
// is the Bezier handle length, keeping the join local. The two ends of an open feature stay
// free (a natural clamped end).
std::vector<Piece> seedSplinePieces(const std::vector<Vec3>& pts, const std::vector<int>& seeds,
                                    bool closed) {
  const int n = static_cast<int>(pts.size());
  auto at = [&](int k) -> const Vec3& {
    return closed ? pts[((k % n) + n) % n] : pts[std::clamp(k, 0, n - 1)];
  };
  auto tangentAt = [&](int i) -> std::optional<Vec3> {
    for (int w : {2, 1}) {
      const Vec3 d = at(i + w) - at(i - w);
      if (d.norm() > 0.0) return Vec3(d.normalized());
    }
    return std::nullopt;
  };
  std::vector<Piece> pieces;
  const int count = static_cast<int>(seeds.size());
  const int pieceCount = closed ? count : count - 1;
  for (int k = 0; k < pieceCount; ++k) {
    const int a = seeds[k];
    const int b = k + 1 < count ? seeds[k + 1] : seeds[0] + n;  // closed: wrap to the first seed
    const int m = b - a;
    const bool freeStart = !closed && a == 0;
    const bool freeEnd = !closed && b == n - 1;
    std::vector<Vec3> ctrl;
    ctrl.push_back(at(a));
    if (!freeStart) {
      if (const auto t = tangentAt(a))
        ctrl.push_back(at(a) + (at(a + 1) - at(a)).norm() / 3.0 * *t);
    }
    for (int j = 1; j < m; ++j) ctrl.push_back(at(a + j));
    if (!freeEnd) {
      if (const auto t = tangentAt(b))
        ctrl.push_back(at(b) - (at(b) - at(b - 1)).norm() / 3.0 * *t);
    }
    ctrl.push_back(at(b));
    Piece piece = clampedPiece(ctrl);
    piece.startPath = a;
    piece.endPath = b % n;
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// Splits `total` sample intervals over the pieces in proportion to their lengths (largest
// remainder), at least one each, so the spacing is nearly uniform along the whole curve.
std::vector<int> distributeIntervals(const std::vector<Piece>& pieces, int total) {
  const int k = static_cast<int>(pieces.size());
  total = std::max(total, k);
  double length = 0.0;
  for (const Piece& p : pieces) length += p.length();
  std::vector<int> n(k, 1);
  if (length <= 0.0) {
    n[0] += total - k;
    return n;
  }
  std::vector<double> remainder(k);
  int assigned = 0;
  for (int i = 0; i < k; ++i) {
    const double share = total * pieces[i].length() / length;
    n[i] = std::max(1, static_cast<int>(std::floor(share)));
    remainder[i] = share - std::floor(share);
    assigned += n[i];
  }
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return remainder[x] > remainder[y]; });
  for (int i = 0; assigned < total; i = (i + 1) % k, ++assigned) ++n[order[i]];
  // Forcing one interval on a very short piece can overshoot: take back from the largest.
  while (assigned > total) {
    const int big = static_cast<int>(std::max_element(n.begin(), n.end()) - n.begin());
    if (n[big] <= 1) break;
    --n[big];
    --assigned;
  }
  return n;
}

class CurveBuilder {
 public:
  CurveBuilder(const Mesh& mesh, const TriangleClosestPoint& surface, bool closed)
      : mesh_(mesh), surface_(surface) {
    curve_.closed = closed;
  }

  void pinned(const SurfacePoint& p, int meshVertex, int pathIndex, bool seed) {
    curve_.points.push_back(p.position);
    curve_.meshVertex.push_back(meshVertex);
    curve_.pathIndex.push_back(pathIndex);
    curve_.isSeed.push_back(seed ? 1 : 0);
    curve_.triangle.push_back(p.triangle);
    curve_.barycentric.push_back(p.barycentric);
  }

  void projected(const Vec3& q) {
    const ClosestPointResult r = surface_.query(q);
    curve_.points.push_back(r.triangle >= 0 ? r.point : q);
    curve_.meshVertex.push_back(-1);
    curve_.pathIndex.push_back(-1);
    curve_.isSeed.push_back(0);
    curve_.triangle.push_back(r.triangle);
    curve_.barycentric.push_back(r.barycentric);
  }

  SmoothedCurve finish() {
    curve_.length = polylineLength(curve_.points, curve_.closed);
    return std::move(curve_);
  }

 private:
  const Mesh& mesh_;
  const TriangleClosestPoint& surface_;
  SmoothedCurve curve_;
};

}  // namespace

std::optional<SmoothMode> parseSmoothMode(std::string_view name) {
  if (name == "none") return SmoothMode::None;
  if (name == "bspline") return SmoothMode::BSpline;
  if (name == "seed-spline") return SmoothMode::SeedSpline;
  return std::nullopt;
}

std::string smoothModeName(SmoothMode mode) {
  switch (mode) {
    case SmoothMode::None:
      return "none";
    case SmoothMode::BSpline:
      return "bspline";
    case SmoothMode::SeedSpline:
      return "seed-spline";
  }
  return "none";
}

// A vertex pinned on the first triangle of its ring (the rule smoothed exports always had).
static SurfacePoint pinnedVertex(const Mesh& mesh, VertexId v) {
  SurfacePoint p;
  p.position = mesh.point(v);
  const auto faces = mesh.ringFaces(v);
  if (!faces.empty()) {
    p.triangle = faces.front();
    for (int k = 0; k < 3; ++k)
      if (mesh.triangle(p.triangle)[k] == v) p.barycentric[k] = 1.0;
  }
  return p;
}

SmoothedCurve smoothFeature(const Mesh& mesh, const TriangleClosestPoint& surface,
                            const std::vector<VertexId>& rawPath,
                            const std::vector<int>& seedPositions, bool closed,
                            const SmoothOptions& options) {
  for (VertexId v : rawPath)
    if (v < 0 || v >= mesh.vertexCount())
      throw InvalidArgument("smoothFeature: vertex id " + std::to_string(v) + " out of range");
  std::vector<SurfacePoint> points;
  for (VertexId v : rawPath) points.push_back(pinnedVertex(mesh, v));
  return smoothCurve(mesh, surface, points, rawPath, seedPositions, closed, options);
}

SmoothedCurve smoothCurve(const Mesh& mesh, const TriangleClosestPoint& surface,
                          const std::vector<SurfacePoint>& rawPoints,
                          const std::vector<int>& rawMeshVertex,
                          const std::vector<int>& seedPositions, bool closed,
                          const SmoothOptions& options) {
  if (rawMeshVertex.size() != rawPoints.size())
    throw InvalidArgument("smoothCurve: one mesh vertex entry per point expected");
  for (int s : seedPositions)
    if (s < 0 || s >= static_cast<int>(rawPoints.size()))
      throw InvalidArgument("smoothFeature: seed position " + std::to_string(s) +
                            " outside the path");
  if (options.sampleSpacing && !(*options.sampleSpacing > 0.0))
    throw InvalidArgument("smoothFeature: sample spacing must be positive");

  std::vector<SurfacePoint> path = rawPoints;
  std::vector<int> pathVertex = rawMeshVertex;
  const bool repeatsFirst =
      closed && path.size() >= 2 && path.front().position == path.back().position;
  if (repeatsFirst) {
    path.pop_back();
    pathVertex.pop_back();
  }
  const int n = static_cast<int>(path.size());
  if (closed && n < 3)
    throw InvalidArgument("smoothFeature: a closed feature needs at least 3 distinct vertices");

  std::set<int> seedSet;
  for (int s : seedPositions) seedSet.insert(repeatsFirst && s == n ? 0 : s);
  if (!closed && n > 0) {
    seedSet.insert(0);
    seedSet.insert(n - 1);
  }
  if (closed && seedSet.empty()) seedSet.insert(0);

  CurveBuilder out(mesh, surface, closed);
  if (n == 0) return out.finish();
  if (options.mode == SmoothMode::None || n == 1) {
    for (int i = 0; i < n; ++i) out.pinned(path[i], pathVertex[i], i, seedSet.count(i) > 0);
    return out.finish();
  }

  std::vector<Vec3> pts(n);
  for (int i = 0; i < n; ++i) pts[i] = path[i].position;

  std::vector<Piece> pieces;
  if (options.mode == SmoothMode::BSpline) {
    if (closed) {
      pieces.push_back(periodicPiece(pts));
    } else {
      pieces.push_back(clampedPiece(pts));
      pieces.back().startPath = 0;
      pieces.back().endPath = n - 1;
    }
  } else {
    pieces = seedSplinePieces(pts, std::vector<int>(seedSet.begin(), seedSet.end()), closed);
  }

  double totalLength = 0.0;
  for (const Piece& p : pieces) totalLength += p.length();
  int intervals = closed ? n : n - 1;
  if (options.sampleSpacing)
    intervals = static_cast<int>(std::lround(totalLength / *options.sampleSpacing));
  if (closed) intervals = std::max(intervals, 3);
  const std::vector<int> perPiece = distributeIntervals(pieces, intervals);

  for (size_t k = 0; k < pieces.size(); ++k) {
    const Piece& piece = pieces[k];
    for (int j = 0; j < perPiece[k]; ++j) {
      if (j == 0 && piece.startPath >= 0) {
        out.pinned(path[piece.startPath], pathVertex[piece.startPath], piece.startPath, true);
        continue;
      }
      const double s = piece.length() * j / perPiece[k];
      out.projected(piece.spline(parameterAt(piece, s)));
    }
  }
  if (!closed) out.pinned(path[n - 1], pathVertex[n - 1], n - 1, true);
  return out.finish();
}

double polylineLength(const std::vector<Vec3>& points, bool closed) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  if (closed && points.size() > 2) length += (points.front() - points.back()).norm();
  return length;
}

double totalTurningAngle(const std::vector<Vec3>& points, bool closed) {
  // Drop repeated points first: a zero-length segment has no direction.
  std::vector<Vec3> p;
  for (const Vec3& q : points)
    if (p.empty() || (q - p.back()).norm() > 0.0) p.push_back(q);
  if (closed && p.size() > 1 && (p.front() - p.back()).norm() == 0.0) p.pop_back();
  const int n = static_cast<int>(p.size());
  if (n < 3) return 0.0;
  double total = 0.0;
  const int first = closed ? 0 : 1;
  const int last = closed ? n : n - 1;
  for (int i = first; i < last; ++i) {
    const Vec3& a = p[(i - 1 + n) % n];
    const Vec3& b = p[i];
    const Vec3& c = p[(i + 1) % n];
    const Vec3 d0 = b - a;
    const Vec3 d1 = c - b;
    total += std::atan2(d0.cross(d1).norm(), d0.dot(d1));
  }
  return total;
}

}  // namespace meshwire::core
