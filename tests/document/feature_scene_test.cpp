// The refined curve as the GUI draws it (ui/interaction/feature_scene): a tube through the
// curve's points lifted off the surface, with no hairs or spikes where the curve grazes a vertex.
#include "ui/interaction/feature_scene.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/mesh/loaded_mesh.h"
#include "tests/document/document_test_util.h"
#include "tests/support/molar_fixture.h"

namespace meshwire {
namespace {

// The polyline the feature's tube was built from.
vtkPolyData* drawnLine(const ui::FeatureScene& scene, size_t feature) {
  vtkActor* actor = scene.featurePathActors().at(feature);
  vtkAlgorithm* tube = actor->GetMapper()->GetInputAlgorithm();
  return vtkPolyData::SafeDownCast(tube->GetInputDataObject(0, 0));
}

TEST(FeatureScene, RefinedFissuresDrawWithoutHairsOrSpikes) {
  const core::SampleMesh sample = test::molarSample();
  core::LoadedMesh loaded = core::makeLoadedMesh("molar.off", sample.geometry);
  ui::Document document;
  test::openInDocument(document, loaded);
  const core::Mesh& mesh = document.mesh();
  const double L = mesh.meanEdgeLength();
  const double lift = 0.15 * L;  // FeatureScene's lift
  for (size_t f = 0; f < sample.featureNames.size(); ++f) {
    const bool closed = sample.featureClosed[f];
    ASSERT_TRUE(test::traceInDocument(document, core::WrapMethod::Livewire, true, closed,
                                      test::fissureSeeds(mesh, sample, f)))
        << document.lastError();
  }
  vtkNew<vtkRenderer> renderer;
  ui::FeatureScene scene(renderer);
  scene.updateFeatures(document);
  ASSERT_EQ(scene.featurePathActors().size(), sample.featureNames.size());
  for (size_t f = 0; f < sample.featureNames.size(); ++f) {
    const std::string& name = sample.featureNames[f];
    const core::TracedFeature* traced = document.featureCurve(static_cast<int>(f));
    ASSERT_TRUE(traced && traced->refined) << name;
    const auto& curve = traced->refined->points;
    vtkPolyData* line = drawnLine(scene, f);
    ASSERT_NE(line, nullptr) << name;
    const vtkIdType n = line->GetNumberOfPoints();
    ASSERT_GE(n, 2) << name;
    auto at = [&](vtkIdType i) {
      double p[3];
      line->GetPoint(i, p);
      return core::Vec3(p[0], p[1], p[2]);
    };
    double sharpest = 0.0;
    for (vtkIdType i = 0; i < n; ++i) {
      // Each drawn point is a curve point lifted by the lift along a unit normal: no curve
      // point is farther, and none is much nearer (the line is not sunk into the surface).
      double nearest = std::numeric_limits<double>::infinity();
      for (const core::SurfacePoint& q : curve)
        nearest = std::min(nearest, (at(i) - q.position).norm());
      EXPECT_LE(nearest, lift + 1e-5 * L) << name << " point " << i;  // float points
      EXPECT_GE(nearest, 0.9 * lift) << name << " point " << i;
      if (i > 0) {
        EXPECT_GE((at(i) - at(i - 1)).norm(), 1e-3 * L) << name << " point " << i;
      }
      if (i > 0 && i + 1 < n) {
        const core::Vec3 a = at(i) - at(i - 1), b = at(i + 1) - at(i);
        const double c = a.dot(b) / (a.norm() * b.norm());
        sharpest = std::max(sharpest, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
      }
    }
    // Lifted by face normals, the crossings of a fan around a grazed vertex turned back on
    // themselves (180 degree hairpins drawn as spikes).
    EXPECT_LE(sharpest, 120.0) << name;
    RecordProperty("sharpest_turn_" + name, std::to_string(sharpest));
  }
}

}  // namespace
}  // namespace meshwire
