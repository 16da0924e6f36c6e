// Region cut along a closed surface curve against analytic areas: a polygon whose sides cross
// a jittered plane's triangles at arbitrary angles, its corners inside triangles.
#include "core/region/curve_cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/mesh/errors.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// [0, n]^2 in unit cells, alternating diagonals, interior vertices jittered by up to 0.3 cells.
Mesh jitteredPlane(int n) {
  MeshGeometry g = test::grid(n, n, true);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) {
      Vec3& p = g.points[static_cast<size_t>(j * (n + 1) + i)];
      p.x() += u(random);
      p.y() += u(random);
    }
  return Mesh(std::move(g));
}

Eigen::Vector2d xy(const Vec3& p) { return p.head<2>(); }

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The surface point at (x, y) on the plane.
SurfacePoint pointAt(const Mesh& mesh, const Eigen::Vector2d& q) {
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    const Eigen::Vector2d a = xy(mesh.point(tri[0])), b = xy(mesh.point(tri[1])),
                          c = xy(mesh.point(tri[2]));
    const double area = cross2(b - a, c - a);
    const double l1 = cross2(q - a, c - a) / area, l2 = cross2(b - a, q - a) / area;
    if (l1 >= 0 && l2 >= 0 && l1 + l2 <= 1)
      return SurfacePoint::inTriangle(mesh, t, {1 - l1 - l2, l1, l2});
  }
  ADD_FAILURE() << "no triangle holds the point";
  return {};
}

// The closed polygon as a surface curve: its corners, and between them every crossing of a
// mesh edge in order along the side (what a refined curve's points are).
std::vector<SurfacePoint> polygonCurve(const Mesh& mesh, const std::vector<Eigen::Vector2d>& poly) {
  std::vector<SurfacePoint> curve;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d p = poly[i], q = poly[(i + 1) % poly.size()];
    curve.push_back(pointAt(mesh, p));
    std::vector<std::pair<double, SurfacePoint>> crossings;
    for (VertexId u = 0; u < mesh.vertexCount(); ++u)
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
        const VertexId v = mesh.edgeTarget(e);
        if (v < u) continue;
        const Eigen::Vector2d a = xy(mesh.point(u)), b = xy(mesh.point(v));
        const double d = cross2(q - p, b - a);
        if (std::abs(d) < 1e-15) continue;
        const double t = cross2(a - p, b - a) / d, s = cross2(a - p, q - p) / d;
        if (t > 0 && t < 1 && s > 0 && s < 1)
          crossings.push_back({t, SurfacePoint::onEdge(mesh, u, v, s)});
      }
    std::sort(crossings.begin(), crossings.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& c : crossings) curve.push_back(c.second);
  }
  return curve;
}

double area(const MeshGeometry& g) {
  double sum = 0.0;
  for (const Triangle& t : g.triangles)
    sum += 0.5 * (g.points[t[1]] - g.points[t[0]]).cross(g.points[t[2]] - g.points[t[0]]).norm();
  return sum;
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double sum = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) sum += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * std::abs(sum);
}

// A regular 11-gon (a disc's inscribed polygon) cut from the plane: the region's area is the
// polygon's exactly (up to rounding), though no side runs along an edge and no corner sits
// on a vertex; the outside is the rest of the square.
TEST(CurveCut, PolygonCutFromAJitteredPlaneHasItsAnalyticArea) {
  const int n = 12;
  const Mesh mesh = jitteredPlane(n);
  std::vector<Eigen::Vector2d> poly;
  for (int k = 0; k < 11; ++k) {
    const double a = 0.37 + 2 * M_PI * k / 11;
    poly.emplace_back(6.07 + 4.13 * std::cos(a), 5.91 + 4.13 * std::sin(a));
  }
  const std::vector<SurfacePoint> curve = polygonCurve(mesh, poly);
  ASSERT_GT(curve.size(), 60u);
  const int inside = pointAt(mesh, {6.07, 5.91}).triangle;
  const CurveCutResult in = cutAlongCurve(mesh, curve, inside);
  ASSERT_TRUE(in.ok()) << in.error;
  EXPECT_NEAR(area(in.geometry), polygonArea(poly), 1e-9 * polygonArea(poly));
  // Every curve point is a vertex of the region (its boundary is the curve itself).
  for (const SurfacePoint& p : curve) {
    double nearest = 1e300;
    for (const Vec3& q : in.geometry.points) nearest = std::min(nearest, (q - p.position).norm());
    EXPECT_LT(nearest, 1e-12);
  }
  const CurveCutResult out = cutAlongCurve(mesh, curve, 0);  // a corner triangle
  ASSERT_TRUE(out.ok()) << out.error;
  EXPECT_NEAR(area(out.geometry), n * n - polygonArea(poly), 1e-9 * n * n);
  // Every split triangle went to exactly one side: the two sides' sources cover the mesh.
  std::vector<int> covered(mesh.triangleCount(), 0);
  for (int f : in.sourceTriangle) covered[f] |= 1;
  for (int f : out.sourceTriangle) covered[f] |= 2;
  int split = 0;
  for (int c : covered) {
    EXPECT_NE(c, 0);
    split += c == 3;
  }
  EXPECT_GT(split, 40);  // the triangles the curve crosses are on both sides
}

TEST(CurveCut, BadInputIsNamed) {
  const Mesh mesh = jitteredPlane(4);
  EXPECT_THROW(cutAlongCurve(mesh, {}, -1), InvalidArgument);
  const std::vector<SurfacePoint> two{SurfacePoint::atVertex(mesh, 6),
                                      SurfacePoint::atVertex(mesh, 7)};
  EXPECT_FALSE(cutAlongCurve(mesh, two, 0).ok());
  // Points far apart share no triangle.
  const std::vector<SurfacePoint> far{SurfacePoint::atVertex(mesh, 0),
                                      SurfacePoint::atVertex(mesh, 12),
                                      SurfacePoint::atVertex(mesh, 24)};
  EXPECT_THROW(cutAlongCurve(mesh, far, 10), InvalidArgument);
}

}  // namespace
}  // namespace meshwire::core
