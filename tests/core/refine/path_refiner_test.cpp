// Refinement against analytic minimisers: the straight line for rho = 1, Snell's law across
// two weighted regions, the edge path as an upper bound, and convergence as k grows.
#include "core/refine/path_refiner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/fields/mesh_fields.h"
#include "core/wrap/live_path.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// Unit square [0, 1]^2 (z = 0), n x n cells, alternating diagonals; interior vertices
// jittered by up to `jitter` cells in x only off the row y = 1/2 (which stays a grid line).
Mesh plane(int n, double jitter = 0.0, uint32_t seed = 3) {
  MeshGeometry g = test::grid(n, n, true);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Vec3& p = g.points[static_cast<size_t>(j * (n + 1) + i)];
      if (i > 0 && i < n && j > 0 && j < n) {
        p.x() += u(random);
        if (2 * j != n) p.y() += u(random);
      }
      p /= n;
    }
  return Mesh(std::move(g));
}

// The triangle holding (x, y) and the point's barycentric weights there.
SurfacePoint pointAt(const Mesh& mesh, double x, double y) {
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangle(t);
    const Eigen::Vector2d a = mesh.point(tri[0]).head<2>(), b = mesh.point(tri[1]).head<2>(),
                          c = mesh.point(tri[2]).head<2>();
    Eigen::Matrix2d m;
    m << b - a, c - a;
    const Eigen::Vector2d l = m.inverse() * (Eigen::Vector2d(x, y) - a);
    if (l[0] >= 0 && l[1] >= 0 && l[0] + l[1] <= 1)
      return SurfacePoint::inTriangle(mesh, t, {1 - l[0] - l[1], l[0], l[1]});
  }
  ADD_FAILURE() << "no triangle holds (" << x << ", " << y << ")";
  return {};
}

// Graph weights whose per-length value is rho at the edge midpoint: what the cost modes do.
std::vector<float> weightsOf(const Mesh& mesh, const std::function<double(const Vec3&)>& rho) {
  std::vector<float> w(mesh.directedEdgeCount());
  for (VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const Vec3 a = mesh.point(u), b = mesh.point(mesh.edgeTarget(e));
      w[e] = static_cast<float>((b - a).norm() / mesh.meanEdgeLength() * rho(0.5 * (a + b)));
    }
  return w;
}

std::vector<VertexId> graphPath(const Mesh& mesh, const std::vector<float>& w, VertexId a,
                                VertexId b) {
  TraceOptions options;
  options.method = WrapMethod::Scissors;
  options.seeds = {a, b};
  return traceFeature(mesh, w, options).vertexPath;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

TEST(PathRefiner, UniformDensityOnAFlatPlaneGivesTheStraightLine) {
  const Mesh mesh = plane(12, 0.25);
  const double L = mesh.meanEdgeLength();
  const auto density = makeUniformDensity(mesh);
  const SurfacePoint a = pointAt(mesh, 0.07, 0.11), b = pointAt(mesh, 0.93, 0.71);
  const auto w = weightsOf(mesh, [](const Vec3&) { return 1.0; });
  const auto path = graphPath(mesh, w, a.nearestCorner(mesh), b.nearestCorner(mesh));
  RefineOptions options;
  options.maxSweeps = 100;
  options.maxRounds = 8;
  options.tolerance = 1e-10;
  PathRefiner refiner(mesh, *density, options);
  const RefinedCurve curve = refiner.refine(path, a, b);
  EXPECT_EQ((curve.points.front().position - a.position).norm(), 0.0);
  EXPECT_EQ((curve.points.back().position - b.position).norm(), 0.0);
  // The descent stops on the cost, whose excess is quadratic in the distance to the line, so
  // a relative cost gap of 1e-6 allows points about 1e-3 of the length off it.
  for (const SurfacePoint& p : curve.points)
    EXPECT_LT(distanceToSegment(p.position, a.position, b.position), 0.01 * L);
  const double straight = (b.position - a.position).norm() / L;
  EXPECT_NEAR(curve.cost, straight, 1e-6 * straight);
  EXPECT_NEAR(curve.length, (b.position - a.position).norm(), 1e-6);
  EXPECT_LE(curve.cost, curve.edgePathCost);
  EXPECT_NEAR(refiner.curveCost(curve.points), curve.cost, 1e-12 * curve.cost);
}

// Two regions y < 1/2 (rho = n1) and y > 1/2 (rho = n2) meeting along a row of edges: the
// minimiser is two straight pieces meeting where n1 sin(theta1) = n2 sin(theta2).
TEST(PathRefiner, TwoRegionPlaneRefractsBySnellsLaw) {
  const Mesh mesh = plane(10, 0.2);
  const double L = mesh.meanEdgeLength();
  const double n1 = 1.0, n2 = 2.0, y0 = 0.5;
  auto rho = [&](const Vec3& p) { return p.y() > y0 + 1e-12 ? n2 : n1; };
  const auto density = makeFunctionDensity(mesh, rho);
  const SurfacePoint a = pointAt(mesh, 0.12, 0.08), b = pointAt(mesh, 0.83, 0.94);
  const auto path =
      graphPath(mesh, weightsOf(mesh, rho), a.nearestCorner(mesh), b.nearestCorner(mesh));
  // Converged tightly (the interactive defaults stop earlier, at a relative gain of 1e-7).
  RefineOptions options;
  options.bandRings = 2;
  options.maxSweeps = 100;
  options.maxRounds = 8;
  options.tolerance = 1e-10;
  PathRefiner refiner(mesh, *density, options);
  const RefinedCurve curve = refiner.refine(path, a, b);

  // Snell's law solved by bisection on the crossing x.
  const Vec3 A = a.position, B = b.position;
  auto snell = [&](double x) {
    const double s1 = (x - A.x()) / std::hypot(x - A.x(), y0 - A.y());
    const double s2 = (B.x() - x) / std::hypot(B.x() - x, B.y() - y0);
    return n1 * s1 - n2 * s2;
  };
  double lo = A.x(), hi = B.x();
  for (int i = 0; i < 200; ++i) (snell(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  const Vec3 X(0.5 * (lo + hi), y0, 0.0);
  const double optimum = (n1 * (X - A).norm() + n2 * (B - X).norm()) / L;

  EXPECT_NEAR(curve.cost, optimum, 1e-7 * optimum);
  for (const SurfacePoint& p : curve.points) {
    const double d = p.position.y() <= y0 ? distanceToSegment(p.position, A, X)
                                          : distanceToSegment(p.position, X, B);
    EXPECT_LT(d, 1e-4 * L) << p.position.transpose();
  }
  EXPECT_LT(curve.cost, curve.edgePathCost);
}

TEST(PathRefiner, RaisingKLowersTheGraphCostMonotonicallyTowardTheLimit) {
  const Mesh mesh = plane(10, 0.2);
  auto rho = [](const Vec3& p) {
    return 1.0 + 3.0 * std::exp(-40.0 * std::pow(p.y() - p.x() * p.x(), 2));
  };
  const auto density = makeFunctionDensity(mesh, rho);
  const SurfacePoint a = pointAt(mesh, 0.05, 0.5), b = pointAt(mesh, 0.95, 0.2);
  const auto path =
      graphPath(mesh, weightsOf(mesh, rho), a.nearestCorner(mesh), b.nearestCorner(mesh));
  double previousGraph = 1e300;
  std::vector<double> finals;
  for (int k : {0, 1, 3, 7, 15, 31}) {
    RefineOptions options;
    options.steinerPoints = k;
    options.bandRings = 2;
    options.graphQuadrature = 3;  // graphCost and cost on one rule, so they compare
    PathRefiner refiner(mesh, *density, options);
    const RefinedCurve curve = refiner.refine(path, a, b);
    // k -> 2k + 1 nests the Steiner points: the graph only gains paths.
    EXPECT_LE(curve.graphCost, previousGraph * (1 + 1e-12)) << k;
    EXPECT_LE(curve.cost, curve.graphCost * (1 + 1e-12)) << k;
    EXPECT_LE(curve.cost, curve.edgePathCost) << k;
    previousGraph = curve.graphCost;
    finals.push_back(curve.cost);
  }
  // The straightened costs settle: the last steps change less than the first.
  EXPECT_LT(std::abs(finals[5] - finals[4]), 1e-3 * finals[5]);
  EXPECT_LE(finals.back(), finals.front() * (1 + 1e-9));
}

// EdgeExact reproduces each edge's graph weight exactly, so the edge path costs its length
// in the graph (up to float rounding of the stored weights).
TEST(CostDensity, EdgeExactIntegratesEveryEdgeToItsWeight) {
  const Mesh mesh = plane(6, 0.2);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  const auto density = makeCostDensity(mesh, set, CostOptions{}, DensityInterpolation::EdgeExact);
  PathRefiner refiner(mesh, *density);
  for (VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const VertexId v = mesh.edgeTarget(e);
      const double c =
          refiner.curveCost({SurfacePoint::atVertex(mesh, u), SurfacePoint::atVertex(mesh, v)});
      EXPECT_NEAR(c, set.weight[e], 1e-5 * set.weight[e]);
    }
}

// A jittered plane bent into a crease along x = 0.5 and curved along y: g varies over it and
// reaches its clamp on the crease.
Mesh creasedSurface() {
  Mesh flat = plane(8, 0.2);
  MeshGeometry g;
  for (VertexId v = 0; v < flat.vertexCount(); ++v) {
    const Vec3 p = flat.point(v);
    g.points.emplace_back(p.x(), p.y(), 0.3 * std::abs(p.x() - 0.5) + 0.1 * p.y() * p.y());
  }
  for (int t = 0; t < flat.triangleCount(); ++t) g.triangles.push_back(flat.triangle(t));
  return Mesh(std::move(g));
}

// The straightening's Newton step uses the closed-form derivatives of a piece's cost: they
// must be those of pieceCost itself (central differences of it, on a curved surface with a
// crease so that g varies and its clamp is hit).
TEST(CostDensity, PieceDerivativesMatchFiniteDifferences) {
  const Mesh mesh = creasedSurface();
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  const double inverseL = 1.0 / mesh.meanEdgeLength();
  int checked = 0;
  for (const auto& density : {makeCostDensity(mesh, set, CostOptions{}), makeUniformDensity(mesh)})
    for (int t = 0; t < mesh.triangleCount(); t += 7) {
      DensityPatch patch;
      density->fill(t, patch);
      // a slides on the side opposite corner 0, b on the side opposite corner 1.
      const Eigen::Vector3d a0(0, 1, 0), da(0, -1, 1), b0(1, 0, 0), db(-1, 0, 1);
      const double sa = 0.3, sb = 0.6, h = 1e-4;
      auto f = [&](double x, double y) {
        return pieceCost(*density, patch, a0 + x * da, b0 + y * db, inverseL);
      };
      PieceDerivatives d;
      ASSERT_TRUE(
          density->pieceDerivatives(patch, a0 + sa * da, da, b0 + sb * db, db, inverseL, d));
      const double scale = std::abs(f(sa, sb));
      EXPECT_NEAR(d.f, f(sa, sb), 1e-12 * scale);
      EXPECT_NEAR(d.fa, (f(sa + h, sb) - f(sa - h, sb)) / (2 * h), 1e-6 * scale);
      EXPECT_NEAR(d.fb, (f(sa, sb + h) - f(sa, sb - h)) / (2 * h), 1e-6 * scale);
      EXPECT_NEAR(d.faa, (f(sa + h, sb) - 2 * f(sa, sb) + f(sa - h, sb)) / (h * h), 1e-4 * scale);
      EXPECT_NEAR(d.fbb, (f(sa, sb + h) - 2 * f(sa, sb) + f(sa, sb - h)) / (h * h), 1e-4 * scale);
      EXPECT_NEAR(d.fab,
                  (f(sa + h, sb + h) - f(sa + h, sb - h) - f(sa - h, sb + h) + f(sa - h, sb - h)) /
                      (4 * h * h),
                  1e-4 * scale);
      ++checked;
    }
  EXPECT_GT(checked, 10);
}

// The Steiner search skips pieces by rhoLowerBound: rho must never fall below it anywhere in
// the triangle, and the bound must be tight where g reaches its clamp (a crease surface).
TEST(CostDensity, RhoNeverFallsBelowItsLowerBound) {
  const Mesh mesh = creasedSurface();
  MeshFields fields(mesh);
  const auto density = makeCostDensity(mesh, fields.update(), CostOptions{});
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int tight = 0;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    DensityPatch patch;
    density->fill(t, patch);
    const double bound = density->rhoLowerBound(patch);
    ASSERT_GT(bound, 0.0);
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector3d b(unit(random), unit(random), unit(random));
      if (k < 3) b = Eigen::Vector3d::Unit(k);  // the corners too
      b /= b.sum();
      const double rho = density->rho(patch, b, Vec3::UnitX());
      EXPECT_GE(rho, bound) << "triangle " << t;
      least = std::min(least, rho);
    }
    if (least <= 1.01 * bound) ++tight;
  }
  // Where g reaches its clamp (the crease's triangles: 11 of 128 here) rho meets the bound.
  EXPECT_GE(tight, 8);
  // Densities without a bound say 0, which skips nothing.
  DensityPatch patch;
  const auto uniform = makeUniformDensity(mesh);
  uniform->fill(0, patch);
  EXPECT_EQ(uniform->rhoLowerBound(patch), 0.0);
}

TEST(CostDensity, LengthModeIsUniform) {
  const Mesh mesh = plane(4);
  MeshFields fields(mesh);
  CostOptions options;
  options.mode = CostMode::Length;
  const auto density = makeCostDensity(mesh, fields.update(), options);
  DensityPatch patch;
  density->fill(0, patch);
  EXPECT_EQ(density->rho(patch, {0.2, 0.3, 0.5}, Vec3::UnitX()), 1.0);
}

}  // namespace
}  // namespace meshwire::core
