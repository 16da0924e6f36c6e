// Sign-consistent snapping in the GUI (SeedingController, the tools panel's "Seed kind"):
// every later seed of a feature snaps with its first seed's curvature sign, exactly as
// `meshwire-cli trace --snap --snap-keep-sign` (core::FeatureTracer) does.
#include <gtest/gtest.h>

#include "core/feature/feature_tracer.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"
#include "core/wrap/snapping.h"
#include "tests/document/document_test_util.h"
#include "tests/support/molar_fixture.h"

namespace meshwire {
namespace {

// trace --snap --snap-keep-sign (refinement off: the vertex path is the comparison).
core::TracedFeature traceKeepingSign(const core::Mesh& mesh, core::WrapMethod method,
                                     const std::vector<core::VertexId>& seeds, bool keepSign) {
  const core::FieldOptions options;
  core::MeshFields fields(mesh, options);
  core::FeatureRequest request;
  request.method = method;
  request.snap = true;
  request.snapOptions.keepFeatureSign = keepSign;
  request.cost = options.cost;
  core::FeatureTracer tracer(mesh, fields.update(), request);
  return tracer.trace(seeds);
}

TEST(SnapKeepSign, GuiFeatureEqualsTheCliOnEveryOpenMolarFissure) {
  const core::SampleMesh sample = test::molarSample();
  ui::Document document;
  test::openInDocument(document, core::makeLoadedMesh("molar.off", sample.geometry));
  const core::Mesh& mesh = document.mesh();
  ui::ToolSettings tools = document.toolSettings();
  tools.snapOptions.keepFeatureSign = true;
  tools.refine = core::RefineMode::None;
  document.setToolSettings(tools);
  int changedBySign = 0;
  for (core::WrapMethod method : {core::WrapMethod::Scissors, core::WrapMethod::Livewire}) {
    for (size_t f = 0; f < sample.featureNames.size(); ++f) {
      if (sample.featureClosed[f]) continue;
      const std::string what = sample.featureNames[f] + " " + core::toString(method);
      const std::vector<core::VertexId> seeds = test::seedsTwoRingsOff(mesh, sample.features[f]);
      ASSERT_TRUE(test::traceInDocument(document, method, true, false, seeds))
          << document.lastError();
      const ui::Feature& gui = document.features().back();
      const core::TracedFeature cli = traceKeepingSign(mesh, method, seeds, true);
      EXPECT_EQ(gui.path(), cli.trace.vertexPath) << what;
      // Every user seed is of the first one's kind (or on flat ground, sign 0).
      const int sign = core::curvatureSign(mesh, gui.seeds.front().vertex);
      for (const core::Seed& seed : gui.seeds) {
        const int s = core::curvatureSign(mesh, seed.vertex);
        EXPECT_TRUE(s == sign || s == 0) << what << " seed " << seed.vertex;
      }
      const core::TracedFeature plain = traceKeepingSign(mesh, method, seeds, false);
      if (plain.trace.vertexPath != cli.trace.vertexPath) ++changedBySign;
    }
  }
  // The rule matters on the molar: central's end seed climbs onto a convex crest without it.
  EXPECT_GT(changedBySign, 0);
}

}  // namespace
}  // namespace meshwire
