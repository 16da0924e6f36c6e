// The scan-part height field: each feature's profile is a function of the distance to its
// centre curve, rasterised on the grid so a vertex only visits the curves near it.
#include "core/sample/scan_part_generator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

using Eigen::Vector2d;
constexpr double kWidth = 20.0, kDepth = 16.0;
constexpr double kPi = std::numbers::pi;

struct FeatureSpec {
  const char* name;
  ScanFeatureKind kind;
  double bendDegrees;
  double roundingInL;  // rho / L
  double fadeInL;      // w / L
  bool weak;
  std::function<Vector2d(double)> curve;  // t in [0, 1] -> (x, y) as fractions of kWidth
};

// The close pair's centre curve and the walls' offset from it (fractions of kWidth): the
// walls run 0.035 apart, about 6 L at the default resolution.
constexpr double kChannelHalfWidth = 0.0175;
constexpr double kChannelFadeInL = 6.0;  // the stronger wall's; the weaker fades longer
Vector2d channelCentre(double t) {
  return Vector2d(0.06 + 0.46 * t, 0.52 + 0.025 * std::sin(2 * kPi * t));
}
Vector2d channelWall(double t, double side) {
  const double dt = 1e-6;
  const Vector2d tangent = (channelCentre(t + dt) - channelCentre(t - dt)).normalized();
  return channelCentre(t) + side * kChannelHalfWidth * Vector2d(-tangent.y(), tangent.x());
}

// Layout at the default resolution (200 cells along x, L about 1.14 cells): every line is
// 70 to 130 edges long, curved (radii 30 to 60 edges), and at least 10 edges from the others
// except the close pair, whose lines run about 6 edges apart.
std::vector<FeatureSpec> featureSpecs() {
  using K = ScanFeatureKind;
  return {
      {"ridge-convex-s-28deg", K::Convex, 28, 0, 5, false,
       [](double t) { return Vector2d(0.06 + 0.50 * t, 0.12 + 0.035 * std::sin(2 * kPi * t)); }},
      {"crease-concave-arc-23deg", K::Concave, 23, 0, 5, false,
       [](double t) {
         const double a = (15.0 + 150.0 * t) * kPi / 180.0;
         return Vector2d(0.78 + 0.16 * std::cos(a), 0.06 + 0.16 * std::sin(a));
       }},
      {"fissure-concave-wave-35deg", K::Concave, 35, 1.0, 4, false,
       [](double t) { return Vector2d(0.06 + 0.46 * t, 0.36 + 0.03 * std::sin(3 * kPi * t)); }},
      {"ridge-convex-arc-15deg", K::Convex, 15, 0, 5, false,
       [](double t) { return Vector2d(0.60 + 0.34 * t, 0.32 + 0.06 * std::sin(kPi * t)); }},
      // The close pair: the walls of one channel, a flat floor between (see channelHeight); the
      // weaker wall spans the middle 80% of the stronger, so its seeds lie beside the strong
      // wall rather than where the two walls' end caps meet.
      {"pair-strong-concave-35deg", K::Concave, 35, 0, kChannelFadeInL, false,
       [](double t) { return channelWall(t, +1.0); }},
      {"pair-weak-concave-20deg", K::Concave, 20, 0, kChannelFadeInL, true,
       [](double t) { return channelWall(0.1 + 0.8 * t, -1.0); }},
      {"crease-concave-40deg", K::Concave, 40, 0, 5, false,
       [](double t) { return Vector2d(0.62 + 0.32 * t, 0.52 + 0.04 * std::cos(1.5 * kPi * t)); }},
      {"painted-stroke", K::Painted, 0, 0, 0, false,
       [](double t) { return Vector2d(0.10 + 0.60 * t, 0.68 + 0.06 * std::sin(kPi * t)); }},
  };
}

// A centre curve sampled finely (chord error far below L) with its bounding box.
struct Curve {
  std::vector<Vector2d> points;
  Vector2d lo, hi;
  double distance(const Vector2d& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < points.size(); ++i) best = std::min(best, segment(p, i));
    return best;
  }
  double segment(const Vector2d& p, size_t i) const {
    const Vector2d ab = points[i + 1] - points[i];
    const double t = std::clamp((p - points[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (points[i] + t * ab - p).norm();
  }
};

// The profile F of the header: slope 1 at the line, 0 at |d| = w, constant beyond.
double profile(double d, double rho, double w) {
  auto g = [rho](double x) { return std::sqrt(x * x + rho * rho) - rho; };
  const double gw = g(w);
  if (d >= w) return gw / 2.0;
  const double gd = g(d);
  return gd - gd * gd / (2.0 * gw);
}

double base(double x, double y) {
  return 0.3 * std::sin(2 * kPi * x / 14.0) * std::cos(2 * kPi * y / 18.0);
}

const std::array<uint8_t, 3> kBackground{230, 220, 200}, kPaint{40, 70, 200};

}  // namespace

ScanPart generateScanPart(const ScanPartOptions& options) {
  const int nx = options.resolution;
  if (nx < 60 || nx > 2000)
    throw InvalidArgument("scan-part resolution must be in [60, 2000], got " + std::to_string(nx));
  if (!(options.noise >= 0.0 && options.noise <= 1.0))
    throw InvalidArgument("scan-part noise must be in [0, 1] (a fraction of the edge length)");
  const double h = kWidth / nx;
  const int ny = static_cast<int>(std::lround(kDepth / h));
  const int stride = nx + 1;
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::bernoulli_distribution coin(0.5);

  // Jittered grid; boundary vertices slide along their side only, so the part stays a
  // rectangle. Each cell's diagonal is random, so the triangulation has no preferred line.
  std::vector<Vector2d> xy(static_cast<size_t>(stride) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double dx = (i == 0 || i == nx) ? 0.0 : jitter(rng);
      const double dy = (j == 0 || j == ny) ? 0.0 : jitter(rng);
      xy[j * stride + i] = Vector2d((i + dx) * h, (j + dy) * h);
    }
  ScanPart part;
  MeshGeometry& g = part.sample.geometry;
  double lengthSum = 0.0;
  int edges = 0;
  auto edge = [&](int a, int b) {
    lengthSum += (xy[a] - xy[b]).norm();
    ++edges;
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int v = j * stride + i;
      if (i < nx) edge(v, v + 1);
      if (j < ny) edge(v, v + stride);
      if (i < nx && j < ny) {
        const int a = v, b = v + 1, c = v + stride + 1, d = v + stride;
        if (coin(rng)) {
          g.triangles.push_back({a, b, c}), g.triangles.push_back({a, c, d});
          edge(a, c);
        } else {
          g.triangles.push_back({a, b, d}), g.triangles.push_back({b, c, d});
          edge(b, d);
        }
      }
    }
  const double L = lengthSum / edges;
  part.edgeLength = L;

  const std::vector<FeatureSpec> specs = featureSpecs();
  std::vector<Curve> curves(specs.size());
  for (size_t f = 0; f < specs.size(); ++f) {
    Curve& c = curves[f];
    const int samples = 8 * nx;
    for (int s = 0; s <= samples; ++s)
      c.points.push_back(kWidth * specs[f].curve(double(s) / samples));
    c.lo = c.hi = c.points.front();
    for (const Vector2d& p : c.points) c.lo = c.lo.cwiseMin(p), c.hi = c.hi.cwiseMax(p);
  }

  // Distance from every vertex to every curve within reach of its profile (w + a cell):
  // each segment visits the grid cells around it, the jitter being under half a cell.
  const size_t n = xy.size();
  std::vector<std::vector<float>> dist(specs.size());
  for (size_t f = 0; f < specs.size(); ++f) {
    // The pair's walls are read as far as the weaker one fades (tan 35 / tan 20 times 8 L).
    const double fade = specs[f].fadeInL * (f == 4 || f == 5 ? 2.0 : 1.0);
    const double reach = std::max(fade, 1.5) * L + 2.0 * kChannelHalfWidth * kWidth + h;
    dist[f].assign(n, std::numeric_limits<float>::infinity());
    const Curve& c = curves[f];
    for (size_t s = 0; s + 1 < c.points.size(); ++s) {
      const Vector2d lo = c.points[s].cwiseMin(c.points[s + 1]).array() - reach;
      const Vector2d hi = c.points[s].cwiseMax(c.points[s + 1]).array() + reach;
      const int i0 = std::max(0, static_cast<int>(std::floor(lo.x() / h)));
      const int i1 = std::min(nx, static_cast<int>(std::ceil(hi.x() / h)));
      const int j0 = std::max(0, static_cast<int>(std::floor(lo.y() / h)));
      const int j1 = std::min(ny, static_cast<int>(std::ceil(hi.y() / h)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const int v = j * stride + i;
          dist[f][v] = std::min(dist[f][v], static_cast<float>(c.segment(xy[v], s)));
        }
    }
  }
  // The close pair is one profile: t = (d1 + d2 - D) / 2 is 0 on the floor between the walls
  // and the distance to the nearer wall outside (continuous everywhere, also beyond the
  // ends), and the wall's slope blends from one wall's to the other's across the floor, so
  // each wall bends by its own angle against the flat floor.
  const size_t strong = 4, weak = 5;
  const double gap = 2.0 * kChannelHalfWidth * kWidth;
  auto channelHeight = [&](double d1, double d2) {
    const double t = std::max(0.0, 0.5 * (d1 + d2 - gap));
    const double u = std::clamp((d1 - d2) / (2.0 * gap) + 0.5, 0.0, 1.0);
    const double k1 = std::tan(specs[strong].bendDegrees * kPi / 180.0);
    const double k2 = std::tan(specs[weak].bendDegrees * kPi / 180.0);
    const double k = k1 + (k2 - k1) * u * u * (3.0 - 2.0 * u);
    // Both sides level out at the same height k w / 2 (the weaker wall fades over longer),
    // so far from the channel, where no distance is known, the height is that constant.
    const double level = k1 * kChannelFadeInL * L / 2.0;
    const double w = 2.0 * level / k;
    return std::isfinite(t) ? k * profile(std::min(t, w), 0.0, w) : level;
  };
  auto k1Level = [&] {
    return std::tan(specs[strong].bendDegrees * kPi / 180.0) * kChannelFadeInL * L / 2.0;
  };
  auto heightFrom = [&](const Vector2d& p, auto&& distanceTo) {
    double z = base(p.x(), p.y());
    for (size_t f = 0; f < specs.size(); ++f) {
      const FeatureSpec& s = specs[f];
      if (s.kind == ScanFeatureKind::Painted || f == strong || f == weak) continue;
      const double w = s.fadeInL * L, d = distanceTo(f);
      const double sign = s.kind == ScanFeatureKind::Concave ? 1.0 : -1.0;
      const double slope = std::tan(s.bendDegrees * kPi / 360.0);
      z += sign * slope * profile(std::min(d, w), s.roundingInL * L, w);
    }
    const double d1 = distanceTo(strong), d2 = distanceTo(weak);
    z += std::isfinite(d1) && std::isfinite(d2) ? channelHeight(d1, d2) : k1Level();
    return z;
  };

  std::normal_distribution<double> noise(0.0, options.noise * L);
  auto& colors = part.sample.vertexColors;
  colors.assign(n, kBackground);
  for (size_t v = 0; v < n; ++v) {
    const double z = heightFrom(xy[v], [&](size_t f) { return double(dist[f][v]); });
    g.points.emplace_back(xy[v].x(), xy[v].y(), z + (options.noise > 0 ? noise(rng) : 0.0));
    for (size_t f = 0; f < specs.size(); ++f)
      if (specs[f].kind == ScanFeatureKind::Painted && dist[f][v] <= L) colors[v] = kPaint;
  }

  // Ground truth on the noise-free surface, about half an edge between points.
  for (size_t f = 0; f < specs.size(); ++f) {
    const Curve& c = curves[f];
    Polyline line;
    const size_t step =
        std::max<size_t>(1, static_cast<size_t>(0.5 * L / (c.points[1] - c.points[0]).norm()));
    std::vector<size_t> picks;
    for (size_t s = 0; s + 1 < c.points.size(); s += step) picks.push_back(s);
    picks.push_back(c.points.size() - 1);
    for (size_t s : picks) {
      const Vector2d& p = c.points[s];
      const double z = heightFrom(p, [&](size_t k) {
        if (k == f) return 0.0;
        const Curve& other = curves[k];
        const double reach = 2.0 * specs[k].fadeInL * L + gap;
        if ((p.array() < other.lo.array() - reach).any() ||
            (p.array() > other.hi.array() + reach).any())
          return std::numeric_limits<double>::infinity();
        return other.distance(p);
      });
      line.emplace_back(p.x(), p.y(), z);
    }
    ScanFeatureInfo info;
    info.kind = specs[f].kind;
    info.bendDegrees = specs[f].bendDegrees;
    info.roundingInL = specs[f].roundingInL;
    info.weakOfClosePair = specs[f].weak;
    for (int e = 0; e < 2; ++e) {
      const Vector2d& p = e == 0 ? c.points.front() : c.points.back();
      const int ci = static_cast<int>(std::lround(p.x() / h)),
                cj = static_cast<int>(std::lround(p.y() / h));
      int best = -1;
      for (int j = std::max(0, cj - 2); j <= std::min(ny, cj + 2); ++j)
        for (int i = std::max(0, ci - 2); i <= std::min(nx, ci + 2); ++i) {
          const int v = j * stride + i;
          if (best < 0 || (xy[v] - p).squaredNorm() < (xy[best] - p).squaredNorm()) best = v;
        }
      info.seeds[e] = best;
    }
    part.sample.featureNames.push_back(specs[f].name);
    part.sample.features.push_back(std::move(line));
    part.sample.featureClosed.push_back(false);
    part.info.push_back(info);
  }
  return part;
}

}  // namespace meshwire::core
