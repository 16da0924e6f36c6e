// The profile fit and the re-trace of core/retrace on hand-made height fields with a known
// crease: the fit finds the crease beside a path laid off it, the re-trace follows it under
// noise, and what has no crease (or no noise, or is livelane) keeps its path.
#include "core/retrace/profile_retrace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

#include "core/fields/mesh_fields.h"
#include "core/mesh/errors.h"
#include "core/retrace/mesh_edge_crease.h"
#include "core/sample/scan_part_generator.h"
#include "core/wrap/live_path.h"

namespace meshwire::core {
namespace {

constexpr int kCols = 90, kRows = 40;  // unit cells, the crease along y = kCreaseY
constexpr double kCreaseY = 20.0;

// A jittered grid (a quarter cell, random diagonals) with heights height(x, y) plus Gaussian
// noise of `noise` cells: the crease runs across the triangles, as on a scan. Without the
// jitter a crease along a grid row is a chain of mesh edges, as on a CAD part.
Mesh heightField(const std::function<double(double, double)>& height, double noise,
                 uint32_t seed = 7, double jitterCells = 0.25) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-jitterCells, jitterCells);
  std::normal_distribution<double> gauss(0.0, 1.0);
  MeshGeometry g;
  for (int j = 0; j <= kRows; ++j)
    for (int i = 0; i <= kCols; ++i) {
      const bool edge = i == 0 || j == 0 || i == kCols || j == kRows;
      const double x = i + (edge ? 0.0 : jitter(random)), y = j + (edge ? 0.0 : jitter(random));
      g.points.emplace_back(x, y, height(x, y) + noise * gauss(random));
    }
  auto id = [](int i, int j) { return j * (kCols + 1) + i; };
  std::bernoulli_distribution diagonal(0.5);
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kCols; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (diagonal(random)) {
        g.triangles.push_back({a, b, c});
        g.triangles.push_back({a, c, d});
      } else {
        g.triangles.push_back({a, b, d});
        g.triangles.push_back({b, c, d});
      }
    }
  return Mesh(std::move(g));
}

// A valley bending 2 * atan(0.2) (23 degrees) along y = kCreaseY.
double valley(double, double y) { return 0.2 * std::abs(y - kCreaseY); }

VertexId nearest(const Mesh& mesh, double x, double y) {
  VertexId best = 0;
  for (VertexId v = 1; v < mesh.vertexCount(); ++v)
    if ((mesh.point(v).head<2>() - Eigen::Vector2d(x, y)).norm() <
        (mesh.point(best).head<2>() - Eigen::Vector2d(x, y)).norm())
      best = v;
  return best;
}

// A scissors path held near the line y = kCreaseY + offset by its weights alone (length times
// 1 + 50 (distance to that line)^2), from x = 10 to x = 80.
std::vector<VertexId> pathAlong(const Mesh& mesh, double offset) {
  std::vector<float> weights(mesh.directedEdgeCount());
  for (VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const Vec3 mid = 0.5 * (mesh.point(u) + mesh.point(mesh.edgeTarget(e)));
      const double d = mid.y() - (kCreaseY + offset);
      weights[e] = static_cast<float>((mesh.point(mesh.edgeTarget(e)) - mesh.point(u)).norm() *
                                      (1.0 + 50.0 * d * d));
    }
  TraceOptions options;
  options.method = WrapMethod::Scissors;
  options.seeds = {nearest(mesh, 10, kCreaseY + offset), nearest(mesh, 80, kCreaseY + offset)};
  return traceFeature(mesh, weights, options).vertexPath;
}

// Scissors on the default fields from x = 10 to x = 80 along the crease row y = kCreaseY.
TraceResult traceAlongCreaseRow(const Mesh& mesh) {
  MeshFields fields(mesh, FieldOptions{});
  TraceOptions options;
  options.method = WrapMethod::Scissors;
  options.seeds = {nearest(mesh, 10, kCreaseY), nearest(mesh, 80, kCreaseY)};
  return traceFeature(mesh, fields.update().weight, options);
}

double meanOffCrease(const Mesh& mesh, const std::vector<VertexId>& path) {
  double sum = 0.0;
  for (VertexId v : path) sum += std::abs(mesh.point(v).y() - kCreaseY);
  return sum / static_cast<double>(path.size()) / mesh.meanEdgeLength();
}

// A crease between a flat floor (y < kCreaseY) and a wall rising at 0.7 whose slope fades to
// 0 over 6 cells (scan-part's close pair): the flanks' curvatures differ, 0 and -0.7 / 6.
double floorAndWall(double, double y) {
  const double d = std::clamp(y - kCreaseY, 0.0, 6.0);
  return 0.7 * (d - d * d / 12.0);
}

// The fitted crease's mean distance to y = kCreaseY over the stations away from the ends, in L.
double meanCreaseError(const Mesh& mesh, const CreaseProfile& profile) {
  double sum = 0.0;
  int count = 0;
  for (const Vec3& p : profile.crease)
    if (p.x() > 20 && p.x() < 70) sum += std::abs(p.y() - kCreaseY), ++count;
  EXPECT_GT(count, 100);
  return sum / std::max(1, count) / mesh.meanEdgeLength();
}

TEST(CreaseProfileFit, FindsAnExactCreaseBesideThePath) {
  const Mesh mesh = heightField(valley, 0.0);
  const double L = mesh.meanEdgeLength();
  const std::vector<VertexId> path = pathAlong(mesh, 0.7 * L);
  ASSERT_GT(meanOffCrease(mesh, path), 0.5);  // the path is well off the crease
  const CreaseProfile profile = fitCreaseProfile(mesh, path);
  ASSERT_EQ(profile.band.size(), profile.distance.size());
  EXPECT_EQ(profile.fitted, profile.stations);
  EXPECT_GT(profile.medianKinkF, 100.0);       // an exact kink: the smooth profile leaves a lot
  EXPECT_NEAR(profile.asymmetry, 0.0, 0.003);  // a symmetric valley
  EXPECT_LT(meanCreaseError(mesh, profile), 0.03);
  // Every band vertex within a cell of the crease, away from the ends: its distance to the
  // fitted crease is its distance to y = kCreaseY. (Farther out the frame's tilt shows: the
  // distance is read in the plane of the path's flank, 0.2 steep, not in the xy plane.)
  int checked = 0;
  double meanError = 0.0;
  for (size_t b = 0; b < profile.band.size(); ++b) {
    const Vec3& p = mesh.point(profile.band[b]);
    if (p.x() < 20 || p.x() > 70 || std::abs(p.y() - kCreaseY) > 1.0) continue;
    const double error = std::abs(profile.distance[b] - std::abs(p.y() - kCreaseY)) / L;
    EXPECT_LT(error, 0.15) << "vertex " << profile.band[b] << " at " << p.transpose();
    meanError += error;
    ++checked;
  }
  ASSERT_GT(checked, 80);
  // Without the fit (the crease taken where the path runs) the error would be 0.7 L.
  EXPECT_LT(meanError / checked, 0.05);
}

TEST(CreaseProfileFit, SharesTheFlanksAsymmetryAlongThePath) {
  const Mesh mesh = heightField(floorAndWall, 0.0);
  const double L = mesh.meanEdgeLength();
  const std::vector<VertexId> path = pathAlong(mesh, 0.5 * L);
  const CreaseProfile shared = fitCreaseProfile(mesh, path);
  ASSERT_EQ(shared.crease.size(), static_cast<size_t>(shared.stations));
  // The wall's -0.7 / 12 d^2 is half symmetric (q x^2) and half odd (s u|u|): |s| = 0.7 / 24
  // per cell^2, in L: times L.
  EXPECT_NEAR(std::abs(shared.asymmetry), 0.7 / 24.0 * L, 0.01);
  EXPECT_GT(shared.asymmetryEvidence, 100.0);
  ProfileFitOptions symmetricOnly;
  symmetricOnly.minAsymmetryEvidence = std::numeric_limits<double>::infinity();
  const CreaseProfile symmetric = fitCreaseProfile(mesh, path, symmetricOnly);
  EXPECT_EQ(symmetric.asymmetry, 0.0);
  // Left out, the asymmetry shifts the kink by about 1.5 s / k (k = 0.35): 0.14 L.
  const double withError = meanCreaseError(mesh, shared);
  const double withoutError = meanCreaseError(mesh, symmetric);
  EXPECT_GT(withoutError, 0.1);
  // Shared, the error is what s read on the band's width (where the wall levels out beyond 6
  // cells) leaves: 0.044 L measured.
  EXPECT_LT(withError, 0.06);

  // Under 10% noise the asymmetry is still read, and the crease found as well.
  const Mesh noisy = heightField(floorAndWall, 0.1 * L);
  const std::vector<VertexId> noisyPath = pathAlong(noisy, 0.5 * L);
  const CreaseProfile noisyFit = fitCreaseProfile(noisy, noisyPath);
  EXPECT_GT(noisyFit.asymmetryEvidence, 4.0);
  EXPECT_NEAR(std::abs(noisyFit.asymmetry), 0.7 / 24.0 * L, 0.01);
  const double noisyError = meanCreaseError(noisy, noisyFit);
  EXPECT_LT(noisyError, 0.08);
  EXPECT_LT(noisyError,
            0.5 * meanCreaseError(noisy, fitCreaseProfile(noisy, noisyPath, symmetricOnly)));
}

TEST(ProfileRetrace, FollowsTheCreaseUnderNoise) {
  const Mesh clean = heightField(valley, 0.0);
  const Mesh noisy = heightField(valley, 0.1 * clean.meanEdgeLength());
  EXPECT_EQ(retraceScope(clean, RetraceMode::Auto), RetraceScope::RunsAcrossTriangles);
  EXPECT_EQ(retraceScope(noisy, RetraceMode::Auto), RetraceScope::EveryRun);
  EXPECT_EQ(retraceScope(noisy, RetraceMode::Off), RetraceScope::None);
  EXPECT_EQ(retraceScope(clean, RetraceMode::On), RetraceScope::EveryRun);
  const std::vector<VertexId> path = pathAlong(noisy, 0.8 * noisy.meanEdgeLength());
  const double before = meanOffCrease(noisy, path);
  const std::vector<VertexId> after = retraceSegment(noisy, path);
  EXPECT_GT(before, 0.6);
  // The best vertex path sits about 0.25 L from a line across the triangles.
  EXPECT_LT(meanOffCrease(noisy, after), 0.35);
  EXPECT_EQ(after.front(), path.front());
  EXPECT_EQ(after.back(), path.back());
  for (size_t i = 0; i + 1 < after.size(); ++i)
    EXPECT_GE(noisy.findEdge(after[i], after[i + 1]), 0) << "not an edge path at " << i;
}

FeaturePath scissorsFeature(const std::vector<VertexId>& path) {
  FeaturePath feature;
  feature.method = WrapMethod::Scissors;
  feature.seeds = {Seed{path.front()}, Seed{path.back()}};
  feature.segments = {path};
  feature.finished = true;
  return feature;
}

// Without noise, auto re-traces a run only where its crease crosses the triangles: a crease on
// mesh edges (an unjittered grid row) keeps its exact first path bit for bit, one across the
// jittered triangles is followed, and a run shorter than 16 L is kept.
TEST(ProfileRetrace, CleanMeshesRetraceOnlyRunsAcrossTriangles) {
  const Mesh onEdges = heightField(valley, 0.0, 7, 0.0);
  const TraceResult exact = traceAlongCreaseRow(onEdges);
  ASSERT_TRUE(exact.found);
  EXPECT_LT(meanOffCrease(onEdges, exact.vertexPath), 1e-12);  // the grid row itself
  // Every edge of the row carries the whole bend: its triangles' other edges are flat.
  EXPECT_EQ(bendCarryingEdgeShare(onEdges, exact.vertexPath), 1.0);
  EXPECT_FALSE(runCrossesTriangles(onEdges, exact.vertexPath));
  EXPECT_EQ(retraceFeature(onEdges, exact.feature), exact.feature);

  const Mesh across = heightField(valley, 0.0);
  const std::vector<VertexId> off = pathAlong(across, 0.8);
  EXPECT_LT(bendCarryingEdgeShare(across, off), 0.4);
  EXPECT_TRUE(runCrossesTriangles(across, off));
  const FeaturePath retraced = retraceFeature(across, scissorsFeature(off));
  EXPECT_EQ(retraced.path(), retraceSegment(across, off));
  EXPECT_GT(meanOffCrease(across, off), 0.6);
  EXPECT_LT(meanOffCrease(across, retraced.path()), 0.35);

  const std::vector<VertexId> shortRun(off.begin(), off.begin() + 12);
  ASSERT_LT(pathLength(across, shortRun), 16.0 * across.meanEdgeLength());
  const FeaturePath shortFeature = scissorsFeature(shortRun);
  EXPECT_EQ(retraceFeature(across, shortFeature), shortFeature);
}

// A valley round a circle of radius 4 cells (3.4 L), traced three-quarters round by scissors
// through three seeds on the default weights; its mean distance to the circle, in L, over
// the path resampled at L / 10.
struct TightBend {
  Mesh mesh;
  FeaturePath first;
  static constexpr double kX = 45.0, kY = 20.0, kRadius = 4.0;
  explicit TightBend(uint32_t seed)
      : mesh(heightField(
            [](double x, double y) {
              return 0.25 * std::abs(std::hypot(x - kX, y - kY) - kRadius);
            },
            0.05 * 1.14, seed)) {
    MeshFields fields(mesh, FieldOptions{});
    const std::vector<float> weights = fields.update().weight;
    TraceOptions options;
    options.method = WrapMethod::Scissors;
    const auto onCircle = [&](double angle) {
      return nearest(mesh, kX + kRadius * std::cos(angle), kY + kRadius * std::sin(angle));
    };
    options.seeds = {onCircle(-2.3), onCircle(0.0), onCircle(2.3)};
    first = traceFeature(mesh, weights, options).feature;
  }
  double offCircle(const std::vector<VertexId>& path) const {
    double sum = 0.0;
    int count = 0;
    for (size_t i = 0; i + 1 < path.size(); ++i)
      for (int s = 0; s < 10; ++s) {
        const Vec3 p =
            mesh.point(path[i]) + (mesh.point(path[i + 1]) - mesh.point(path[i])) * (s / 10.0);
        sum += std::abs(std::hypot(p.x() - kX, p.y() - kY) - kRadius);
        ++count;
      }
    return sum / std::max(1, count) / mesh.meanEdgeLength();
  }
};

// A zero-area triangle beside a crease of mesh edges has no normal, so it is no bend: the
// crease edges beside it still carry their triangles' bend (read as edgeDihedralTerm reads a
// degenerate face), and auto keeps the exact path.
TEST(ProfileRetrace, DegenerateFaceBesideAnEdgeCreaseIsNoBend) {
  const Mesh grid = heightField(valley, 0.0, 7, 0.0);
  const TraceResult exact = traceAlongCreaseRow(grid);
  ASSERT_TRUE(exact.found);
  // The vertex one row above the crease at x = 40 moved onto its neighbour at x = 41: the
  // triangle between them and the crease row has zero area, every other face stays in its
  // flank's plane.
  MeshGeometry g;
  for (VertexId v = 0; v < grid.vertexCount(); ++v) g.points.push_back(grid.point(v));
  for (int f = 0; f < grid.triangleCount(); ++f) g.triangles.push_back(grid.triangle(f));
  g.points[nearest(grid, 40, kCreaseY + 1)] = grid.point(nearest(grid, 41, kCreaseY + 1));
  const Mesh collapsed(std::move(g));
  int degenerate = 0;
  for (int f = 0; f < collapsed.triangleCount(); ++f)
    degenerate += collapsed.faceNormal(f).isZero() ? 1 : 0;
  ASSERT_GE(degenerate, 1);
  EXPECT_EQ(bendCarryingEdgeShare(collapsed, exact.vertexPath), 1.0);
  EXPECT_FALSE(runCrossesTriangles(collapsed, exact.vertexPath));
}

TEST(ProfileRetrace, KeepsTheFirstPathRoundATightBend) {
  // The fit's windows are 16 L long: round a bend of radius 3.4 L they see most of a circle,
  // not a straight crease. Unguarded, the re-trace lands 0.09 L farther off than the first
  // path (0.264 against 0.174 L); with the stations turning more than 60 degrees keeping the
  // first path's offsets, it is the first path.
  RetraceOptions guarded, unguarded;
  guarded.mode = unguarded.mode = RetraceMode::On;
  unguarded.fit.maxWindowTurnDegrees = std::numeric_limits<double>::infinity();
  double first = 0.0, withGuard = 0.0, without = 0.0;
  for (uint32_t seed : {7u, 8u, 9u}) {
    const TightBend bend(seed);
    first += bend.offCircle(bend.first.path()) / 3.0;
    withGuard += bend.offCircle(retraceFeature(bend.mesh, bend.first, guarded).path()) / 3.0;
    without += bend.offCircle(retraceFeature(bend.mesh, bend.first, unguarded).path()) / 3.0;
  }
  EXPECT_GT(without, first + 0.04);
  EXPECT_LT(withGuard, first + 0.01);
}

TEST(ProfileRetrace, KeepsAPathWithNoCreaseBesideIt) {
  // A smooth dome with noise: nothing kinks, so the first path stays exactly.
  const auto dome = [](double x, double y) {
    return -0.002 * ((x - 45) * (x - 45) + (y - 20) * (y - 20));
  };
  const Mesh mesh = heightField(dome, 0.1);
  const std::vector<VertexId> path = pathAlong(mesh, 0.5);
  const CreaseProfile profile = fitCreaseProfile(mesh, path);
  EXPECT_LT(profile.medianKinkF, RetraceOptions{}.minKinkF);
  EXPECT_EQ(retraceSegment(mesh, path), path);
  // An exact plane: every fit leaves no residual at all, and the path stays too.
  const Mesh plane = heightField([](double, double) { return 0.0; }, 0.0);
  const std::vector<VertexId> flat = pathAlong(plane, 0.5);
  EXPECT_EQ(fitCreaseProfile(plane, flat).medianKinkF, 0.0);
  EXPECT_EQ(retraceSegment(plane, flat), flat);
}

TEST(ProfileRetrace, FeatureKeepsSeedsAndWhatWasTraced) {
  const Mesh mesh = heightField(valley, 0.1);
  const std::vector<VertexId> path = pathAlong(mesh, 0.8);
  const FeaturePath feature = scissorsFeature(path);
  const FeaturePath retraced = retraceFeature(mesh, feature);
  EXPECT_EQ(retraced.seeds, feature.seeds);
  EXPECT_EQ(retraced.segments.front(), retraceSegment(mesh, path));
  EXPECT_NE(retraced.segments.front(), path);
  // A segment an earlier call made stays; off keeps everything.
  EXPECT_EQ(retraceFeature(mesh, feature, {}, feature.segments), feature);
  FeaturePath split = feature;  // a seed inserted on the path: both halves were traced
  const size_t half = path.size() / 2;
  split.seeds.insert(split.seeds.begin() + 1, Seed{path[half]});
  split.segments = {std::vector<VertexId>(path.begin(), path.begin() + half + 1),
                    std::vector<VertexId>(path.begin() + half, path.end())};
  EXPECT_EQ(retraceFeature(mesh, split, {}, feature.segments), split);
  EXPECT_NE(retraceFeature(mesh, split), split);
  EXPECT_EQ(retraceFeature(mesh, feature, {.mode = RetraceMode::Off}), feature);
}

// Livelane: the segments between two user seeds are re-traced as one run, and the lane's
// automatic seeds inside it move onto the new run, in order, nearest to where they were.
TEST(ProfileRetrace, LivelaneRunsKeepTheirAutomaticSeedsInOrder) {
  const Mesh mesh = heightField(valley, 0.1);
  const std::vector<VertexId> path = pathAlong(mesh, 0.8);
  const size_t a = path.size() / 3, b = (2 * path.size()) / 3;
  FeaturePath lane;
  lane.method = WrapMethod::Livelane;
  lane.seeds = {Seed{path.front()}, Seed{path[a], SeedKind::Automatic},
                Seed{path[b], SeedKind::Automatic}, Seed{path.back()}};
  lane.segments = {std::vector<VertexId>(path.begin(), path.begin() + a + 1),
                   std::vector<VertexId>(path.begin() + a, path.begin() + b + 1),
                   std::vector<VertexId>(path.begin() + b, path.end())};
  lane.finished = true;
  const FeaturePath retraced = retraceFeature(mesh, lane);
  // The run is the whole path traced again, cut at the two automatic seeds.
  EXPECT_EQ(retraced.path(), retraceSegment(mesh, path));
  ASSERT_EQ(retraced.seeds.size(), 4u);
  EXPECT_EQ(retraced.seeds.front(), lane.seeds.front());
  EXPECT_EQ(retraced.seeds.back(), lane.seeds.back());
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(retraced.segments[k].front(), retraced.seeds[k].vertex);
    EXPECT_EQ(retraced.segments[k].back(), retraced.seeds[k + 1].vertex);
    EXPECT_GE(retraced.segments[k].size(), 2u);
  }
  for (size_t k : {1, 2}) {
    EXPECT_EQ(retraced.seeds[k].kind, SeedKind::Automatic);
    // The crease runs 0.8 L from the first path: the moved seed is about that far away.
    const double moved =
        (mesh.point(retraced.seeds[k].vertex) - mesh.point(lane.seeds[k].vertex)).norm();
    EXPECT_LT(moved / mesh.meanEdgeLength(), 2.0) << k;
  }
}

// A loop on a noisy scan through three features: each segment re-traced on its own would run
// into a neighbouring segment near their shared seed; re-traced as a feature it stays simple.
TEST(ProfileRetrace, FeatureStaysSimple) {
  const ScanPart part = generateScanPart({200, 1, 0.10});
  const Mesh mesh(part.sample.geometry);
  MeshFields fields(mesh, FieldOptions{});
  TraceOptions options;
  options.method = WrapMethod::Scissors;
  options.seeds = {part.info[0].seeds[0], part.info[2].seeds[0], part.info[4].seeds[0]};
  options.closed = true;
  const TraceResult first = traceFeature(mesh, fields.update().weight, options);
  ASSERT_TRUE(first.found);
  ASSERT_TRUE(first.repeatedVertices.empty());
  FeaturePath alone = first.feature;
  for (auto& segment : alone.segments) segment = retraceSegment(mesh, segment);
  ASSERT_FALSE(alone.repeatedVertices().empty());  // the case this test is about
  const FeaturePath retraced = retraceFeature(mesh, first.feature);
  EXPECT_TRUE(retraced.repeatedVertices().empty());
  EXPECT_NE(retraced.segments, first.feature.segments);
  EXPECT_EQ(retraced.seeds, first.feature.seeds);
}

// A mesh without a length scale (every vertex at one point; the fuzzer's case): no fit, the
// feature comes back as it was, whatever the mode.
TEST(ProfileRetrace, MeshWithoutALengthScaleKeepsThePath) {
  MeshGeometry g;
  for (int i = 0; i < 9; ++i) g.points.emplace_back(0.0, 0.0, 0.0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i;
      g.triangles.push_back({a, a + 1, a + 4});
      g.triangles.push_back({a, a + 4, a + 3});
    }
  const Mesh mesh(std::move(g));
  ASSERT_EQ(mesh.meanEdgeLength(), 0.0);
  const std::vector<VertexId> path = {0, 1, 2, 5, 8};
  EXPECT_EQ(fitCreaseProfile(mesh, path).band.size(), 0u);
  EXPECT_FALSE(runCrossesTriangles(mesh, path));
  EXPECT_EQ(retraceSegment(mesh, path), path);
  const FeaturePath feature = scissorsFeature(path);
  for (RetraceMode mode : {RetraceMode::Auto, RetraceMode::On})
    EXPECT_EQ(retraceFeature(mesh, feature, {.mode = mode}), feature);
}

TEST(ProfileRetrace, ModeNames) {
  for (RetraceMode mode : {RetraceMode::Auto, RetraceMode::On, RetraceMode::Off})
    EXPECT_EQ(parseRetraceMode(toString(mode)), mode);
  EXPECT_THROW(parseRetraceMode("sometimes"), InvalidArgument);
}

}  // namespace
}  // namespace meshwire::core
