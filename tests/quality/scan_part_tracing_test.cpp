// Tracing accuracy on scan-like data (the scan-part generator's analytic centre-lines, paper
// section 3.4): scissors between each line's two end seeds, distance along the whole path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "core/fields/approximate_curvature.h"
#include "core/fields/color_field.h"
#include "core/fields/edge_costs.h"
#include "core/fields/mesh_fields.h"
#include "core/fields/noise_scale.h"
#include "core/retrace/profile_retrace.h"
#include "core/sample/scan_part_generator.h"
#include "core/wrap/live_path.h"
#include "tests/support/arc_length_samples.h"

namespace meshwire::core {
namespace {

double distanceToPolyline(const Vec3& p, const Polyline& line) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 ab = line[i + 1] - line[i];
    const double t =
        std::clamp((p - line[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (line[i] + t * ab - p).norm());
  }
  return best;
}

struct Deviation {
  double mean = 0.0, max = 0.0;  // in L
};

// Along the whole graph path (the protocol): the path's polyline resampled by arc
// length at L / 10, every sample's distance to the analytic line.
Deviation deviation(const Mesh& mesh, const std::vector<VertexId>& path, const Polyline& line) {
  Deviation d;
  const double L = mesh.meanEdgeLength();
  std::vector<Vec3> points;
  for (VertexId v : path) points.push_back(mesh.point(v));
  const std::vector<Vec3> samples = test::resampleByArcLength(points, L / 10.0);
  for (const Vec3& p : samples) {
    const double x = distanceToPolyline(p, line) / L;
    d.mean += x;
    d.max = std::max(d.max, x);
  }
  d.mean /= std::max<size_t>(1, samples.size());
  return d;
}

// At the path's vertices only (this file's protocol before the was read exactly),
// reported beside the along-path figures.
Deviation vertexDeviation(const Mesh& mesh, const std::vector<VertexId>& path,
                          const Polyline& line) {
  Deviation d;
  const double L = mesh.meanEdgeLength();
  for (VertexId v : path) {
    const double x = distanceToPolyline(mesh.point(v), line) / L;
    d.mean += x;
    d.max = std::max(d.max, x);
  }
  d.mean /= std::max<size_t>(1, path.size());
  return d;
}

// The first pass alone: scissors between the two seeds on `weights`.
FeaturePath scissorsFeature(const Mesh& mesh, std::span<const float> weights,
                            const std::array<int, 2>& seeds) {
  TraceOptions options;
  options.method = WrapMethod::Scissors;
  options.seeds = {seeds[0], seeds[1]};
  TraceResult result = traceFeature(mesh, weights, options);
  EXPECT_TRUE(result.found);
  return result.feature;
}

std::vector<VertexId> scissors(const Mesh& mesh, std::span<const float> weights,
                               const std::array<int, 2>& seeds) {
  return scissorsFeature(mesh, weights, seeds).path();
}

// What `trace` gives with the default --retrace auto: the scissors path, then (on a mesh that
// reads noise, or without noise where it crosses triangles) the path traced again along the
// crease its profile fit finds.
std::vector<VertexId> traced(const Mesh& mesh, std::span<const float> weights,
                             const std::array<int, 2>& seeds) {
  return retraceFeature(mesh, scissorsFeature(mesh, weights, seeds)).path();
}

// The floor for any vertex path: the path minimising the integral of (d / L)^2 + 0.01 along
// it, d the distance to the analytic line (the small constant keeps it from wandering).
Deviation oracle(const Mesh& mesh, const ScanPart& part, size_t f) {
  const Polyline& line = part.sample.features[f];
  const double L = mesh.meanEdgeLength();
  Vec3 lo = line.front(), hi = line.front();
  for (const Vec3& p : line) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  lo.array() -= 12 * L, hi.array() += 12 * L;
  std::vector<float> d(mesh.vertexCount());
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    const Vec3& p = mesh.point(v);
    const bool near = (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
    d[v] = near ? static_cast<float>(distanceToPolyline(p, line) / L) : 12.0f;
  }
  std::vector<float> weights(mesh.directedEdgeCount());
  for (VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const VertexId v = mesh.edgeTarget(e);
      const double m = 0.5 * (d[u] + d[v]);
      weights[e] = static_cast<float>((mesh.point(v) - mesh.point(u)).norm() / L * (m * m + 0.01));
    }
  return deviation(mesh, scissors(mesh, weights, part.info[f].seeds), line);
}

struct Scan {
  ScanPart part;
  Mesh mesh;
  explicit Scan(double noise)
      : part(generateScanPart({200, 1, noise})), mesh(part.sample.geometry) {}
};

std::vector<float> weightsFor(const Scan& scan, CostMode mode, double colorWeight = 0.0) {
  FieldOptions options;
  options.cost.mode = mode;
  options.cost.colorWeight = colorWeight;
  MeshFields fields(scan.mesh, options);
  fields.setVertexColors(scan.part.sample.vertexColors);
  return fields.update().weight;
}

// The default cost with the colour term read from a colour field spread by `blur`.
std::vector<float> weightsWithBlur(const Scan& scan, ColorBlur blur, double colorWeight) {
  FieldOptions options;
  options.cost.colorWeight = colorWeight;
  MeshFields fields(scan.mesh, options);  // no colours given: its own colour term is off
  const std::vector<float> color = colorEdgeField(scan.mesh, scan.part.sample.vertexColors, blur);
  const auto normals = faceNormalArray(scan.mesh);
  return computeEdgeCosts(scan.mesh, fields.update().bac, options.cost, normals, color).weight;
}

const char* kinds(const ScanFeatureInfo& info) {
  return info.kind == ScanFeatureKind::Painted ? "painted"
         : info.roundingInL > 0                ? "fissure"
                                               : "crease";
}

class ScanPartDefault : public ::testing::TestWithParam<double> {};

// The targets for the default cost at every noise level, for every line bending 20
// degrees or more (the 15-degree arc is recorded beside its oracle, not asserted). Where a
// target is not met yet, the bound is the measured figure's guard and the comment says so
// (docs/scan-accuracy.md has the table).
TEST_P(ScanPartDefault, FollowsEveryGeometricLine) {
  const double noise = GetParam();
  const Scan scan(noise);
  const std::vector<float> weights = weightsFor(scan, CostMode::Default);
  for (size_t f = 0; f < scan.part.info.size(); ++f) {
    const ScanFeatureInfo& info = scan.part.info[f];
    if (info.kind == ScanFeatureKind::Painted) continue;
    const std::string& name = scan.part.sample.featureNames[f];
    const Polyline& line = scan.part.sample.features[f];
    const Deviation d = deviation(scan.mesh, traced(scan.mesh, weights, info.seeds), line);
    const Deviation floor = oracle(scan.mesh, scan.part, f);
    RecordProperty(name + "_mean_L", std::to_string(d.mean));
    RecordProperty(name + "_oracle_mean_L", std::to_string(floor.mean));
    if (info.bendDegrees < 20) continue;
    const std::string where = name + " at noise " + std::to_string(noise);
    if (info.weakOfClosePair) {
      // Target 0.5 L, met at every noise level (0.26 / 0.26 / 0.28 / 0.40 L).
      EXPECT_LE(d.mean, 0.5) << where;
    } else if (noise <= 0.10 + 1e-9) {
      // Target 0.3 L, met up to 10% noise with the re-trace (worst 0.287 L on draw 1, the fissure;
      // its oracle 0.228 L).
      EXPECT_LE(d.max, 1.5) << where;
      EXPECT_LE(d.mean, 0.3) << where;
    } else {
      EXPECT_LE(d.mean, 0.5) << where;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Noise, ScanPartDefault, ::testing::Values(0.0, 0.05, 0.10, 0.15));

class ScanPartPainted : public ::testing::TestWithParam<double> {};

// A painted stroke on a smooth surface: only the colour term can hold it; without it the path
// cuts the curve (the distance is to the stroke's centre line).
TEST_P(ScanPartPainted, ColourTermHoldsTheStroke) {
  const double noise = GetParam();
  const Scan scan(noise);
  const std::vector<float> on = weightsFor(scan, CostMode::Default, 1.0);
  const std::vector<float> strong = weightsFor(scan, CostMode::Default, 2.0);
  const std::vector<float> off = weightsFor(scan, CostMode::Default, 0.0);
  int checked = 0;
  for (size_t f = 0; f < scan.part.info.size(); ++f) {
    const ScanFeatureInfo& info = scan.part.info[f];
    if (info.kind != ScanFeatureKind::Painted) continue;
    const Polyline& line = scan.part.sample.features[f];
    const Deviation with = deviation(scan.mesh, traced(scan.mesh, on, info.seeds), line);
    const Deviation withTwo = deviation(scan.mesh, traced(scan.mesh, strong, info.seeds), line);
    const Deviation without = deviation(scan.mesh, traced(scan.mesh, off, info.seeds), line);
    // Target 0.3 L, max 1.5 L: met with the default --color-weight 1 up to 10% noise
    // (0.263 / 0.273 / 0.284 L) and with 2 (0.261 / 0.267 / 0.289 L).
    EXPECT_LE(withTwo.mean, 0.3) << noise;
    EXPECT_LE(withTwo.max, 1.5) << noise;
    EXPECT_LE(with.mean, 0.3) << noise;
    EXPECT_LE(with.max, 1.5) << noise;
    EXPECT_GE(without.max, 2.0) << noise;
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

INSTANTIATE_TEST_SUITE_P(Noise, ScanPartPainted, ::testing::Values(0.0, 0.05, 0.10));

// Every variant at every noise level beside the oracle, as docs/scan-accuracy.md reports it
// (run with --gtest_also_run_disabled_tests; it prints markdown rows).
TEST(ScanPartVariants, DISABLED_Table) {
  const std::vector<CostMode> modes = {
      CostMode::Length, CostMode::Paper,        CostMode::EdgeBac, CostMode::Robust,
      CostMode::Scaled, CostMode::ScaledRobust, CostMode::Aniso,   CostMode::MultiScale,
      CostMode::Peak,   CostMode::Default};
  for (double noise : {0.0, 0.05, 0.10, 0.15}) {
    const Scan scan(noise);
    std::printf("\nnoise %.2f L\n| variant |", noise);
    for (size_t f = 0; f < scan.part.info.size(); ++f)
      std::printf(" %s |", scan.part.sample.featureNames[f].c_str());
    std::printf("\n");
    auto row = [&](const std::string& name, auto&& deviationOf) {
      std::printf("| %s |", name.c_str());
      for (size_t f = 0; f < scan.part.info.size(); ++f) {
        const Deviation d = deviationOf(f);
        std::printf(" %.2f / %.2f |", d.mean, d.max);
      }
      std::printf("\n");
    };
    for (CostMode mode : modes) {
      const std::vector<float> weights = weightsFor(scan, mode);
      row(toString(mode), [&](size_t f) {
        return deviation(scan.mesh, scissors(scan.mesh, weights, scan.part.info[f].seeds),
                         scan.part.sample.features[f]);
      });
    }
    const std::vector<float> defaults = weightsFor(scan, CostMode::Default);
    row("default, re-traced (--retrace auto)", [&](size_t f) {
      return deviation(scan.mesh, traced(scan.mesh, defaults, scan.part.info[f].seeds),
                       scan.part.sample.features[f]);
    });
    for (double c : {0.5, 1.0, 2.0, 4.0}) {
      const std::vector<float> painted = weightsFor(scan, CostMode::Default, c);
      row("default, --color-weight " + std::to_string(c), [&](size_t f) {
        return deviation(scan.mesh, traced(scan.mesh, painted, scan.part.info[f].seeds),
                         scan.part.sample.features[f]);
      });
    }
    row("oracle", [&](size_t f) { return oracle(scan.mesh, scan.part, f); });
    (void)kinds;
  }
}

// The colour field's two spreads (ColorBlur) on the painted stroke, as docs/scan-accuracy.md
// reports them.
TEST(ScanPartVariants, DISABLED_ColourBlurTable) {
  for (double noise : {0.0, 0.05, 0.10, 0.15}) {
    const Scan scan(noise);
    for (size_t f = 0; f < scan.part.info.size(); ++f) {
      if (scan.part.info[f].kind != ScanFeatureKind::Painted) continue;
      for (ColorBlur blur : {ColorBlur::TwoPass, ColorBlur::GaussianTwoRing})
        for (double c : {1.0, 2.0}) {
          const Deviation d = deviation(
              scan.mesh, traced(scan.mesh, weightsWithBlur(scan, blur, c), scan.part.info[f].seeds),
              scan.part.sample.features[f]);
          std::printf("noise %.2f %s weight %.1f: %.3f / %.2f\n", noise,
                      blur == ColorBlur::TwoPass ? "two-pass" : "gaussian-two-ring", c, d.mean,
                      d.max);
        }
    }
  }
}

// The default's worst line (bends of 20 degrees or more, the weak wall apart), the weak wall
// and the largest max at every noise level, each line's mean / max beside its oracle's: the
// figures the targets read (docs/scan-accuracy.md, "The targets").
TEST(ScanPartVariants, DISABLED_DefaultSummary) {
  for (double noise : {0.0, 0.05, 0.10, 0.15}) {
    const Scan scan(noise);
    const std::vector<float> weights = weightsFor(scan, CostMode::Default);
    double worst = 0.0, worstMax = 0.0, weak = 0.0, worstAtVertices = 0.0;
    std::printf("noise %.2f:", noise);
    for (size_t f = 0; f < scan.part.info.size(); ++f) {
      const ScanFeatureInfo& info = scan.part.info[f];
      if (info.kind == ScanFeatureKind::Painted) continue;
      const std::vector<VertexId> path = traced(scan.mesh, weights, info.seeds);
      const Deviation d = deviation(scan.mesh, path, scan.part.sample.features[f]);
      const Deviation atVertices = vertexDeviation(scan.mesh, path, scan.part.sample.features[f]);
      const Deviation floor = oracle(scan.mesh, scan.part, f);
      std::printf(" %.3f/%.2f (%.3f; vertices %.3f)", d.mean, d.max, floor.mean, atVertices.mean);
      if (info.bendDegrees < 20) continue;
      if (info.weakOfClosePair) {
        weak = d.mean;
      } else {
        worst = std::max(worst, d.mean);
        worstAtVertices = std::max(worstAtVertices, atVertices.mean);
      }
      worstMax = std::max(worstMax, d.max);
    }
    std::printf("  | worst %.3f weak %.3f max %.2f (worst at vertices %.3f)\n", worst, weak,
                worstMax, worstAtVertices);
  }
}

// The default's figures on other draws of the generator (jitter, diagonals, noise): the worst
// line of 20 degrees or more (the weak wall apart), the weak wall and the largest max per
// seed, along the whole path. A cost tuned on seed 1 alone would show here.
struct SeedFigures {
  double worst = 0.0, weak = 0.0, max = 0.0;
};

SeedFigures defaultFiguresOn(uint32_t seed, double noise) {
  const ScanPart part = generateScanPart({200, seed, noise});
  const Mesh mesh(part.sample.geometry);
  MeshFields fields(mesh, FieldOptions{});
  const std::vector<float> weights = fields.update().weight;
  SeedFigures out;
  for (size_t f = 0; f < part.info.size(); ++f) {
    const ScanFeatureInfo& info = part.info[f];
    if (info.kind == ScanFeatureKind::Painted || info.bendDegrees < 20) continue;
    const Deviation d = deviation(mesh, traced(mesh, weights, info.seeds), part.sample.features[f]);
    if (info.weakOfClosePair)
      out.weak = d.mean;
    else
      out.worst = std::max(out.worst, d.mean);
    out.max = std::max(out.max, d.max);
  }
  return out;
}

class ScanPartSeeds : public ::testing::TestWithParam<double> {};

// Seeds 2-8 beside seed 1, the targets per noise level, with the re-trace. Measured
// (worst line over the eight seeds): 0.266 / 0.282 / 0.291 / 0.375 L at 0 / 5 / 10 / 15% noise
// (0.285 / 0.338 / 0.439 L at 0 / 10 / 15% without the re-trace, 0.315 / 0.355 L at 10 / 15%
// with a symmetric profile fit), the weak wall at most 0.280 / 0.273 / 0.332 / 0.442 L, the
// largest max 1.04 / 0.94 / 1.09 L up to 10%. Draws 9-16, never tuned on: 0.294 / 0.282 /
// 0.321 / 0.365 L (docs/scan-accuracy.md).
TEST_P(ScanPartSeeds, DefaultHoldsOnOtherDraws) {
  const double noise = GetParam();
  for (uint32_t seed = 2; seed <= 8; ++seed) {
    const SeedFigures d = defaultFiguresOn(seed, noise);
    const std::string where = "seed " + std::to_string(seed) + " at noise " + std::to_string(noise);
    EXPECT_LE(d.weak, 0.5) << where;
    if (noise <= 0.10 + 1e-9) {
      EXPECT_LE(d.worst, 0.3) << where;
      EXPECT_LE(d.max, 1.5) << where;
    } else {
      EXPECT_LE(d.worst, 0.5) << where;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Noise, ScanPartSeeds, ::testing::Values(0.0, 0.05, 0.10, 0.15));

// The same figures printed per seed (seeds 1 to MESHWIRE_SCAN_SEEDS, default 4).
TEST(ScanPartVariants, DISABLED_SeedsSummary) {
  const char* seedsEnv = std::getenv("MESHWIRE_SCAN_SEEDS");
  const int seeds = seedsEnv ? std::max(1, std::atoi(seedsEnv)) : 4;
  for (double noise : {0.0, 0.05, 0.10, 0.15}) {
    SeedFigures all;
    std::printf("noise %.2f:", noise);
    for (int seed = 1; seed <= seeds; ++seed) {
      const SeedFigures d = defaultFiguresOn(static_cast<uint32_t>(seed), noise);
      std::printf(" %.3f/%.3f/%.2f", d.worst, d.weak, d.max);
      all.worst = std::max(all.worst, d.worst);
      all.weak = std::max(all.weak, d.weak);
      all.max = std::max(all.max, d.max);
    }
    std::printf("  | worst %.3f weak %.3f max %.2f\n", all.worst, all.weak, all.max);
  }
}

}  // namespace
}  // namespace meshwire::core
