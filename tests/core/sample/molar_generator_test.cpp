#include "core/sample/molar_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "core/mesh/errors.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {
namespace {

using Eigen::Vector2d;

// Finds the triangle whose xy projection contains (x, y) and interpolates its z
// barycentrically: the piecewise-linear mesh surface above that point.
class HeightFieldLocator {
 public:
  HeightFieldLocator(const MeshGeometry& g, int cells)
      : g_(g), cells_(cells), buckets_(cells * cells) {
    lo_ = Vector2d::Constant(1e300), hi_ = Vector2d::Constant(-1e300);
    for (const Vec3& p : g.points) {
      lo_ = lo_.cwiseMin(p.head<2>());
      hi_ = hi_.cwiseMax(p.head<2>());
    }
    for (int f = 0; f < static_cast<int>(g.triangles.size()); ++f) {
      Vector2d a = Vector2d::Constant(1e300), b = Vector2d::Constant(-1e300);
      for (int v : g.triangles[f]) {
        a = a.cwiseMin(g.points[v].head<2>());
        b = b.cwiseMax(g.points[v].head<2>());
      }
      const auto [x0, y0] = cell(a);
      const auto [x1, y1] = cell(b);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) buckets_[y * cells_ + x].push_back(f);
    }
  }
  std::optional<double> z(double x, double y) const {
    const Vector2d p(x, y);
    const auto [cx, cy] = cell(p);
    for (int f : buckets_[cy * cells_ + cx]) {
      const Triangle& t = g_.triangles[f];
      const Vector2d a = g_.points[t[0]].head<2>(), b = g_.points[t[1]].head<2>(),
                     c = g_.points[t[2]].head<2>();
      const double area = cross(b - a, c - a);
      const double wa = cross(b - p, c - p) / area, wb = cross(c - p, a - p) / area;
      const double wc = 1.0 - wa - wb;
      if (wa >= -1e-12 && wb >= -1e-12 && wc >= -1e-12)
        return wa * g_.points[t[0]].z() + wb * g_.points[t[1]].z() + wc * g_.points[t[2]].z();
    }
    return std::nullopt;
  }

 private:
  static double cross(const Vector2d& u, const Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  }
  std::pair<int, int> cell(const Vector2d& p) const {
    auto c = [&](int k) {
      return std::clamp(static_cast<int>((p[k] - lo_[k]) / (hi_[k] - lo_[k]) * cells_), 0,
                        cells_ - 1);
    };
    return {c(0), c(1)};
  }
  const MeshGeometry& g_;
  int cells_;
  std::vector<std::vector<int>> buckets_;
  Vector2d lo_, hi_;
};

double distanceToPolyline2d(const Vector2d& p, const Polyline& line) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vector2d a = line[i].head<2>(), b = line[i + 1].head<2>();
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

// True where a point of feature f lies within the grooves of another fissure (a junction).
bool nearOtherFissure(const SampleMesh& m, const MolarSurface& surface, size_t f,
                      const Vector2d& q) {
  for (size_t g = 0; g < m.features.size(); ++g)
    if (g != f && distanceToPolyline2d(q, m.features[g]) <
                      surface.fissures()[f].halfWidth + surface.fissures()[g].halfWidth)
      return true;
  return false;
}

// Worst |mesh z - h| above the ground-truth points, away from junctions and near them.
std::pair<double, double> maxVerticalGaps(const SampleMesh& m, const MolarSurface& surface) {
  HeightFieldLocator locator(m.geometry, 200);
  double away = 0.0, near = 0.0;
  for (size_t f = 0; f < m.features.size(); ++f)
    for (const Vec3& p : m.features[f]) {
      EXPECT_DOUBLE_EQ(p.z(), surface.height(p.x(), p.y()));
      const std::optional<double> z = locator.z(p.x(), p.y());
      EXPECT_TRUE(z.has_value()) << "ground-truth point outside the footprint: " << p.transpose();
      if (!z) continue;
      double& worst = nearOtherFissure(m, surface, f, p.head<2>()) ? near : away;
      worst = std::max(worst, std::abs(*z - p.z()));
    }
  return {away, near};
}

TEST(MolarGenerator, CountsFollowTheGridFormula) {
  for (int n : {8, 60, 121}) {
    const SampleMesh m = generateMolar({n, 1});
    EXPECT_EQ(m.geometry.points.size(), static_cast<size_t>((n + 1) * (n + 1))) << n;
    EXPECT_EQ(m.geometry.triangles.size(), static_cast<size_t>(2 * n * n)) << n;
  }
  // The brief's sizes: resolution 60 a few thousand vertices, 700 a few hundred thousand.
  EXPECT_EQ(61 * 61, 3721);
  EXPECT_EQ(701 * 701, 491401);
}

TEST(MolarGenerator, RejectsResolutionOutOfRange) {
  EXPECT_THROW(generateMolar({7, 1}), InvalidArgument);
  EXPECT_THROW(generateMolar({2001, 1}), InvalidArgument);
}

TEST(MolarGenerator, IsOneUpwardFacingOpenSheet) {
  const int n = 60;
  const SampleMesh m = generateMolar({n, 1});
  // Every triangle counter-clockwise in xy: the jittered grid never folds over.
  for (const Triangle& t : m.geometry.triangles) {
    const Vec3 e1 = m.geometry.points[t[1]] - m.geometry.points[t[0]];
    const Vec3 e2 = m.geometry.points[t[2]] - m.geometry.points[t[0]];
    ASSERT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0);
  }
  const Mesh mesh(m.geometry);
  EXPECT_EQ(mesh.componentCount(), 1);
  EXPECT_EQ(mesh.nonManifoldEdgeCount(), 0);
  EXPECT_EQ(mesh.boundaryEdgeCount(), 4 * n);
  EXPECT_EQ(mesh.flippedFaceCount(), 0);
  EXPECT_EQ(mesh.isolatedVertexCount(), 0);
  // Footprint about 10 x 10 with rounded corners: the corner vertex is pulled inwards.
  EXPECT_NEAR(mesh.bbox().max.x() - mesh.bbox().min.x(), 10.0, 1e-12);
  EXPECT_NEAR(mesh.bbox().max.y() - mesh.bbox().min.y(), 10.0, 1e-12);
  const Vec3& corner = m.geometry.points[0];
  EXPECT_NEAR(corner.x(), -5.0 * (0.5 + 0.5 * std::sqrt(0.5)), 1e-12);
}

TEST(MolarGenerator, VerticesLieOnTheHeightField) {
  const SampleMesh m = generateMolar({60, 3});
  const MolarSurface surface(3);
  for (const Vec3& p : m.geometry.points) ASSERT_EQ(p.z(), surface.height(p.x(), p.y()));
}

TEST(MolarGenerator, FeaturesAreTheNamedFissuresSampledDensely) {
  const int n = 120;
  const SampleMesh m = generateMolar({n, 1});
  const std::vector<std::string> names{"central", "lips", "buccal", "lingual", "distobuccal"};
  ASSERT_EQ(m.featureNames, names);
  ASSERT_EQ(m.features.size(), names.size());
  ASSERT_EQ(m.featureClosed, (std::vector<bool>{false, true, false, false, false}));
  const double spacing = 10.0 / n / 10.0;
  for (size_t f = 0; f < m.features.size(); ++f) {
    const Polyline& line = m.features[f];
    double longest = 0.0;
    for (size_t i = 0; i < line.size(); ++i) {
      if (i + 1 == line.size() && !m.featureClosed[f]) break;
      longest = std::max(longest, (line[(i + 1) % line.size()] - line[i]).head<2>().norm());
    }
    EXPECT_LE(longest, spacing * 1.001) << names[f];
    EXPECT_GT(longest, spacing * 0.9) << names[f];
  }
  // The lips: a closed loop wider than tall (about 4.2 x 2), around the footprint centre.
  Vector2d lo = Vector2d::Constant(1e9), hi = -lo;
  for (const Vec3& p : m.features[1]) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
  EXPECT_NEAR(hi.x() - lo.x(), 4.2, 1e-3);
  EXPECT_GT((hi.x() - lo.x()) / (hi.y() - lo.y()), 1.8);
  EXPECT_LT(hi.norm() + lo.norm(), 6.0);
  // Branches meet the fissure they start from (junctions share an exact point).
  EXPECT_LT(distanceToPolyline2d(m.features[2].front().head<2>(), m.features[1]), 1e-3);
  EXPECT_LT(distanceToPolyline2d(m.features[3].front().head<2>(), m.features[1]), 1e-3);
  EXPECT_LT(distanceToPolyline2d(m.features[4].front().head<2>(), m.features[0]), 1e-3);
}

// The mesh is the linear interpolant of h on the grid, so above a ground-truth point it misses
// h by at most about |d2h| e^2 / 8 for the longest edge e around it. Across a groove bottom
// |d2h| = 6 D / w^2 (29-37 here) is the largest curvature of the surface, so the honest bound
// is second order but not small: measured 8.7 cell^2 (0.06 = 0.7 cell at the default
// resolution 120), a vertical gap, which bounds the distance to the surface from above.
// Where two grooves meet, h is the minimum of two smooth surfaces and has a slope kink, so
// there the gap only shrinks about first order (measured 1.6, 0.76, 0.55 cell at 60, 120, 240).
TEST(MolarGenerator, GroundTruthLiesOnTheMeshSurface) {
  const MolarSurface surface(1);
  double kappa = 0.0;
  for (const MolarFissure& f : surface.fissures())
    kappa = std::max(kappa, 6.0 * f.depth / (f.halfWidth * f.halfWidth));
  double previousAway = 0.0, previousNear = 0.0;
  for (int n : {60, 120, 240}) {
    const double cell = 10.0 / n;
    const SampleMesh m = generateMolar({n, 1});
    double longest = 0.0;
    for (const Triangle& t : m.geometry.triangles)
      for (int k = 0; k < 3; ++k)
        longest = std::max(
            longest,
            (m.geometry.points[t[k]] - m.geometry.points[t[(k + 1) % 3]]).head<2>().norm());
    const auto [away, near] = maxVerticalGaps(m, surface);
    std::printf(
        "resolution %d: worst vertical gap %.3g = %.3g cell^2 away from junctions, "
        "%.3g = %.3g cell near them\n",
        n, away, away / (cell * cell), near, near / cell);
    EXPECT_LT(away, kappa * longest * longest / 8.0) << "resolution " << n;
    EXPECT_LT(away, 10.0 * cell * cell) << "resolution " << n;
    EXPECT_LT(near, 2.0 * cell) << "resolution " << n;
    if (previousAway > 0.0) {
      EXPECT_LT(away, previousAway / 3.0) << "second-order convergence, n " << n;
      EXPECT_LT(near, previousNear / 1.6) << "at least first-order convergence, n " << n;
    }
    previousAway = away, previousNear = near;
  }
}

TEST(MolarGenerator, GrooveBottomIsTheCurveAcrossTheGroove) {
  const MolarSurface surface(1);
  const SampleMesh m = generateMolar({120, 1});
  const auto& fissures = surface.fissures();
  ASSERT_EQ(fissures.size(), m.features.size());
  for (size_t f = 0; f < m.features.size(); ++f) {
    const Polyline& line = m.features[f];
    const double w = fissures[f].halfWidth, depth = fissures[f].depth;
    int tested = 0;
    for (size_t i = 1; i + 1 < line.size(); i += 5) {
      const Vector2d q = line[i].head<2>();
      // Away from junctions only: there the deeper groove wins the minimum, by design.
      if (nearOtherFissure(m, surface, f, q)) continue;
      ++tested;
      const Vector2d tangent = (line[i + 1] - line[i - 1]).head<2>().normalized();
      const Vector2d normal(-tangent.y(), tangent.x());
      const double bottom = surface.height(q.x(), q.y());
      // The bottom is exactly depth below the background, and the groove ends at w.
      ASSERT_NEAR(bottom, surface.background(q.x(), q.y()) - depth, 1e-9) << fissures[f].name;
      for (double side : {-1.0, 1.0}) {
        const Vector2d out = q + side * 1.02 * w * normal;
        EXPECT_NEAR(surface.height(out.x(), out.y()), surface.background(out.x(), out.y()), 1e-12);
        // Lowest point across the groove: every offset is higher, half-way clearly so.
        for (int k = 1; k <= 20; ++k) {
          const Vector2d p = q + side * (w * k / 20.0) * normal;
          ASSERT_GT(surface.height(p.x(), p.y()), bottom) << fissures[f].name << " offset " << k;
        }
        const Vector2d half = q + side * 0.5 * w * normal;
        EXPECT_GT(surface.height(half.x(), half.y()), bottom + 0.2 * depth) << fissures[f].name;
      }
    }
    // Junction exclusions must not hollow the test out (the lips meet the central fissure at
    // both corners and two branches, so only about a third of it is clear of other grooves).
    EXPECT_GT(tested, static_cast<int>(line.size() / 5 * 0.3)) << fissures[f].name;
  }
}

TEST(MolarGenerator, SameSeedSameMeshOtherSeedOtherMesh) {
  const SampleMesh a = generateMolar({40, 1});
  const SampleMesh b = generateMolar({40, 1});
  const SampleMesh c = generateMolar({40, 2});
  ASSERT_EQ(a.geometry.points.size(), c.geometry.points.size());
  EXPECT_EQ(a.geometry.points, b.geometry.points);
  EXPECT_EQ(a.geometry.triangles, b.geometry.triangles);
  EXPECT_EQ(a.features, b.features);
  EXPECT_EQ(a.geometry.triangles, c.geometry.triangles);
  int moved = 0;
  for (size_t i = 0; i < a.geometry.points.size(); ++i) {
    const Vec3 d = a.geometry.points[i] - c.geometry.points[i];
    moved += d.head<2>().norm() > 0.0;
    // Jitter stays small: each seed moves a vertex by at most 0.15 cells per axis (cell 0.25
    // here), times the footprint map's stretch (under 1.2).
    EXPECT_LT(d.head<2>().norm(), 2.0 * 0.15 * std::sqrt(2.0) * 0.25 * 1.2);
  }
  EXPECT_EQ(moved, 39 * 39);  // interior vertices only; the outline is fixed
  // The curves do not depend on the seed, their heights (cusp jitter) do.
  ASSERT_EQ(a.features[0].size(), c.features[0].size());
  EXPECT_EQ(a.features[0][10].head<2>(), c.features[0][10].head<2>());
  EXPECT_NE(a.features[0][10].z(), c.features[0][10].z());
}

}  // namespace
}  // namespace meshwire::core
