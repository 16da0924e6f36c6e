#include "core/sample/molar_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/mesh/errors.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

// Coarse samples used only to find which part of a curve is near; the exact nearest point is
// then refined on the analytic curve, so their spacing only has to be << the curvature radius.
constexpr double kCoarseSpacing = 0.02;

// Lips outline: a wide closed curve with a fuller lower lip and a cupid's bow on top. Its
// corner radius of curvature (c0^2 / a, about 0.39) stays above the groove half-width so the
// nearest curve point is unique within the groove.
constexpr double kLipsA = 2.1;
constexpr double kLipsY = 0.1;
Vector2d lipsPoint(double t) {
  const double th = 2.0 * kPi * t;
  const double s = std::sin(th);
  const double bow = s > 0.0 ? std::pow(s, 12) : 0.0;
  return {kLipsA * std::cos(th), kLipsY + s * (0.9 + 0.1 * s * s) + 0.06 * s * s - 0.18 * bow};
}

// Central mesio-distal fissure: a gentle arc through both lip corners (the "mouth line"),
// sagging towards the fuller lower lip so it keeps clear of both lips' grooves.
double centralY(double x) { return kLipsY - 0.025 * (kLipsA * kLipsA - x * x); }
Vector2d centralPoint(double t) {
  const double x = -4.3 + 8.6 * t;
  return {x, centralY(x)};
}

std::function<Vector2d(double)> bezier(Vector2d p0, Vector2d p1, Vector2d p2, Vector2d p3) {
  return [=](double t) {
    const double u = 1.0 - t;
    return Vector2d(u * u * u * p0 + 3.0 * u * u * t * p1 + 3.0 * u * t * t * p2 + t * t * t * p3);
  };
}

double wrap01(double t) { return t - std::floor(t); }

}  // namespace

MolarSurface::MolarSurface(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  // Five cusps of a lower molar; y < 0 is buccal, x grows mesial -> distal.
  const Cusp base[] = {{{-2.5, -2.5}, 1.45, 1.25},  // mesio-buccal
                       {{0.9, -2.7}, 1.35, 1.2},    // disto-buccal
                       {{3.6, -2.1}, 1.1, 1.0},     // distal
                       {{-2.1, 2.6}, 1.6, 1.25},    // mesio-lingual
                       {{2.2, 2.6}, 1.5, 1.2}};     // disto-lingual
  for (const Cusp& c : base) cusps_.push_back({c.centre, c.height * (1.0 + jitter(rng)), c.sigma});

  const Vector2d lingualStart = lipsPoint(0.25);
  const Vector2d buccalStart = lipsPoint(0.75 - 0.33 / (2.0 * kPi));
  const Vector2d distoStart = centralPoint((2.9 + 4.3) / 8.6);
  fissures_ = {
      {"central", false, 0.7, 0.38, centralPoint},
      {"lips", true, 0.55, 0.3, lipsPoint},
      {"buccal", false, 0.45, 0.3,
       bezier(buccalStart, buccalStart + Vector2d(0.0, -1.2), {-0.5, -3.0}, {-0.9, -4.3})},
      {"lingual", false, 0.45, 0.3,
       bezier(lingualStart, lingualStart + Vector2d(0.0, 1.0), {0.1, 3.2}, {0.4, 4.3})},
      {"distobuccal", false, 0.45, 0.3,
       bezier(distoStart, distoStart + Vector2d(-0.1, -1.0), {2.8, -3.0}, {2.4, -4.3})},
  };
  buildIndex();
}

void MolarSurface::buildIndex() {
  double maxWidth = 0.0;
  for (const MolarFissure& f : fissures_) {
    double length = 0.0;
    Vector2d prev = f.point(0.0);
    for (int i = 1; i <= 2000; ++i) {
      const Vector2d p = f.point(i / 2000.0);
      length += (p - prev).norm();
      prev = p;
    }
    // Uniform in t, refined until no gap exceeds kCoarseSpacing (the speed is not uniform).
    int n = static_cast<int>(std::ceil(length / kCoarseSpacing));
    CurveSamples s;
    for (bool ok = false; !ok; n = n * 3 / 2 + 1) {
      s = {};
      for (int i = 0; i < (f.closed ? n : n + 1); ++i) {
        s.t.push_back(static_cast<double>(i) / n);
        s.p.push_back(f.point(s.t.back()));
      }
      ok = true;
      for (int i = 0; i < n; ++i)
        ok = ok && (s.p[(i + 1) % s.p.size()] - s.p[i]).norm() <= kCoarseSpacing;
    }
    samples_.push_back(std::move(s));
    maxWidth = std::max(maxWidth, f.halfWidth);
  }
  cellSize_ = maxWidth + kCoarseSpacing;
  cells_ = static_cast<int>(std::ceil(2.0 * kHalfSize / cellSize_)) + 1;
  auto cellOf = [&](const Vector2d& p) {
    const int cx = std::clamp(static_cast<int>((p.x() + kHalfSize) / cellSize_), 0, cells_ - 1);
    const int cy = std::clamp(static_cast<int>((p.y() + kHalfSize) / cellSize_), 0, cells_ - 1);
    return cy * cells_ + cx;
  };
  cellOffsets_.assign(static_cast<size_t>(cells_ * cells_) + 1, 0);
  for (const CurveSamples& s : samples_)
    for (const Vector2d& p : s.p) ++cellOffsets_[cellOf(p) + 1];
  for (size_t i = 1; i < cellOffsets_.size(); ++i) cellOffsets_[i] += cellOffsets_[i - 1];
  cellEntries_.resize(cellOffsets_.back());
  std::vector<int> fill(cellOffsets_.begin(), cellOffsets_.end() - 1);
  for (int f = 0; f < static_cast<int>(samples_.size()); ++f)
    for (int i = 0; i < static_cast<int>(samples_[f].p.size()); ++i)
      cellEntries_[fill[cellOf(samples_[f].p[i])]++] = {f, i};
}

bool MolarSurface::nearestOnFissure(int f, const Vector2d& p, double& tBest, double& dBest) const {
  const MolarFissure& fissure = fissures_[f];
  const CurveSamples& s = samples_[f];
  const int cx = static_cast<int>(std::floor((p.x() + kHalfSize) / cellSize_));
  const int cy = static_cast<int>(std::floor((p.y() + kHalfSize) / cellSize_));
  int best = -1;
  double bestD2 = std::numeric_limits<double>::infinity();
  for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, cells_ - 1); ++y)
    for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cells_ - 1); ++x)
      for (int k = cellOffsets_[y * cells_ + x]; k < cellOffsets_[y * cells_ + x + 1]; ++k) {
        if (cellEntries_[k].first != f) continue;
        const double d2 = (s.p[cellEntries_[k].second] - p).squaredNorm();
        if (d2 < bestD2) bestD2 = d2, best = cellEntries_[k].second;
      }
  const double reach = fissure.halfWidth + kCoarseSpacing;
  if (best < 0 || bestD2 > reach * reach) return false;

  // Golden-section search of |c(t) - p|^2 between the neighbouring samples: unimodal there
  // because the samples are much closer than the curvature radius.
  const int n = static_cast<int>(s.t.size());
  const double step = fissure.closed ? 1.0 / n : 1.0 / (n - 1);
  double lo = s.t[best] - step, hi = s.t[best] + step;
  if (!fissure.closed) lo = std::max(lo, 0.0), hi = std::min(hi, 1.0);
  auto dist2 = [&](double t) {
    return (fissure.point(fissure.closed ? wrap01(t) : t) - p).squaredNorm();
  };
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = dist2(a), fb = dist2(b);
  for (int it = 0; it < 80 && hi - lo > 1e-15; ++it) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - g * (hi - lo), fa = dist2(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + g * (hi - lo), fb = dist2(b);
    }
  }
  double t = 0.5 * (lo + hi);
  double d2 = dist2(t);
  // The interval ends are candidates too (an open curve's endpoint is its nearest point beyond it).
  for (double end : {lo, hi})
    if (dist2(end) < d2) d2 = dist2(end), t = end;
  tBest = fissure.closed ? wrap01(t) : t;
  dBest = std::sqrt(d2);
  return dBest < fissure.halfWidth;
}

double MolarSurface::background(double x, double y) const {
  double z = 0.0;
  for (const Cusp& c : cusps_) {
    const double r2 = (Vector2d(x, y) - c.centre).squaredNorm();
    z += c.height * std::exp(-r2 / (2.0 * c.sigma * c.sigma));
  }
  // Marginal ridge near the outline, then the fall-off towards the crown's sides.
  const double rho4 = (std::pow(x / kHalfSize, 4) + std::pow(y / kHalfSize, 4));
  const double rho = std::pow(rho4, 0.25);
  z += 0.35 * std::exp(-std::pow((rho - 0.8) / 0.12, 2));
  z -= 1.4 * std::pow(rho4, 2.5);
  return z;
}

double MolarSurface::height(double x, double y) const {
  const Vector2d p(x, y);
  const double bp = background(x, y);
  double z = bp;
  // The minimum over fissures (not a sum) keeps each groove bottom on its own curve where
  // grooves meet.
  for (int f = 0; f < static_cast<int>(fissures_.size()); ++f) {
    double t = 0.0, d = 0.0;
    if (!nearestOnFissure(f, p, t, d)) continue;
    const MolarFissure& fissure = fissures_[f];
    const Vector2d q = fissure.point(t);
    // Beyond an open end the bottom height follows the end tangent line: holding B(q) at the
    // endpoint would put a slope kink across the end normal (first-order mesh error there).
    Vector2d qb = q;
    if (!fissure.closed && (t == 0.0 || t == 1.0)) {
      const Vector2d tangent = (fissure.point(t == 0.0 ? 1e-6 : 1.0 - 1e-6) - q).normalized();
      qb = q + tangent * (p - q).dot(tangent);
    }
    const double s = d / fissure.halfWidth;
    const double phi = std::pow(1.0 - s * s, 3);
    z = std::min(z, bp * (1.0 - phi) + (background(qb.x(), qb.y()) - fissure.depth) * phi);
  }
  return z;
}

Vector2d MolarSurface::footprint(double u, double v) {
  // Half way between the identity and the square-to-disc map: a rounded square whose corner
  // cells stay well shaped (the disc map alone degenerates at the corners).
  const double du = u * std::sqrt(1.0 - 0.5 * v * v);
  const double dv = v * std::sqrt(1.0 - 0.5 * u * u);
  return kHalfSize * Vector2d(0.5 * (u + du), 0.5 * (v + dv));
}

SampleMesh generateMolar(const MolarOptions& options) {
  const int n = options.resolution;
  if (n < 8 || n > 2000)
    throw InvalidArgument("molar resolution must be in [8, 2000], got " + std::to_string(n));
  const MolarSurface surface(options.seed);
  std::mt19937 rng(options.seed ^ 0x9e3779b9u);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);

  SampleMesh out;
  MeshGeometry& g = out.geometry;
  g.points.resize(static_cast<size_t>(n + 1) * (n + 1));
  const double cell = 2.0 / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double u = -1.0 + i * cell, v = -1.0 + j * cell;
      if (i > 0 && i < n && j > 0 && j < n) {
        u += jitter(rng) * cell;
        v += jitter(rng) * cell;
      }
      const Vector2d xy = MolarSurface::footprint(u, v);
      g.points[static_cast<size_t>(j) * (n + 1) + i] = Vec3(xy.x(), xy.y(), 0.0);
    }
  // Jitter is drawn serially above (deterministic); heights are independent per vertex.
  parallelFor(static_cast<int>(g.points.size()), [&](int begin, int end) {
    for (int k = begin; k < end; ++k)
      g.points[k].z() = surface.height(g.points[k].x(), g.points[k].y());
  });
  g.triangles.reserve(static_cast<size_t>(2) * n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      // Alternating diagonals avoid a global directional bias in edge paths.
      if ((i + j) % 2 == 0) {
        g.triangles.push_back({a, b, c});
        g.triangles.push_back({a, c, d});
      } else {
        g.triangles.push_back({a, b, d});
        g.triangles.push_back({b, c, d});
      }
    }

  const double spacing = std::min(0.01, (2.0 * MolarSurface::kHalfSize / n) / 10.0);
  for (const MolarFissure& f : surface.fissures()) {
    // Arc-length table, inverted linearly; every output point is then evaluated exactly on
    // the analytic curve, so only the spacing (not the position) is approximate.
    const int table = 20000;
    std::vector<double> cum(table + 1, 0.0);
    for (int i = 1; i <= table; ++i)
      cum[i] = cum[i - 1] + (f.point(double(i) / table) - f.point(double(i - 1) / table)).norm();
    const int count = std::max(2, static_cast<int>(std::ceil(cum.back() / spacing)));
    Polyline line;
    const int last = f.closed ? count - 1 : count;
    for (int k = 0; k <= last; ++k) {
      const double target = cum.back() * k / count;
      const size_t i =
          std::min<size_t>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin(), table);
      double t = 0.0;
      if (i > 0) {
        const double span = cum[i] - cum[i - 1];
        t = (i - 1 + (span > 0.0 ? (target - cum[i - 1]) / span : 0.0)) / table;
      }
      const Vector2d p = f.point(std::min(t, 1.0));
      line.emplace_back(p.x(), p.y(), surface.height(p.x(), p.y()));
    }
    out.featureNames.push_back(f.name);
    out.features.push_back(std::move(line));
    out.featureClosed.push_back(f.closed);
  }
  return out;
}

}  // namespace meshwire::core
