// Fissure and crease tracing against the generators' analytic ground truth:
// two seeds per fissure (its ends), livewire and livelane with a wandering cursor + snapping,
// and the smoothed curve; a length-only path as the anchor that strays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/feature/feature_tracer.h"
#include "core/measure/curve_distance.h"
#include "core/sample/crease_block_generator.h"
#include "core/sample/molar_generator.h"
#include "tests/support/molar_fixture.h"

namespace meshwire::core {
namespace {

using test::nearestVertex;
using test::pathPoints;

struct Deviation {
  double mean = 0.0, max = 0.0;  // in units of L
};

// The distances of `meshwire-cli compare`, from the curve's points to the truth.
Deviation deviation(const std::vector<Vec3>& points, const Polyline& truth, bool closed, double L) {
  Polyline reference = truth;
  if (closed) reference.push_back(truth.front());  // a Curve's loop repeats its first point
  const CurveDistance d = compareCurves(Curve{points}, Curve{reference});
  return {d.curveToReference.mean / L, d.curveToReference.max / L};
}

class MolarFissures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sample_ = new SampleMesh(test::molarSample());
    mesh_ = new Mesh(sample_->geometry);
    fields_ = new MeshFields(*mesh_);
    lengthFields_ = new MeshFields(*mesh_, [] {
      FieldOptions o;
      o.cost.mode = CostMode::Length;
      return o;
    }());
  }
  static void TearDownTestSuite() {
    delete lengthFields_;
    delete fields_;
    delete mesh_;
    delete sample_;
  }
  static std::vector<VertexId> endSeeds(size_t f) {
    return test::fissureSeeds(*mesh_, *sample_, f);
  }
  static SampleMesh* sample_;
  static Mesh* mesh_;
  static MeshFields* fields_;
  static MeshFields* lengthFields_;
};
SampleMesh* MolarFissures::sample_ = nullptr;
Mesh* MolarFissures::mesh_ = nullptr;
MeshFields* MolarFissures::fields_ = nullptr;
MeshFields* MolarFissures::lengthFields_ = nullptr;

TEST_F(MolarFissures, LivewireWithTwoSeedsFollowsEveryFissure) {
  const double L = mesh_->meanEdgeLength();
  FeatureRequest request;
  request.smooth.mode = SmoothMode::BSpline;
  const FieldSet& set = fields_->update();
  double lengthOnlyWorst = 0.0;
  for (size_t f = 0; f < sample_->features.size(); ++f) {
    const bool closed = sample_->featureClosed[f];
    request.closed = closed;
    FeatureTracer tracer(*mesh_, set, request);
    const TracedFeature traced = tracer.trace(endSeeds(f));
    ASSERT_TRUE(traced.trace.found) << sample_->featureNames[f];
    const Deviation raw =
        deviation(pathPoints(*mesh_, traced.trace.vertexPath), sample_->features[f], closed, L);
    EXPECT_LE(raw.mean, 0.5) << sample_->featureNames[f];
    EXPECT_LE(raw.max, 2.0) << sample_->featureNames[f];
    const Deviation smooth = deviation(traced.smoothed->points, sample_->features[f], closed, L);
    // The spline must not pull the curve off the fissure; with the raw path within about
    // 0.19 L of the centre-line it has little left to gain (0.1857 vs 0.1851 on one fissure).
    EXPECT_LT(smooth.mean, raw.mean + 0.005) << sample_->featureNames[f];

    FeatureTracer lengthTracer(*mesh_, lengthFields_->update(), request);
    const TracedFeature straight = lengthTracer.trace(endSeeds(f));
    const Deviation anchor =
        deviation(pathPoints(*mesh_, straight.trace.vertexPath), sample_->features[f], closed, L);
    lengthOnlyWorst = std::max(lengthOnlyWorst, anchor.max);
    RecordProperty(sample_->featureNames[f] + "_mean_L", std::to_string(raw.mean));
    RecordProperty(sample_->featureNames[f] + "_length_only_mean_L", std::to_string(anchor.mean));
  }
  // A length-only path cuts across the curved fissures: it strays several L somewhere.
  EXPECT_GT(lengthOnlyWorst, 4.0);
}

// The cursor walks the fissure one or two rings off to either side (a hand is not exact);
// with --snap every cursor vertex first climbs onto the fissure.
TEST_F(MolarFissures, LivelaneWithAWanderingCursorAndSnapping) {
  const double L = mesh_->meanEdgeLength();
  const FieldSet& set = fields_->update();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(1.0, 2.0);
  for (size_t f = 0; f < sample_->features.size(); ++f) {
    if (sample_->featureClosed[f]) continue;
    const Polyline& line = sample_->features[f];
    std::vector<VertexId> cursor = {nearestVertex(*mesh_, line.front())};
    double walked = 0.0;
    int side = 1;
    for (size_t i = 1; i + 1 < line.size(); ++i) {
      walked += (line[i] - line[i - 1]).norm();
      if (walked < L) continue;
      walked = 0.0;
      const Vec3 tangent = (line[i + 1] - line[i - 1]).normalized();
      const Vec3 across = Vec3(-tangent.y(), tangent.x(), 0.0).normalized();
      side = -side;
      const VertexId v = nearestVertex(*mesh_, line[i] + side * offset(random) * L * across);
      if (v != cursor.back()) cursor.push_back(v);
    }
    cursor.push_back(nearestVertex(*mesh_, line.back()));
    FeatureRequest request;
    request.method = WrapMethod::Livelane;
    request.cursorMode = true;
    request.snap = true;
    FeatureTracer tracer(*mesh_, set, request);
    const TracedFeature traced = tracer.trace(cursor);
    ASSERT_TRUE(traced.trace.found) << sample_->featureNames[f];
    EXPECT_FALSE(traced.trace.autoSeeds.empty()) << sample_->featureNames[f];
    const Deviation raw = deviation(pathPoints(*mesh_, traced.trace.vertexPath), line, false, L);
    EXPECT_LE(raw.mean, 0.5) << sample_->featureNames[f];
    EXPECT_LE(raw.max, 2.0) << sample_->featureNames[f];
  }
}

TEST(CreaseBlock, LivewireFollowsEverySharpCrease) {
  const SampleMesh sample = generateCreaseBlock({40, 1});
  const Mesh mesh(sample.geometry);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  const double L = mesh.meanEdgeLength();
  int checked = 0;
  for (size_t f = 0; f < sample.features.size(); ++f) {
    if (sample.featureNames[f].rfind("sharp-", 0) != 0) continue;
    const Polyline& line = sample.features[f];
    const bool closed = sample.featureClosed[f];
    FeatureRequest request;
    request.closed = closed;
    FeatureTracer tracer(mesh, set, request);
    const std::vector<VertexId> seeds =
        closed ? std::vector<VertexId>{nearestVertex(mesh, line.front()),
                                       nearestVertex(mesh, line[line.size() / 2])}
               : std::vector<VertexId>{nearestVertex(mesh, line.front()),
                                       nearestVertex(mesh, line.back())};
    const TracedFeature traced = tracer.trace(seeds);
    ASSERT_TRUE(traced.trace.found);
    const Deviation raw = deviation(pathPoints(mesh, traced.trace.vertexPath), line, closed, L);
    EXPECT_LE(raw.mean, 0.05) << sample.featureNames[f];  // on the crease edges themselves
    EXPECT_LE(raw.max, 0.5) << sample.featureNames[f];
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

}  // namespace
}  // namespace meshwire::core
