// Spline post-processing: samples on the surface, pinned ends and seeds, the staircase removed,
// periodic closure, arc-length sampling.
#include "core/smooth/feature_spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/mesh/errors.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

constexpr int kGrid = 20;
VertexId gridId(int i, int j) { return j * (kGrid + 1) + i; }

// (0,0) -> (1,0) -> (1,1) -> (2,1) -> ... -> (10,10): the staircase a grid path takes.
std::vector<VertexId> staircase() {
  std::vector<VertexId> path{gridId(0, 0)};
  for (int k = 0; k < 10; ++k) {
    path.push_back(gridId(k + 1, k));
    path.push_back(gridId(k + 1, k + 1));
  }
  return path;
}

// The boundary of the square [a, a+s]^2 of grid vertices, counter-clockwise from (a, a).
std::vector<VertexId> squareLoop(int a, int s) {
  std::vector<VertexId> loop;
  for (int i = 0; i < s; ++i) loop.push_back(gridId(a + i, a));
  for (int j = 0; j < s; ++j) loop.push_back(gridId(a + s, a + j));
  for (int i = s; i > 0; --i) loop.push_back(gridId(a + i, a + s));
  for (int j = s; j > 0; --j) loop.push_back(gridId(a, a + j));
  return loop;
}

std::vector<Vec3> positions(const Mesh& mesh, const std::vector<VertexId>& path) {
  std::vector<Vec3> p;
  for (VertexId v : path) p.push_back(mesh.point(v));
  return p;
}

double bruteDistanceToSurface(const Mesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.triangles()) {
    const TrianglePoint tp =
        closestPointOnTriangle(p, mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]));
    best = std::min(best, (p - tp.point).norm());
  }
  return best;
}

// Turning angle at sample i of a closed polyline.
double turnAt(const std::vector<Vec3>& p, int i) {
  const int n = static_cast<int>(p.size());
  const Vec3 d0 = p[i] - p[(i - 1 + n) % n];
  const Vec3 d1 = p[(i + 1) % n] - p[i];
  return std::atan2(d0.cross(d1).norm(), d0.dot(d1));
}

void expectConsistent(const Mesh& mesh, const SmoothedCurve& c) {
  const size_t n = c.points.size();
  ASSERT_EQ(c.meshVertex.size(), n);
  ASSERT_EQ(c.pathIndex.size(), n);
  ASSERT_EQ(c.isSeed.size(), n);
  ASSERT_EQ(c.triangle.size(), n);
  ASSERT_EQ(c.barycentric.size(), n);
  const double diag = mesh.bbox().diagonal();
  for (size_t i = 0; i < n; ++i) {
    ASSERT_GE(c.triangle[i], 0);
    const Triangle& t = mesh.triangle(c.triangle[i]);
    const Vec3 q = c.barycentric[i][0] * mesh.point(t[0]) + c.barycentric[i][1] * mesh.point(t[1]) +
                   c.barycentric[i][2] * mesh.point(t[2]);
    EXPECT_NEAR((q - c.points[i]).norm(), 0.0, 1e-9 * diag) << i;
    EXPECT_LE(bruteDistanceToSurface(mesh, c.points[i]), 1e-6 * diag) << i;
    if (c.meshVertex[i] >= 0) {
      EXPECT_EQ(c.points[i], mesh.point(c.meshVertex[i])) << i;
    }
  }
  EXPECT_NEAR(c.length, polylineLength(c.points, c.closed), 1e-12);
}

TEST(PolylineHelpers, UnitSquare) {
  const std::vector<Vec3> sq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_DOUBLE_EQ(polylineLength(sq, false), 3.0);
  EXPECT_DOUBLE_EQ(polylineLength(sq, true), 4.0);
  EXPECT_NEAR(totalTurningAngle(sq, false), M_PI, 1e-12);
  EXPECT_NEAR(totalTurningAngle(sq, true), 2 * M_PI, 1e-12);
  const std::vector<Vec3> line{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  EXPECT_NEAR(totalTurningAngle(line, false), 0.0, 1e-12);
}

TEST(SmoothMode, NamesRoundTrip) {
  for (SmoothMode m : {SmoothMode::None, SmoothMode::BSpline, SmoothMode::SeedSpline})
    EXPECT_EQ(parseSmoothMode(smoothModeName(m)), m);
  EXPECT_FALSE(parseSmoothMode("spline"));
}

TEST(SmoothFeature, NoneKeepsTheVertexPath) {
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  const auto path = staircase();
  const SmoothedCurve c = smoothFeature(mesh, surface, path, {0, 5, 20}, false, {});
  ASSERT_EQ(c.points.size(), path.size());
  EXPECT_EQ(c.meshVertex, path);
  EXPECT_EQ(c.isSeed[5], 1);
  EXPECT_EQ(c.isSeed[4], 0);
  EXPECT_NEAR(c.length, 20.0, 1e-12);
  expectConsistent(mesh, c);
}

TEST(SmoothFeature, BSplineRemovesTheStaircase) {
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  const auto path = staircase();
  const SmoothedCurve c =
      smoothFeature(mesh, surface, path, {0, 20}, false, {SmoothMode::BSpline, std::nullopt});
  ASSERT_EQ(c.points.size(), path.size());  // as many samples as path vertices
  expectConsistent(mesh, c);
  EXPECT_EQ(c.meshVertex.front(), path.front());
  EXPECT_EQ(c.meshVertex.back(), path.back());
  EXPECT_EQ(c.isSeed.front(), 1);
  EXPECT_EQ(c.isSeed.back(), 1);
  for (size_t i = 1; i + 1 < c.points.size(); ++i) EXPECT_EQ(c.meshVertex[i], -1);

  const auto raw = positions(mesh, path);
  const double rawTurn = totalTurningAngle(raw, false);
  EXPECT_NEAR(rawTurn, 19 * M_PI / 2, 1e-9);
  // A cubic B-spline over every vertex keeps a third of the zig-zag (the uniform cubic maps an
  // alternating sequence to a third of its amplitude), so the turning drops by about half,
  // not to zero.
  EXPECT_LT(totalTurningAngle(c.points, false), 0.5 * rawTurn);
  EXPECT_LT(c.length, 0.8 * polylineLength(raw, false));
  EXPECT_GE(c.length, 10.0 * std::sqrt(2.0) - 1e-9);  // never shorter than the straight chord
  // Away from the clamped ends the curve stays within a third of the staircase's offset
  // (x - y alternates 0 and 1 on the path) of the line x - y = 1/2.
  for (size_t i = 2; i + 2 < c.points.size(); ++i)
    EXPECT_LT(std::abs(c.points[i].x() - c.points[i].y() - 0.5), 0.5 / 3 + 0.01) << i;
}

// Largest turning angle at a seed sample strictly inside an open curve (all samples if closed).
double maxTurnAtSeeds(const SmoothedCurve& c) {
  double worst = 0.0;
  const int n = static_cast<int>(c.points.size());
  for (int i = c.closed ? 0 : 1; i < (c.closed ? n : n - 1); ++i)
    if (c.isSeed[i]) worst = std::max(worst, turnAt(c.points, i));
  return worst;
}

TEST(SmoothFeature, SeedSplinePassesThroughEverySeed) {
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  const auto path = staircase();
  const double rawTurn = totalTurningAngle(positions(mesh, path), false);
  const std::vector<int> seeds{0, 7, 13, 20};
  for (std::optional<double> spacing : {std::optional<double>(), std::optional<double>(0.05)}) {
    const SmoothedCurve c =
        smoothFeature(mesh, surface, path, {20, 7, 13}, false, {SmoothMode::SeedSpline, spacing});
    expectConsistent(mesh, c);
    std::vector<int> pinnedSeeds;
    for (size_t i = 0; i < c.points.size(); ++i) {
      if (!c.isSeed[i]) continue;
      pinnedSeeds.push_back(c.pathIndex[i]);
      EXPECT_EQ(c.meshVertex[i], path[c.pathIndex[i]]);
      EXPECT_EQ(c.points[i], mesh.point(path[c.pathIndex[i]]));  // exactly, not approximately
    }
    EXPECT_EQ(pinnedSeeds, seeds);
    EXPECT_EQ(c.meshVertex.front(), path.front());
    EXPECT_EQ(c.meshVertex.back(), path.back());
    EXPECT_LT(totalTurningAngle(c.points, false), 0.7 * rawTurn);
    EXPECT_LT(c.length, 0.8 * 20.0);
    if (!spacing) {
      EXPECT_EQ(c.points.size(), path.size());
    }
  }
}

TEST(SmoothFeature, SeedSplineHasMatchingTangentsAtSeeds) {
  // At a kink the turning angle at the seed sample stays put as the sampling gets finer; with
  // matching tangents it shrinks in proportion to the spacing.
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  const auto path = staircase();
  const SmoothOptions coarse{SmoothMode::SeedSpline, 0.05};
  const SmoothOptions fine{SmoothMode::SeedSpline, 0.0125};
  const double a = maxTurnAtSeeds(smoothFeature(mesh, surface, path, {7, 13}, false, coarse));
  const double b = maxTurnAtSeeds(smoothFeature(mesh, surface, path, {7, 13}, false, fine));
  EXPECT_GT(a, 0.0);
  EXPECT_LT(b, 0.35 * a);
  EXPECT_LT(b, 0.05);
}

TEST(SmoothFeature, ClosedBSplineIsPeriodicAndSmoothAtTheJoint) {
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  // The loop starts at a corner of the square: a clamped (non-periodic) spline would close
  // there with a right-angle kink.
  const auto loop = squareLoop(5, 4);
  ASSERT_EQ(loop.size(), 16u);
  for (bool repeatFirst : {false, true}) {
    auto path = loop;
    if (repeatFirst) path.push_back(loop.front());
    const SmoothedCurve c =
        smoothFeature(mesh, surface, path, {0}, true, {SmoothMode::BSpline, std::nullopt});
    ASSERT_EQ(c.points.size(), 16u);
    EXPECT_TRUE(c.closed);
    expectConsistent(mesh, c);
  }
  const double spacing = 0.05;
  const SmoothedCurve fine =
      smoothFeature(mesh, surface, loop, {0}, true, {SmoothMode::BSpline, spacing});
  expectConsistent(mesh, fine);
  const int n = static_cast<int>(fine.points.size());
  // The first sample is the uniform cubic at the corner knot: (P[-1] + 4 P[0] + P[1]) / 6.
  EXPECT_NEAR((fine.points[0] - Vec3(5 + 1.0 / 6, 5 + 1.0 / 6, 0)).norm(), 0.0, 1e-12);
  const double meanStep = fine.length / n;
  EXPECT_NEAR((fine.points.front() - fine.points.back()).norm(), meanStep, 0.2 * meanStep);
  // Curvature (turning per step) of a uniform cubic at a right-angle control corner is
  // 2 sqrt(2) at the corner knot and lower elsewhere; at the joint it is that, not a kink.
  for (int i = 0; i < n; ++i)
    EXPECT_LT(turnAt(fine.points, i) / meanStep, 2.0 * std::sqrt(2.0) * 1.05) << i;
  EXPECT_NEAR(turnAt(fine.points, 0) / meanStep, 2.0 * std::sqrt(2.0), 0.15);
  EXPECT_NEAR(totalTurningAngle(fine.points, true), 2 * M_PI, 1e-6);  // one convex loop
  // Fourfold symmetry of the square: the curve is centred on the square's centre.
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& p : fine.points) centroid += p;
  centroid /= n;
  EXPECT_NEAR((centroid - Vec3(7, 7, 0)).norm(), 0.0, 0.02);
  for (int i = 0; i < n; ++i) EXPECT_EQ(fine.meshVertex[i], -1);  // a periodic spline pins nothing
}

TEST(SmoothFeature, ClosedSeedSplineInterpolatesSeedsAroundTheLoop) {
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  const auto loop = squareLoop(5, 4);
  const SmoothedCurve c =
      smoothFeature(mesh, surface, loop, {4, 0, 12, 8}, true, {SmoothMode::SeedSpline, 0.05});
  expectConsistent(mesh, c);
  std::vector<int> pinned;
  for (size_t i = 0; i < c.points.size(); ++i)
    if (c.isSeed[i]) pinned.push_back(c.pathIndex[i]);
  EXPECT_EQ(pinned, (std::vector<int>{0, 4, 8, 12}));
  EXPECT_EQ(c.pathIndex[0], 0);  // the curve starts at the first seed along the loop
  // Through the corners with diagonal tangents, the sides pulled straight by their vertices:
  // the curve stays close to the square (it has inflections, so no convexity here).
  for (const Vec3& p : c.points) {
    const double dx = std::max(std::abs(p.x() - 7.0) - 2.0, 0.0);
    const double dy = std::max(std::abs(p.y() - 7.0) - 2.0, 0.0);
    const double inside = std::min(2.0 - std::abs(p.x() - 7.0), 2.0 - std::abs(p.y() - 7.0));
    EXPECT_LT(std::max(std::hypot(dx, dy), inside), 0.5) << p.transpose();
  }
  // Seeds in the middle of the sides: a convex loop through them.
  const SmoothedCurve sides =
      smoothFeature(mesh, surface, loop, {2, 6, 10, 14}, true, {SmoothMode::SeedSpline, 0.05});
  expectConsistent(mesh, sides);
  EXPECT_NEAR(totalTurningAngle(sides.points, true), 2 * M_PI, 1e-6);
  const SmoothedCurve finer =
      smoothFeature(mesh, surface, loop, {4, 0, 12, 8}, true, {SmoothMode::SeedSpline, 0.0125});
  // Seeds on the corners, the joint among them: matching tangents make them bends, not kinks.
  EXPECT_GT(maxTurnAtSeeds(c), 0.0);
  EXPECT_LT(maxTurnAtSeeds(finer), 0.35 * maxTurnAtSeeds(c));
  EXPECT_LT(maxTurnAtSeeds(finer), 0.05);
}

TEST(SmoothFeature, SampleSpacingSetsTheSampleCount) {
  const Mesh mesh(test::grid(kGrid, kGrid));
  const TriangleClosestPoint surface(mesh);
  const auto path = staircase();
  for (double spacing : {0.5, 0.37, 2.0}) {
    const SmoothedCurve c =
        smoothFeature(mesh, surface, path, {0, 20}, false, {SmoothMode::BSpline, spacing});
    const int intervals = static_cast<int>(c.points.size()) - 1;
    EXPECT_NEAR(intervals, c.length / spacing, 1.0) << spacing;
    for (size_t i = 1; i < c.points.size(); ++i) {
      const double step = (c.points[i] - c.points[i - 1]).norm();
      EXPECT_GT(step, 0.8 * spacing);
      EXPECT_LT(step, 1.2 * spacing);
    }
  }
}

// A vertex path on the sphere: greedy steps towards the target (exact on a convex mesh).
std::vector<VertexId> greedyPath(const Mesh& mesh, VertexId from, VertexId to) {
  std::vector<VertexId> path{from};
  while (path.back() != to) {
    VertexId best = -1;
    double bestD = (mesh.point(path.back()) - mesh.point(to)).norm();
    for (VertexId u : mesh.neighbors(path.back())) {
      const double d = (mesh.point(u) - mesh.point(to)).norm();
      if (d < bestD) {
        bestD = d;
        best = u;
      }
    }
    if (best < 0) break;
    path.push_back(best);
  }
  return path;
}

TEST(SmoothFeature, SamplesOnACurvedSurfaceAreProjected) {
  const Mesh mesh(test::icosphere(5.0, 3));
  const TriangleClosestPoint surface(mesh);
  VertexId top = 0, side = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (mesh.point(v).z() > mesh.point(top).z()) top = v;
    if (mesh.point(v).x() > mesh.point(side).x()) side = v;
  }
  const auto path = greedyPath(mesh, top, side);
  ASSERT_EQ(path.back(), side);
  ASSERT_GT(path.size(), 6u);
  const int mid = static_cast<int>(path.size()) / 2;
  for (SmoothMode mode : {SmoothMode::BSpline, SmoothMode::SeedSpline}) {
    const SmoothedCurve c = smoothFeature(mesh, surface, path, {0, mid}, false, {mode, 0.1});
    expectConsistent(mesh, c);
    // The spline's chords cut inside the sphere; after projection every sample is within the
    // facets' distance of radius 5 (the inscribed radius of the facets is below 5).
    for (const Vec3& p : c.points) {
      EXPECT_LE(p.norm(), 5.0 + 1e-9);
      EXPECT_GT(p.norm(), 4.95);
    }
    EXPECT_EQ(c.meshVertex.front(), top);
    EXPECT_EQ(c.meshVertex.back(), side);
    if (mode == SmoothMode::SeedSpline) {
      int pinnedMid = 0;
      for (size_t i = 0; i < c.points.size(); ++i) pinnedMid += c.pathIndex[i] == mid;
      EXPECT_EQ(pinnedMid, 1);
    }
  }
}

TEST(SmoothFeature, RejectsBadInput) {
  const Mesh mesh(test::grid(4, 4));
  const TriangleClosestPoint surface(mesh);
  const std::vector<VertexId> path{0, 1, 2};
  EXPECT_THROW(smoothFeature(mesh, surface, path, {3}, false, {SmoothMode::BSpline, {}}),
               InvalidArgument);
  EXPECT_THROW(smoothFeature(mesh, surface, {0, 99}, {}, false, {SmoothMode::BSpline, {}}),
               InvalidArgument);
  EXPECT_THROW(smoothFeature(mesh, surface, path, {0}, false, {SmoothMode::BSpline, 0.0}),
               InvalidArgument);
  EXPECT_THROW(smoothFeature(mesh, surface, {0, 1}, {0}, true, {SmoothMode::BSpline, {}}),
               InvalidArgument);
  EXPECT_TRUE(
      smoothFeature(mesh, surface, {}, {}, false, {SmoothMode::BSpline, {}}).points.empty());
}

}  // namespace
}  // namespace meshwire::core
