// The kinked-profile fit across a traced path (see the header).
#include "core/retrace/crease_profile_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

namespace meshwire::core {
namespace {

constexpr double kShiftStep = 0.05;  // the kink's offset grid, in L
constexpr int kMinWindowVertices = 12;
constexpr double kStationSpacing = 0.4;  // in L
constexpr double kNormalEdges = 2.4;     // the frame's normal: path normals over +- this
constexpr int kTangentStations = 2;      // the tangent: the chord over +- this many stations

// Points every `spacing` of arc length along the polyline, and its last point; the arc
// position of every polyline vertex in `vertexArc`.
std::vector<Vec3> resample(const std::vector<Vec3>& points, double spacing,
                           std::vector<double>& vertexArc) {
  vertexArc.assign(points.size(), 0.0);
  for (size_t i = 0; i + 1 < points.size(); ++i)
    vertexArc[i + 1] = vertexArc[i] + (points[i + 1] - points[i]).norm();
  std::vector<Vec3> out;
  size_t i = 0;
  for (double at = 0.0; at < vertexArc.back(); at += spacing) {
    while (i + 2 < points.size() && vertexArc[i + 1] < at) ++i;
    const double length = vertexArc[i + 1] - vertexArc[i];
    const double t = length > 0.0 ? std::clamp((at - vertexArc[i]) / length, 0.0, 1.0) : 0.0;
    out.push_back(points[i] + t * (points[i + 1] - points[i]));
  }
  out.push_back(points.back());
  return out;
}

// Centred moving average over +- `half` entries, the window shrunk symmetrically at the ends
// so the ends stay where they are.
template <class T>
std::vector<T> movingAverage(const std::vector<T>& values, int half) {
  const int n = static_cast<int>(values.size());
  std::vector<T> out(values.size());
  for (int k = 0; k < n; ++k) {
    const int h = std::min({half, k, n - 1 - k});
    T sum = values[k] * 0.0;
    for (int j = k - h; j <= k + h; ++j) sum += values[j];
    out[k] = sum / static_cast<double>(2 * h + 1);
  }
  return out;
}

struct BandVertex {
  int station;     // nearest reference station
  double x, y, h;  // across, along (arc position), along the normal; in L
};

struct StationFit {
  bool fitted = false;
  double shift = 0.0;  // c, in L
  double kinkF = 0.0;
};

// The fit of one station's window: the best offset c on the grid, refined by a parabola.
StationFit fitStation(std::span<const BandVertex* const> window, double along, double maxShift) {
  StationFit out;
  const int n = static_cast<int>(window.size());
  if (n < kMinWindowVertices) return out;
  using Row = Eigen::Matrix<double, 5, 1>;
  // The smooth part (1, x, x^2, y) is the same for every c: accumulate it once.
  Eigen::Matrix4d smooth = Eigen::Matrix4d::Zero();
  Eigen::Vector4d smoothRhs = Eigen::Vector4d::Zero();
  double hh = 0.0;
  for (const BandVertex* b : window) {
    const Eigen::Vector4d r(1.0, b->x, b->x * b->x, b->y - along);
    smooth += r * r.transpose();
    smoothRhs += r * b->h;
    hh += b->h * b->h;
  }
  const Eigen::LDLT<Eigen::Matrix4d> smoothSolve(smooth);
  const double rssSmooth = std::max(0.0, hh - smoothRhs.dot(smoothSolve.solve(smoothRhs)));
  const int steps = static_cast<int>(std::round(maxShift / kShiftStep));
  std::vector<double> rss(2 * steps + 1);
  for (int i = -steps; i <= steps; ++i) {
    const double c = i * kShiftStep;
    Eigen::Matrix<double, 5, 5> normal = Eigen::Matrix<double, 5, 5>::Zero();
    normal.topLeftCorner<4, 4>() = smooth;
    Row rhs;
    rhs.head<4>() = smoothRhs;
    rhs(4) = 0.0;
    for (const BandVertex* b : window) {
      const double k = std::abs(b->x - c);
      const Eigen::Vector4d r(1.0, b->x, b->x * b->x, b->y - along);
      normal.block<4, 1>(0, 4) += r * k;
      normal(4, 4) += k * k;
      rhs(4) += k * b->h;
    }
    normal.block<1, 4>(4, 0) = normal.block<4, 1>(0, 4).transpose();
    const Row beta = normal.ldlt().solve(rhs);
    rss[i + steps] = std::max(0.0, hh - beta.dot(rhs));
  }
  const int best = static_cast<int>(std::min_element(rss.begin(), rss.end()) - rss.begin());
  double shift = (best - steps) * kShiftStep;
  if (best > 0 && best + 1 < static_cast<int>(rss.size())) {
    const double curvature = rss[best - 1] - 2.0 * rss[best] + rss[best + 1];
    if (curvature > 0.0) shift += kShiftStep * 0.5 * (rss[best - 1] - rss[best + 1]) / curvature;
  }
  const double residualVariance = rss[best] / std::max(1, n - 5);
  const double kinkF = residualVariance > 0.0 ? (rssSmooth - rss[best]) / residualVariance : 0.0;
  // A window that cannot be fitted (its vertices on one line across, say) counts as unfitted.
  if (!std::isfinite(shift) || !std::isfinite(kinkF)) return out;
  out.fitted = true;
  out.shift = shift;
  out.kinkF = kinkF;
  return out;
}

}  // namespace

CreaseProfile fitCreaseProfile(const Mesh& mesh, std::span<const VertexId> path,
                               const ProfileFitOptions& options) {
  CreaseProfile out;
  if (path.size() < 2) return out;
  const double L = mesh.meanEdgeLength();
  const double spacing = kStationSpacing * L;
  const auto stationsPer = [&](double edges) {
    return std::max(0, static_cast<int>(std::round(edges * L / spacing)));
  };

  std::vector<Vec3> points;
  for (VertexId v : path) points.push_back(mesh.point(v));
  std::vector<double> vertexArc;
  const std::vector<Vec3> stations = resample(points, spacing, vertexArc);
  const int K = static_cast<int>(stations.size());
  out.stations = K;

  // The reference curve and its frame.
  const std::vector<Vec3> reference = movingAverage(stations, stationsPer(options.referenceEdges));
  std::vector<double> arc(K, 0.0);
  for (int k = 1; k < K; ++k) arc[k] = arc[k - 1] + (reference[k] - reference[k - 1]).norm();
  auto stationOfArc = [&](double a) {
    return std::clamp(static_cast<int>(std::round(a / spacing)), 0, K - 1);
  };
  std::vector<Vec3> normalSum(K, Vec3::Zero());
  for (size_t i = 0; i < path.size(); ++i)
    normalSum[stationOfArc(vertexArc[i])] += mesh.vertexNormal(path[i]);
  // The normal: the path vertices' normals over a window clamped at the ends (not shrunk like
  // the positions' average: an end station may hold no path vertex of its own).
  std::vector<Vec3> normalMean(K, Vec3::Zero());
  const int normalHalf = stationsPer(kNormalEdges);
  for (int k = 0; k < K; ++k)
    for (int j = std::max(0, k - normalHalf); j <= std::min(K - 1, k + normalHalf); ++j)
      normalMean[k] += normalSum[j];
  std::vector<Vec3> tangent(K), normal(K), across(K);
  for (int k = 0; k < K; ++k) {
    const Vec3 chord = reference[std::min(K - 1, k + kTangentStations)] -
                       reference[std::max(0, k - kTangentStations)];
    tangent[k] = chord.norm() > 0.0 ? Vec3(chord.normalized()) : Vec3::UnitX();
    Vec3 n = normalMean[k] - normalMean[k].dot(tangent[k]) * tangent[k];
    if (n.norm() < 1e-12) n = tangent[k].unitOrthogonal();
    normal[k] = n.normalized();
    across[k] = tangent[k].cross(normal[k]);
  }

  // The band: the path and its rings, each vertex with the path vertex it was reached from
  // (a hash of the band, not a flag per mesh vertex: the work stays local to the feature).
  std::vector<int> origin;
  {
    std::unordered_set<VertexId> inBand;
    for (size_t i = 0; i < path.size(); ++i)
      if (inBand.insert(path[i]).second) {
        out.band.push_back(path[i]);
        origin.push_back(static_cast<int>(i));
      }
    size_t ringStart = 0;
    for (int ring = 1; ring <= options.bandRings; ++ring) {
      const size_t ringEnd = out.band.size();
      for (size_t b = ringStart; b < ringEnd; ++b)
        for (VertexId v : mesh.neighbors(out.band[b]))
          if (inBand.insert(v).second) {
            out.band.push_back(v);
            origin.push_back(origin[b]);
          }
      ringStart = ringEnd;
    }
  }

  // Each band vertex in the frame of its nearest station near the one it was reached from.
  const int searchRadius = stationsPer(options.bandRings + 2.0) + 2;
  std::vector<BandVertex> frame(out.band.size());
  for (size_t b = 0; b < out.band.size(); ++b) {
    const Vec3& p = mesh.point(out.band[b]);
    const int k0 = stationOfArc(vertexArc[origin[b]]);
    int best = k0;
    double bestDistance = 1e300;
    for (int k = std::max(0, k0 - searchRadius); k <= std::min(K - 1, k0 + searchRadius); ++k) {
      const double d = (p - reference[k]).squaredNorm();
      if (d < bestDistance) bestDistance = d, best = k;
    }
    const Vec3 offset = p - reference[best];
    frame[b] = {best, offset.dot(across[best]) / L, (arc[best] + offset.dot(tangent[best])) / L,
                offset.dot(normal[best]) / L};
  }

  // Every station's fit over the band vertices in its window.
  std::vector<const BandVertex*> byAlong(frame.size());
  std::iota(byAlong.begin(), byAlong.end(), frame.data());
  std::sort(byAlong.begin(), byAlong.end(),
            [](const BandVertex* a, const BandVertex* b) { return a->y < b->y; });
  std::vector<double> shift(K, 0.0), kinkF;
  std::vector<const BandVertex*> window;
  size_t lo = 0;
  for (int k = 0; k < K; ++k) {
    const double along = arc[k] / L;
    while (lo < byAlong.size() && byAlong[lo]->y < along - options.alongEdges) ++lo;
    window.clear();
    for (size_t i = lo; i < byAlong.size() && byAlong[i]->y <= along + options.alongEdges; ++i)
      if (std::abs(byAlong[i]->x) <= options.acrossEdges) window.push_back(byAlong[i]);
    const StationFit fit = fitStation(window, along, options.maxShiftEdges);
    if (!fit.fitted) continue;
    ++out.fitted;
    shift[k] = fit.shift;
    kinkF.push_back(fit.kinkF);
  }
  if (!kinkF.empty()) {
    std::nth_element(kinkF.begin(), kinkF.begin() + kinkF.size() / 2, kinkF.end());
    out.medianKinkF = kinkF[kinkF.size() / 2];
  }
  const std::vector<double> smoothShift = movingAverage(shift, stationsPer(options.smoothEdges));

  out.distance.resize(out.band.size());
  for (size_t b = 0; b < out.band.size(); ++b) {
    const BandVertex& v = frame[b];
    const double across = v.x - smoothShift[v.station];
    const double stationAlong = arc[v.station] / L;
    // Beyond the path's ends the distance grows along it too.
    const double beyond = v.station == 0       ? std::max(0.0, stationAlong - v.y)
                          : v.station == K - 1 ? std::max(0.0, v.y - stationAlong)
                                               : 0.0;
    out.distance[b] = std::hypot(across, beyond) * L;
  }
  return out;
}

}  // namespace meshwire::core
