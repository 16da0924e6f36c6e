// The kinked-profile fit across a traced path (see the header).
#include "core/retrace/crease_profile_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_set>

#include "core/mesh/parallel_for.h"
#include "core/wrap/feature_path.h"

namespace meshwire::core {
namespace {

constexpr double kShiftStep = 0.05;  // the kink's offset grid, in L
constexpr int kMinWindowVertices = 12;
constexpr double kStationSpacing = 0.4;  // in L
constexpr double kNormalEdges = 2.4;     // the frame's normal: path normals over +- this
constexpr int kTangentStations = 2;      // the tangent: the chord over +- this many stations
// The shared asymmetry reads every this many stations' windows (6.4 L apart, each 16 L long:
// it needs the whole path, not every station).
constexpr int kAsymmetryStride = 16;
// Stations per chunk of the parallel fit: a path shorter than two chunks (26 L) runs on one core.
constexpr int kStationsPerChunk = 32;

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

// One station's window, its residual at every kink offset c on the grid as a quadratic in the
// shared asymmetry s: rss(c, s) = a - 2 b s + q s^2, the five-term model fitted to h - s u|u|
// (the normal equations do not depend on s, so one pass over the window serves every s).
struct StationResiduals {
  std::vector<Eigen::Vector3d> byShift;  // (a, b, q) per c, from -maxShift up
  double smoothRss = 0.0;                // the profile without a kink: 1, x, x^2, y
  int vertices = 0;
  double at(size_t shift, double s) const {
    const Eigen::Vector3d& r = byShift[shift];
    return std::max(0.0, r(0) - 2.0 * r(1) * s + r(2) * s * s);
  }
};

// Without `asymmetric` only a is read (b = q = 0), at half the work: the path's s is 0.
std::optional<StationResiduals> stationResiduals(std::span<const BandVertex* const> window,
                                                 double along, double maxShift, bool asymmetric) {
  const int n = static_cast<int>(window.size());
  if (n < kMinWindowVertices) return std::nullopt;
  using Vec5 = Eigen::Matrix<double, 5, 1>;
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
  StationResiduals out;
  out.vertices = n;
  out.smoothRss = std::max(0.0, hh - smoothRhs.dot(smooth.ldlt().solve(smoothRhs)));
  const int steps = static_cast<int>(std::round(maxShift / kShiftStep));
  for (int i = -steps; i <= steps; ++i) {
    const double c = i * kShiftStep;
    Eigen::Matrix<double, 5, 5> normal = Eigen::Matrix<double, 5, 5>::Zero();
    normal.topLeftCorner<4, 4>() = smooth;
    Vec5 rhs, rhsAsym = Vec5::Zero();  // against h and against u|u|
    rhs.head<4>() = smoothRhs;
    rhs(4) = 0.0;
    double hAsym = 0.0, asymAsym = 0.0;
    for (const BandVertex* b : window) {
      const double u = b->x - c, k = std::abs(u), asym = u * k;
      const Eigen::Vector4d r(1.0, b->x, b->x * b->x, b->y - along);
      normal.block<4, 1>(0, 4) += r * k;
      normal(4, 4) += k * k;
      rhs(4) += k * b->h;
      if (!asymmetric) continue;
      rhsAsym.head<4>() += r * asym;
      rhsAsym(4) += k * asym;
      hAsym += b->h * asym;
      asymAsym += asym * asym;
    }
    normal.block<1, 4>(4, 0) = normal.block<4, 1>(0, 4).transpose();
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> solve(normal);
    const Vec5 beta = solve.solve(rhs);
    if (!asymmetric) {
      out.byShift.emplace_back(hh - beta.dot(rhs), 0.0, 0.0);
      continue;
    }
    const Vec5 betaAsym = solve.solve(rhsAsym);
    out.byShift.emplace_back(hh - beta.dot(rhs), hAsym - rhsAsym.dot(beta),
                             asymAsym - rhsAsym.dot(betaAsym));
  }
  for (const Eigen::Vector3d& r : out.byShift)
    if (!r.allFinite()) return std::nullopt;  // a window on one line across, say
  return out;
}

// The asymmetry s shared by the path: the minimiser of J(s), the sum over stations of each
// station's best residual at s (on a grid of kAsymmetryStep), and the evidence for it against
// s = 0, a likelihood-ratio statistic (J(0) - J(s)) / sigma^2 divided by how many stations see
// each vertex (their windows overlap), so that it reads as one degree of freedom.
constexpr double kAsymmetryMax = 0.1, kAsymmetryStep = 0.001;  // 1 / L
struct SharedAsymmetry {
  double value = 0.0, evidence = 0.0;
};
SharedAsymmetry sharedAsymmetry(const std::vector<std::optional<StationResiduals>>& stations,
                                double stationsPerVertex) {
  const int steps = static_cast<int>(std::round(kAsymmetryMax / kAsymmetryStep));
  std::vector<double> total(2 * steps + 1, 0.0);
  double degreesOfFreedom = 0.0;
  for (const auto& station : stations) {
    if (!station) continue;
    degreesOfFreedom += station->vertices - 6;
    for (int i = -steps; i <= steps; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t c = 0; c < station->byShift.size(); ++c)
        best = std::min(best, station->at(c, i * kAsymmetryStep));
      total[i + steps] += best;
    }
  }
  SharedAsymmetry out;
  const int best = static_cast<int>(std::min_element(total.begin(), total.end()) - total.begin());
  if (degreesOfFreedom <= 0.0 || !(total[best] > 0.0)) return out;
  out.value = (best - steps) * kAsymmetryStep;
  out.evidence =
      (total[steps] - total[best]) / (total[best] / degreesOfFreedom) / stationsPerVertex;
  return out;
}

struct StationFit {
  bool fitted = false;
  double shift = 0.0;  // c, in L
  double kinkF = 0.0;
};

// The station's best offset c on the grid at asymmetry s, refined by a parabola.
StationFit bestShift(const StationResiduals& station, double s, double maxShift) {
  StationFit out;
  std::vector<double> rss(station.byShift.size());
  for (size_t c = 0; c < rss.size(); ++c) rss[c] = station.at(c, s);
  const int steps = static_cast<int>(rss.size() / 2);
  const int best = static_cast<int>(std::min_element(rss.begin(), rss.end()) - rss.begin());
  double shift = (best - steps) * kShiftStep;
  if (best > 0 && best + 1 < static_cast<int>(rss.size())) {
    const double curvature = rss[best - 1] - 2.0 * rss[best] + rss[best + 1];
    if (curvature > 0.0) shift += kShiftStep * 0.5 * (rss[best - 1] - rss[best + 1]) / curvature;
  }
  const double residualVariance = rss[best] / std::max(1, station.vertices - 5);
  const double kinkF =
      residualVariance > 0.0 ? (station.smoothRss - rss[best]) / residualVariance : 0.0;
  if (!std::isfinite(shift) || !std::isfinite(kinkF)) return out;
  out.fitted = true;
  out.shift = std::clamp(shift, -maxShift, maxShift);
  out.kinkF = kinkF;
  return out;
}

}  // namespace

CreaseProfile fitCreaseProfile(const Mesh& mesh, std::span<const VertexId> path,
                               const ProfileFitOptions& options) {
  CreaseProfile out;
  const double L = mesh.meanEdgeLength();
  // A mesh without a length scale (every vertex at one point), or a path whose length
  // overflows, has no crease to fit.
  if (path.size() < 2 || !(L > 0.0) || !std::isfinite(L) || !std::isfinite(pathLength(mesh, path)))
    return out;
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
    const double at = std::round(a / spacing);
    return std::isfinite(at) ? static_cast<int>(std::clamp(at, 0.0, K - 1.0)) : 0;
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

  // How far the reference turns within each station's window (signed, so a noisy reference's
  // wiggles cancel): where it bends by more than maxWindowTurnDegrees the window no longer
  // sees one straight stretch of crease (a tight bend, a corner: on a circular valley of
  // radius 5 L the fit lands off the crease), so the station is not fitted, does not inform
  // the shared asymmetry, and keeps the first path's offset.
  std::vector<double> turned(K, 0.0);
  for (int k = 1; k < K; ++k)
    turned[k] = turned[k - 1] + std::atan2(tangent[k - 1].cross(tangent[k]).dot(normal[k]),
                                           tangent[k - 1].dot(tangent[k]));
  const int windowStations = stationsPer(options.alongEdges);
  const double maxTurn = options.maxWindowTurnDegrees * std::acos(-1.0) / 180.0;
  std::vector<bool> tooCurved(K);
  for (int k = 0; k < K; ++k)
    tooCurved[k] = std::abs(turned[std::min(K - 1, k + windowStations)] -
                            turned[std::max(0, k - windowStations)]) > maxTurn;

  // Every station's residuals over the band vertices in its window, and over a window about
  // as wide as the band for the shared asymmetry.
  std::vector<const BandVertex*> byAlong(frame.size());
  std::iota(byAlong.begin(), byAlong.end(), frame.data());
  std::sort(byAlong.begin(), byAlong.end(),
            [](const BandVertex* a, const BandVertex* b) { return a->y < b->y; });
  // The windows of station k: within acrossEdges (the kink's) and asymmetryAcrossEdges, and
  // along at most pastEndEdges past the path's ends (see the option).
  std::vector<std::pair<size_t, size_t>> alongRange(K);
  const double pathEnd = arc[K - 1] / L;
  for (int k = 0, lo = 0, hi = 0; k < K; ++k) {
    const double along = arc[k] / L;
    const double from = std::max(-options.pastEndEdges, along - options.alongEdges);
    const double to = std::min(pathEnd + options.pastEndEdges, along + options.alongEdges);
    while (lo < static_cast<int>(byAlong.size()) && byAlong[lo]->y < from) ++lo;
    hi = std::max(hi, lo);
    while (hi < static_cast<int>(byAlong.size()) && byAlong[hi]->y <= to) ++hi;
    alongRange[k] = {lo, hi};
  }
  // Every `stride`-th station's residuals over its window `halfWidth` across. The windows are
  // independent, so they are split over the cores, with the same numbers as one after another
  // (a 2,478-vertex path on the 2.4M bunny: the fit 497 ms on one core, 330 ms on two).
  const auto residualsOf = [&](int stride, double halfWidth, bool asymmetric) {
    std::vector<std::optional<StationResiduals>> residuals(K);
    const int count = (K + stride - 1) / stride;
    parallelFor(
        count,
        [&](int begin, int end) {
          std::vector<const BandVertex*> window;
          for (int i = begin; i < end; ++i) {
            const int k = i * stride;
            if (tooCurved[k]) continue;
            window.clear();
            for (size_t j = alongRange[k].first; j < alongRange[k].second; ++j)
              if (std::abs(byAlong[j]->x) <= halfWidth) window.push_back(byAlong[j]);
            residuals[k] = stationResiduals(window, arc[k] / L, options.maxShiftEdges, asymmetric);
          }
        },
        kStationsPerChunk);
    return residuals;
  };
  const SharedAsymmetry asymmetry =
      sharedAsymmetry(residualsOf(kAsymmetryStride, options.asymmetryAcrossEdges, true),
                      2.0 * options.alongEdges / (kStationSpacing * kAsymmetryStride));
  out.asymmetryEvidence = asymmetry.evidence;
  if (asymmetry.evidence >= options.minAsymmetryEvidence) out.asymmetry = asymmetry.value;
  const std::vector<std::optional<StationResiduals>> narrow =
      residualsOf(1, options.acrossEdges, out.asymmetry != 0.0);

  std::vector<double> shift(K, 0.0), kinkF;
  for (int k = 0; k < K; ++k) {
    if (tooCurved[k]) {
      shift[k] = (stations[k] - reference[k]).dot(across[k]) / L;
      continue;
    }
    if (!narrow[k]) continue;
    const StationFit fit = bestShift(*narrow[k], out.asymmetry, options.maxShiftEdges);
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
  out.crease.resize(K);
  for (int k = 0; k < K; ++k) out.crease[k] = reference[k] + smoothShift[k] * L * across[k];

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
