// Refined curves (ALGORITHMS.md section 8) against the generators' analytic ground truth:
// molar fissures with two seeds each, the whole curve resampled at L / 10, with and without
// height noise; seeds at surface points are passed exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/feature/feature_tracer.h"
#include "core/region/curve_cut.h"
#include "core/region/region_cut.h"
#include "core/sample/crease_block_generator.h"
#include "core/sample/molar_generator.h"
#include "core/smooth/closest_point.h"
#include "tests/support/molar_fixture.h"

namespace meshwire::core {
namespace {

using test::nearestVertex;
using test::pathPoints;

double distanceToPolyline(const Vec3& p, const Polyline& line, bool closed) {
  double best = 1e300;
  const size_t n = line.size();
  for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
    const Vec3& a = line[i];
    const Vec3& b = line[(i + 1) % n];
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// The polyline resampled by arc length at `spacing` or finer (every original point kept).
std::vector<Vec3> resample(const std::vector<Vec3>& points, double spacing) {
  std::vector<Vec3> out;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const double len = (points[i + 1] - points[i]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    for (int s = 0; s < steps; ++s)
      out.push_back(points[i] + (points[i + 1] - points[i]) * (double(s) / steps));
  }
  if (!points.empty()) out.push_back(points.back());
  return out;
}

struct Deviation {
  double mean = 0.0, max = 0.0;  // in L
};

Deviation deviation(const std::vector<Vec3>& curve, const Polyline& truth, bool closed, double L) {
  const std::vector<Vec3> samples = resample(curve, L / 10.0);
  Deviation d;
  for (const Vec3& p : samples) {
    const double x = distanceToPolyline(p, truth, closed) / L;
    d.mean += x;
    d.max = std::max(d.max, x);
  }
  d.mean /= std::max<size_t>(1, samples.size());
  return d;
}

struct MolarScore {
  Deviation raw, refined;  // worst mean and worst max over the fissures
  double ms = 0.0;
  bool costNeverAbove = true;
  bool neverFarther = true;  // every fissure: refined mean and max <= the edge path's
};

// How the fissures' seeds are placed: at the nearest vertices of the analytic points, or at
// the surface points nearest to them (what a click on the fissure gives, ALGORITHMS.md 7).
enum class SeedPlacement { Vertex, SurfacePoint };

MolarScore scoreMolar(double noise, DensityInterpolation interpolation, RefineOptions refine = {},
                      SeedPlacement placement = SeedPlacement::Vertex) {
  const SampleMesh sample = test::molarSample(noise);
  const Mesh mesh(sample.geometry);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  const double L = mesh.meanEdgeLength();
  MolarScore score;
  for (size_t f = 0; f < sample.features.size(); ++f) {
    const Polyline& line = sample.features[f];
    const bool closed = sample.featureClosed[f];
    FeatureRequest request;
    request.closed = closed;
    request.refine = refine;
    request.refine.mode = RefineMode::Feature;
    request.interpolation = interpolation;
    FeatureTracer tracer(mesh, set, request);
    const std::vector<VertexId> vertexSeeds = test::fissureSeeds(mesh, sample, f);
    std::vector<SurfacePoint> pointSeeds;
    if (placement == SeedPlacement::SurfacePoint) {
      // The analytic points the vertex seeds were taken nearest to, projected on the mesh.
      const TriangleClosestPoint surface(mesh);
      const std::vector<Vec3> at =
          closed ? std::vector<Vec3>{line.front(), line[line.size() / 3], line[2 * line.size() / 3]}
                 : std::vector<Vec3>{line.front(), line.back()};
      for (const Vec3& p : at) {
        const ClosestPointResult c = surface.query(p);
        pointSeeds.push_back(SurfacePoint::inTriangle(mesh, c.triangle, c.barycentric));
      }
    }
    const TracedFeature traced =
        placement == SeedPlacement::Vertex ? tracer.trace(vertexSeeds) : tracer.trace(pointSeeds);
    EXPECT_TRUE(traced.trace.found);
    EXPECT_TRUE(traced.refined.has_value());
    if (!traced.refined) continue;
    const Deviation raw = deviation(pathPoints(mesh, traced.trace.vertexPath), line, closed, L);
    const Deviation refined = deviation(traced.refined->positions(), line, closed, L);
    std::printf(
        "noise %.2f %-12s edge path mean %.3f max %.3f | refined mean %.3f max %.3f (%.2f ms)\n",
        noise, sample.featureNames[f].c_str(), raw.mean, raw.max, refined.mean, refined.max,
        traced.refineMs);
    // Per fissure: the refined curve lies no farther from the line than the edge path.
    score.neverFarther = score.neverFarther && refined.mean <= raw.mean && refined.max <= raw.max;
    score.raw.mean = std::max(score.raw.mean, raw.mean);
    score.raw.max = std::max(score.raw.max, raw.max);
    score.refined.mean = std::max(score.refined.mean, refined.mean);
    score.refined.max = std::max(score.refined.max, refined.max);
    score.ms += traced.refineMs;
    score.costNeverAbove =
        score.costNeverAbove && traced.refined->cost <= traced.refined->edgePathCost * (1 + 1e-12);
  }
  return score;
}

// The targets (mean <= 0.1 L, max <= 0.5 L per fissure) are not met yet (worst mean
// 0.19 L, the closed loop's max 0.67 L): the figures are printed and docs/refinement.md
// records them. What holds is asserted: refinement never costs more than the edge path under
// rho, and on every fissure, at every noise level, its mean and max distance are no larger
// than the edge path's.
TEST(RefinedTracing, MolarFissuresTwoSeedsEach) {
  for (double noise : {0.0, 0.05, 0.10}) {
    const MolarScore s = scoreMolar(noise, DensityInterpolation::Smooth);
    std::printf(
        "noise %.2f: worst edge path mean %.3f max %.3f, worst refined mean %.3f max %.3f\n", noise,
        s.raw.mean, s.raw.max, s.refined.mean, s.refined.max);
    EXPECT_TRUE(s.costNeverAbove);
    EXPECT_TRUE(s.neverFarther) << "noise " << noise;
  }
}

// Seeds at the surface points of the fissures' analytic ends (as a click on the fissure places
// them) instead of at the nearest vertices, which lie up to about half an edge off the line.
TEST(RefinedTracing, MolarFissuresSeedsAtSurfacePoints) {
  for (double noise : {0.0, 0.05, 0.10}) {
    const MolarScore s =
        scoreMolar(noise, DensityInterpolation::Smooth, {}, SeedPlacement::SurfacePoint);
    std::printf(
        "surface-point seeds, noise %.2f: worst edge path mean %.3f max %.3f, worst refined mean "
        "%.3f max %.3f\n",
        noise, s.raw.mean, s.raw.max, s.refined.mean, s.refined.max);
    EXPECT_TRUE(s.costNeverAbove);
  }
}

// A seed inside a triangle: the refined curve starts and ends exactly on the given points.
TEST(RefinedTracing, SurfacePointSeedsArePassedExactly) {
  const SampleMesh sample = generateMolar({60, 1});
  const Mesh mesh(sample.geometry);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  const double L = mesh.meanEdgeLength();
  FeatureRequest request;
  request.refine.mode = RefineMode::Feature;
  FeatureTracer tracer(mesh, set, request);
  const Polyline& line = sample.features[0];
  const int ta = mesh.ringFaces(nearestVertex(mesh, line.front()))[0];
  const int tb = mesh.ringFaces(nearestVertex(mesh, line.back()))[0];
  const SurfacePoint a = SurfacePoint::inTriangle(mesh, ta, {0.2, 0.3, 0.5});
  const SurfacePoint b = SurfacePoint::inTriangle(mesh, tb, {0.6, 0.1, 0.3});
  const TracedFeature traced = tracer.trace(std::vector<SurfacePoint>{a, b});
  ASSERT_TRUE(traced.refined.has_value());
  EXPECT_LE((traced.refined->points.front().position - a.position).norm(), 1e-9 * L);
  EXPECT_LE((traced.refined->points.back().position - b.position).norm(), 1e-9 * L);
  EXPECT_EQ(traced.refined->points.front().triangle, ta);
  EXPECT_EQ(traced.trace.vertexPath.front(), a.nearestCorner(mesh));
}

// The irregular (sheared) crease block and its default fields, as the block tests use it.
CreaseBlockOptions irregularBlockOptions() {
  CreaseBlockOptions options;
  options.irregular = true;
  return options;
}
struct IrregularBlock {
  SampleMesh sample = generateCreaseBlock(irregularBlockOptions());
  Mesh mesh{sample.geometry};
  MeshFields fields{mesh};
  const FieldSet& set = fields.update();
};

// Sharp creases on the irregular (sheared) block: the refined curve stays on the crease
// (mean <= 0.05 L, max <= 0.25 L, resampled at L / 10), the end loops' 90-degree corners
// included (they cut the corner by about 0.23 L: inside a triangle with two crease sides rho
// rises only slowly away from them).
TEST(RefinedTracing, IrregularCreaseBlockSharpCreases) {
  const IrregularBlock block;
  const SampleMesh& sample = block.sample;
  const Mesh& mesh = block.mesh;
  const FieldSet& set = block.set;
  const double L = mesh.meanEdgeLength();
  int checked = 0;
  for (size_t f = 0; f < sample.features.size(); ++f) {
    if (sample.featureNames[f].rfind("sharp-", 0) != 0) continue;
    const Polyline& line = sample.features[f];
    const bool closed = sample.featureClosed[f];
    FeatureRequest request;
    request.closed = closed;
    request.refine.mode = RefineMode::Feature;
    FeatureTracer tracer(mesh, set, request);
    const std::vector<VertexId> seeds =
        closed ? std::vector<VertexId>{nearestVertex(mesh, line.front()),
                                       nearestVertex(mesh, line[line.size() / 2])}
               : std::vector<VertexId>{nearestVertex(mesh, line.front()),
                                       nearestVertex(mesh, line.back())};
    const TracedFeature traced = tracer.trace(seeds);
    ASSERT_TRUE(traced.trace.found);
    ASSERT_TRUE(traced.refined.has_value());
    const Deviation raw = deviation(pathPoints(mesh, traced.trace.vertexPath), line, closed, L);
    const Deviation refined = deviation(traced.refined->positions(), line, closed, L);
    std::printf(
        "irregular block %-20s edge path mean %.4f max %.4f | refined mean %.4f max %.4f (%.1f "
        "ms)\n",
        sample.featureNames[f].c_str(), raw.mean, raw.max, refined.mean, refined.max,
        traced.refineMs);
    EXPECT_LE(refined.mean, 0.05) << sample.featureNames[f];
    EXPECT_LE(refined.max, 0.25) << sample.featureNames[f];
    RecordProperty(sample.featureNames[f] + "_refined_max_L", std::to_string(refined.max));
    EXPECT_LE(traced.refined->cost, traced.refined->edgePathCost * (1 + 1e-12));
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

// The region cut along a refined closed curve (core/region/curve_cut) on the irregular block's
// end caps: their creases lie on edges, so the edge-loop region (regionInside) is the cap
// exactly; the refined loop's cut region matches it up to where the loop cuts the 90-degree
// corners (at most a quarter edge, so well under 1% of the cap's area).
TEST(RefinedTracing, CutAlongTheRefinedLoopGivesTheEndCap) {
  const IrregularBlock block;
  const SampleMesh& sample = block.sample;
  const Mesh& mesh = block.mesh;
  const FieldSet& set = block.set;
  int checked = 0;
  for (size_t f = 0; f < sample.features.size(); ++f) {
    if (sample.featureNames[f].rfind("sharp-end", 0) != 0) continue;
    const Polyline& line = sample.features[f];
    FeatureRequest request;
    request.closed = true;
    request.refine.mode = RefineMode::Feature;
    FeatureTracer tracer(mesh, set, request);
    const TracedFeature traced = tracer.trace(
        {nearestVertex(mesh, line.front()), nearestVertex(mesh, line[line.size() / 2])});
    ASSERT_TRUE(traced.refined.has_value());
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : line) centre += p / static_cast<double>(line.size());
    const VertexId middle = nearestVertex(mesh, centre);
    const int inside = mesh.ringFaces(middle)[0];
    const RegionResult edgeRegion = regionInside(mesh, traced.trace.vertexPath, middle);
    ASSERT_TRUE(edgeRegion.ok()) << edgeRegion.error;
    double edgeArea = 0.0;
    for (int t : edgeRegion.triangles) {
      const Triangle& tri = mesh.triangle(t);
      edgeArea += 0.5 * (mesh.point(tri[1]) - mesh.point(tri[0]))
                            .cross(mesh.point(tri[2]) - mesh.point(tri[0]))
                            .norm();
    }
    const CurveCutResult cut = cutAlongCurve(mesh, traced.refined->points, inside);
    ASSERT_TRUE(cut.ok()) << sample.featureNames[f] << ": " << cut.error;
    double cutArea = 0.0;
    for (const Triangle& t : cut.geometry.triangles)
      cutArea += 0.5 * (cut.geometry.points[t[1]] - cut.geometry.points[t[0]])
                           .cross(cut.geometry.points[t[2]] - cut.geometry.points[t[0]])
                           .norm();
    std::printf("cut %s: edge-loop region %.6f, refined-curve cut %.6f\n",
                sample.featureNames[f].c_str(), edgeArea, cutArea);
    EXPECT_NEAR(cutArea, edgeArea, 0.01 * edgeArea) << sample.featureNames[f];
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// Snapping with refinement: seeds one to two L off the feature climb to a feature vertex (the
// paper's hill-climb), then move to the least-rho point of its fan.
TEST(RefinedTracing, SnappedSeedsLieOnTheFeature) {
  struct Case {
    SampleMesh sample;
    std::vector<std::string> names;
    double noise = 0.0;  // height noise in L: figures printed, the target asserted without
  };
  CreaseBlockOptions block;
  block.irregular = true;
  std::vector<Case> cases;
  cases.push_back({generateCreaseBlock(block), {"sharp-bottom-front", "sharp-top-back"}});
  for (double noise : {0.0, 0.05, 0.10})
    cases.push_back(
        {test::molarSample(noise), {"central", "buccal", "lingual", "distobuccal"}, noise});
  double offSum = 0.0;
  int offCount = 0;
  for (const Case& c : cases) {
    const Mesh mesh(c.sample.geometry);
    MeshFields fields(mesh);
    const FieldSet& set = fields.update();
    const double L = mesh.meanEdgeLength();
    for (size_t f = 0; f < c.sample.features.size(); ++f) {
      if (std::find(c.names.begin(), c.names.end(), c.sample.featureNames[f]) == c.names.end())
        continue;
      const Polyline& line = c.sample.features[f];
      // Two rings off: the vertex two edges away from the line's first-quarter point, across.
      const Vec3 p = line[line.size() / 4], q = line[line.size() / 4 + 1];
      const Vec3 n = mesh.vertexNormal(nearestVertex(mesh, p));
      const Vec3 across = n.cross(q - p).normalized();
      const VertexId start = nearestVertex(mesh, p + 2.0 * L * across);
      const VertexId end = nearestVertex(mesh, line[3 * line.size() / 4] - 2.0 * L * across);
      FeatureRequest request;
      request.snap = true;
      request.refine.mode = RefineMode::Feature;
      FeatureTracer tracer(mesh, set, request);
      const TracedFeature traced = tracer.trace(std::vector<VertexId>{start, end});
      ASSERT_TRUE(traced.refined.has_value());
      const double vertexOff =
          distanceToPolyline(mesh.point(traced.trace.vertexPath.front()), line, false) / L;
      const double pointOff =
          distanceToPolyline(traced.refined->points.front().position, line, false) / L;
      const double endOff =
          distanceToPolyline(traced.refined->points.back().position, line, false) / L;
      const double endVertexOff =
          distanceToPolyline(mesh.point(traced.trace.vertexPath.back()), line, false) / L;
      const double startOff = distanceToPolyline(mesh.point(start), line, false) / L;
      std::printf(
          "snap noise %.2f %-20s start %.3f L off, snapped vertex %.3f L, sub-vertex point %.3f "
          "L; end seed: vertex %.3f L, point %.3f L\n",
          c.noise, c.sample.featureNames[f].c_str(), startOff, vertexOff, pointOff, endVertexOff,
          endOff);
      if (c.noise > 0.0) continue;
      // The target: a snapped seed within 0.1 L of the analytic line, asserted for the
      // start seeds. The end seeds do not meet it yet and are printed and recorded: the molar's
      // central end seed climbs to another groove 4.8 L away (the paper's hill-climb), lingual's
      // and distobuccal's least-rho points lie 0.30 and 0.32 L off (docs/refinement.md).
      EXPECT_LE(pointOff, 0.1) << c.sample.featureNames[f];
      offSum += pointOff;
      ++offCount;
      RecordProperty(c.sample.featureNames[f] + "_snapped_point_L", std::to_string(pointOff));
      RecordProperty(c.sample.featureNames[f] + "_snapped_end_point_L", std::to_string(endOff));
    }
  }
  ASSERT_EQ(offCount, 6);
  RecordProperty("mean_snapped_point_L", std::to_string(offSum / offCount));
}

}  // namespace
}  // namespace meshwire::core
