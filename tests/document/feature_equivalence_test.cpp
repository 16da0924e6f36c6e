// The GUI's feature equals `meshwire-cli trace`'s for the same seeds and options, vertex for
// vertex: scissors, livewire and livelane, open and closed, snapping on and off, on real and
// generated meshes. Both run core's one editor, so any drift fails here.
#include <gtest/gtest.h>

#include "tests/document/document_test_util.h"

namespace meshwire {
namespace {

using core::VertexId;
using core::WrapMethod;

struct MeshCase {
  std::string name;
  std::optional<core::LoadedMesh> mesh;
  std::vector<int64_t> fileIds;  // seeds, or livelane's cursor walk ends
};

// A cursor walk for livelane: the length-free walk the CLI test gives, here the seeds' own
// vertices with the vertices between them on a straight line of picks (file order is enough:
// every id is a valid cursor and the walk is the same for both).
std::vector<VertexId> vertices(const core::LoadedMesh& mesh, const std::vector<int64_t>& ids) {
  std::vector<VertexId> out;
  for (int64_t id : ids) out.push_back(*mesh.toVertex(id));
  return out;
}

std::vector<MeshCase> cases() {
  std::vector<MeshCase> out;
  out.push_back({"fandisk", test::loadCgalMesh("fandisk.off"), {4193, 4746}});
  out.push_back({"anchor_dense", test::loadCgalMesh("anchor_dense.off"), {300, 2500}});
  core::LoadedMesh molar = test::generatedMolar();
  const auto n = static_cast<int64_t>(molar.mesh.vertexCount());
  out.push_back({"molar", std::move(molar), {n / 5, n / 2, (4 * n) / 5}});
  core::LoadedMesh block = test::generatedCreaseBlock();
  const auto m = static_cast<int64_t>(block.mesh.vertexCount());
  out.push_back({"crease-block", std::move(block), {m / 7, (3 * m) / 5}});
  return out;
}

TEST(FeatureEquivalence, GuiDocumentEqualsCliTraceVertexForVertex) {
  int compared = 0;
  for (MeshCase& c : cases()) {
    if (!c.mesh) continue;  // libcgal-demo missing: the generated meshes still run
    const std::vector<VertexId> seeds = vertices(*c.mesh, c.fileIds);
    ui::Document document;
    test::openInDocument(document, *c.mesh);
    for (WrapMethod method : {WrapMethod::Scissors, WrapMethod::Livewire, WrapMethod::Livelane})
      for (bool closed : {false, true})
        for (bool snap : {false, true}) {
          const std::string what = c.name + " " + core::toString(method) +
                                   (closed ? " closed" : " open") + (snap ? " snap" : "");
          const core::TracedFeature cli =
              test::traceAsCli(c.mesh->mesh, method, snap, closed, seeds);
          document.cancelFeature();
          const bool traced = test::traceInDocument(document, method, snap, closed, seeds);
          ASSERT_EQ(traced, cli.trace.found) << what << ": " << document.lastError();
          if (!traced) continue;
          const ui::Feature& gui = document.features().back();
          EXPECT_EQ(gui.path(), cli.trace.vertexPath) << what;
          EXPECT_EQ(gui.core(), cli.trace.feature) << what;
          EXPECT_EQ(gui.repeatedVertices(), cli.trace.repeatedVertices) << what;
          ++compared;
        }
  }
  EXPECT_GE(compared, 24);  // the two generated meshes at least, every combination
}

// The curve the GUI draws and exports for a committed feature is trace's refined curve for the
// same seeds (refinement on, the default of both), point for point.
TEST(FeatureEquivalence, GuiRefinedCurveEqualsCliTraceRefinedCurve) {
  int compared = 0;
  for (MeshCase& c : cases()) {
    if (!c.mesh || c.name == "anchor_dense") continue;  // three meshes are enough here
    const std::vector<VertexId> seeds = vertices(*c.mesh, c.fileIds);
    ui::Document document;
    test::openInDocument(document, *c.mesh);
    ASSERT_EQ(document.toolSettings().refine, core::RefineMode::Feature);
    for (WrapMethod method : {WrapMethod::Livewire, WrapMethod::Livelane})
      for (bool closed : {false, true})
        for (bool snap : {false, true}) {
          const std::string what = c.name + " " + core::toString(method) +
                                   (closed ? " closed" : " open") + (snap ? " snap" : "");
          const core::TracedFeature cli = test::traceAsCli(c.mesh->mesh, method, snap, closed,
                                                           seeds, core::RefineMode::Feature);
          document.cancelFeature();
          if (!test::traceInDocument(document, method, snap, closed, seeds)) continue;
          const core::TracedFeature* gui =
              document.featureCurve(static_cast<int>(document.features().size()) - 1);
          ASSERT_TRUE(gui && gui->refined && cli.refined) << what;
          ASSERT_EQ(gui->refined->points.size(), cli.refined->points.size()) << what;
          for (size_t i = 0; i < cli.refined->points.size(); ++i) {
            EXPECT_EQ(gui->refined->points[i].triangle, cli.refined->points[i].triangle) << what;
            EXPECT_EQ(gui->refined->points[i].position, cli.refined->points[i].position) << what;
          }
          // Off the edge graph: some point lies inside a triangle or on an edge, not on a vertex.
          EXPECT_TRUE(
              std::count(gui->refined->meshVertex.begin(), gui->refined->meshVertex.end(), -1) > 0)
              << what;
          ++compared;
        }
  }
  EXPECT_GE(compared, 16);
}

TEST(FeatureEquivalence, TwoSeedLoopOnFandiskEnclosesSomething) {
  // The GUI's two-seed loop used to retrace its first segment (59 + 59 vertices, 59 distinct).
  auto mesh = test::loadCgalMesh("fandisk.off");
  if (!mesh) GTEST_SKIP() << "libcgal-demo not installed";
  ui::Document document;
  test::openInDocument(document, *mesh);
  ASSERT_TRUE(test::traceInDocument(document, WrapMethod::Scissors, true, true,
                                    vertices(*mesh, {4193, 4746})));
  const ui::Feature& loop = document.features().back();
  ASSERT_TRUE(loop.closed);
  ASSERT_EQ(loop.segments.size(), 2u);
  const std::vector<VertexId> path = loop.path();
  EXPECT_TRUE(loop.repeatedVertices().empty());
  // Only the start comes back; the two halves share nothing but the seeds.
  EXPECT_EQ(path.front(), path.back());
  std::vector<VertexId> first(loop.segments[0].begin() + 1, loop.segments[0].end() - 1);
  for (size_t i = 1; i + 1 < loop.segments[1].size(); ++i)
    EXPECT_EQ(std::count(first.begin(), first.end(), loop.segments[1][i]), 0);
}

}  // namespace
}  // namespace meshwire
