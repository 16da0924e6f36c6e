// Every edit of the GUI's document against core's own answer: the same edit made by a
// LivePath on the same feature gives the same FeaturePath; undo restores the state before it
// and redo the state after it. Headless: no Qt event loop, no display.
#include <gtest/gtest.h>

#include <fstream>

#include "core/fields/mesh_fields.h"
#include "core/retrace/profile_retrace.h"
#include "tests/document/document_test_util.h"

namespace meshwire {
namespace {

using core::FeaturePath;
using core::VertexId;
using core::WrapMethod;

class DocumentEdits : public ::testing::Test {
 protected:
  void SetUp() override {
    molar_ = test::generatedMolar();
    test::openInDocument(document_, molar_);
    const int n = molar_.mesh.vertexCount();
    seeds_ = {n / 6, n / 3, n / 2, (2 * n) / 3};
  }

  // Core's answer: a fresh editor loaded with `before`, then `edit` applied to it, then on a
  // finished feature the second pass (auto) on the segments the edit routed again (not for a
  // drag's moves: the release re-traces).
  template <class Edit>
  FeaturePath coreAnswer(const FeaturePath& before, Edit edit, bool secondPass = true) {
    core::LivePath editor(molar_.mesh, document_.fields().weight);
    editor.load(before);
    EXPECT_TRUE(edit(editor));
    if (!secondPass || !editor.feature().finished) return editor.feature();
    return core::retraceFeature(
        molar_.mesh, editor.feature(), {},
        before.finished ? before.segments : std::vector<std::vector<VertexId>>{});
  }

  // The edit's result equals core's, undo gives `before` back and redo the result again.
  void expectUndoRedo(const FeaturePath& before, const FeaturePath& after, int index = 0) {
    ASSERT_TRUE(document_.undo());
    EXPECT_EQ(document_.features()[static_cast<size_t>(index)].core(), before);
    ASSERT_TRUE(document_.redo());
    EXPECT_EQ(document_.features()[static_cast<size_t>(index)].core(), after);
  }

  FeaturePath traced(bool closed = false) {
    EXPECT_TRUE(test::traceInDocument(document_, WrapMethod::Livewire, false, closed, seeds_))
        << document_.lastError();
    return document_.features().back().core();
  }

  core::LoadedMesh molar_;
  ui::Document document_;
  std::vector<VertexId> seeds_;
};

// The closest-point hierarchy (half a second at 603k vertices) is built for smoothing only:
// a refined feature without smoothing, the default, does not wait for it.
TEST_F(DocumentEdits, CurvesBuildTheSurfaceHierarchyOnlyToSmooth) {
  traced();
  ASSERT_NE(document_.featureCurve(0), nullptr);
  ASSERT_TRUE(document_.featureCurve(0)->refined.has_value());
  EXPECT_FALSE(document_.session().surfaceBuilt());
  ui::ToolSettings tools = document_.toolSettings();
  tools.smoothing = core::SmoothMode::BSpline;
  document_.setToolSettings(tools);
  ASSERT_TRUE(document_.smoothedCurve(0).has_value());
  EXPECT_TRUE(document_.session().surfaceBuilt());
}

TEST_F(DocumentEdits, CloseWithTwoSeedsIsCoresLoop) {
  ASSERT_TRUE(
      test::traceInDocument(document_, WrapMethod::Livewire, false, true, {seeds_[0], seeds_[2]}));
  core::LivePath editor(molar_.mesh, document_.fields().weight);
  editor.start(seeds_[0]);
  editor.hover(seeds_[2]);
  ASSERT_TRUE(editor.commit());
  ASSERT_TRUE(editor.closeLoop());
  const ui::Feature loop = document_.features().back();  // a copy: undo replaces the list
  // Closing finishes the feature: the whole loop gets the second pass, as trace gives it.
  EXPECT_EQ(loop.segments, core::retraceFeature(molar_.mesh, editor.feature()).segments);
  EXPECT_TRUE(loop.closed);
  EXPECT_TRUE(loop.repeatedVertices().empty());
  // Undo reopens the loop (the state before C), redo closes it again.
  ASSERT_TRUE(document_.undo());
  EXPECT_FALSE(document_.features().back().closed);
  ASSERT_TRUE(document_.redo());
  EXPECT_EQ(document_.features().back().core(), loop.core());
}

TEST_F(DocumentEdits, MoveSeed) {
  const FeaturePath before = traced();
  const VertexId target = before.segments[1][before.segments[1].size() / 2] + 1;
  const FeaturePath expected =
      coreAnswer(before, [&](core::LivePath& e) { return e.moveSeed(2, target); });
  ASSERT_TRUE(document_.moveSeed(0, 2, target)) << document_.lastError();
  EXPECT_EQ(document_.features()[0].core(), expected);
  EXPECT_EQ(document_.features()[0].seeds[2].vertex, target);
  expectUndoRedo(before, expected);
}

TEST_F(DocumentEdits, DragIsMovesWithOneUndoStep) {
  const FeaturePath before = traced();
  const VertexId a = seeds_[1] + 2, b = seeds_[1] + 5;
  ASSERT_TRUE(document_.beginSeedDrag(0, 1));
  ASSERT_TRUE(document_.dragSeedTo(a));
  // Each move re-routes at once (core's drag routes): the feature already follows the mouse.
  EXPECT_EQ(document_.features()[0].core(),
            coreAnswer(
                before, [&](core::LivePath& e) { return e.dragSeed(1, a); }, false));
  ASSERT_TRUE(document_.dragSeedTo(b));
  document_.endSeedDrag();
  // The release routes exactly as a move there would.
  const FeaturePath expected =
      coreAnswer(before, [&](core::LivePath& e) { return e.moveSeed(1, b); });
  EXPECT_EQ(document_.features()[0].core(), expected);
  expectUndoRedo(before, expected);
}

TEST_F(DocumentEdits, InsertSeed) {
  const FeaturePath before = traced();
  const VertexId onPath = before.segments[0][before.segments[0].size() / 2];
  const FeaturePath expected =
      coreAnswer(before, [&](core::LivePath& e) { return e.insertSeed(onPath).has_value(); });
  const auto at = document_.insertSeed(0, onPath);
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, 1);
  EXPECT_EQ(document_.features()[0].core(), expected);
  EXPECT_EQ(document_.features()[0].path(), before.path());  // a split, not a re-route
  expectUndoRedo(before, expected);
}

TEST_F(DocumentEdits, DeleteSeed) {
  const FeaturePath before = traced(true);
  const FeaturePath expected =
      coreAnswer(before, [&](core::LivePath& e) { return e.deleteSeed(1); });
  ASSERT_TRUE(document_.deleteSeed(0, 1)) << document_.lastError();
  EXPECT_EQ(document_.features()[0].core(), expected);
  EXPECT_EQ(document_.features()[0].seeds.size(), before.seeds.size() - 1);
  expectUndoRedo(before, expected);
}

TEST_F(DocumentEdits, RerouteOnNewWeights) {
  const FeaturePath before = traced();
  // A length-only field: the same seeds route differently.
  core::FieldOptions options = document_.fieldOptions();
  options.cost.mode = core::CostMode::Length;
  document_.setFieldOptions(options);
  document_.updateFields();
  document_.fieldsUpdated();
  EXPECT_EQ(document_.features()[0].core(), before);  // kept until asked
  const FeaturePath expected = coreAnswer(before, [](core::LivePath& e) { return e.reroute(); });
  EXPECT_NE(expected.segments, before.segments);
  ASSERT_TRUE(document_.rerouteFeature(0)) << document_.lastError();
  EXPECT_EQ(document_.features()[0].core(), expected);
  // Tracing the same seeds afresh on the new weights gives the same feature.
  core::LivePath fresh(molar_.mesh, document_.fields().weight);
  fresh.start(seeds_[0]);
  for (size_t i = 1; i < seeds_.size(); ++i) {
    ASSERT_TRUE(fresh.hover(seeds_[i]));
    ASSERT_TRUE(fresh.commit());
  }
  fresh.finish();
  EXPECT_EQ(fresh.feature().segments, expected.segments);
  expectUndoRedo(before, expected);
}

TEST_F(DocumentEdits, RerouteAllIsOneUndoStep) {
  const FeaturePath first = traced();
  std::reverse(seeds_.begin(), seeds_.end());
  const FeaturePath second = traced();
  core::FieldOptions options = document_.fieldOptions();
  options.cost.mode = core::CostMode::Length;
  document_.setFieldOptions(options);
  document_.updateFields();
  document_.fieldsUpdated();
  ASSERT_TRUE(document_.rerouteAll()) << document_.lastError();
  EXPECT_EQ(document_.features()[0].core(),
            coreAnswer(first, [](core::LivePath& e) { return e.reroute(); }));
  EXPECT_EQ(document_.features()[1].core(),
            coreAnswer(second, [](core::LivePath& e) { return e.reroute(); }));
  ASSERT_TRUE(document_.undo());
  EXPECT_EQ(document_.features()[0].core(), first);
  EXPECT_EQ(document_.features()[1].core(), second);
}

TEST_F(DocumentEdits, UndoLastSeedAndCancel) {
  for (VertexId v : {seeds_[0], seeds_[1], seeds_[2]}) {
    document_.hover(v);
    ASSERT_TRUE(document_.placeSeed());
  }
  const FeaturePath three = document_.features()[0].core();
  ASSERT_TRUE(document_.undoLastSeed());
  const FeaturePath expected =
      coreAnswer(three, [](core::LivePath& e) { return e.undoLastSeed(); });
  EXPECT_EQ(document_.features()[0].core(), expected);
  ASSERT_TRUE(document_.undo());
  EXPECT_EQ(document_.features()[0].core(), three);
  document_.cancelFeature();
  EXPECT_TRUE(document_.features().empty());
  ASSERT_TRUE(document_.undo());
  EXPECT_EQ(document_.features()[0].core(), three);
}

}  // namespace
}  // namespace meshwire

namespace meshwire {
namespace {

TEST_F(DocumentEdits, MeasurementsAlongAFeatureAndTheirCsv) {
  const core::FeaturePath feature = traced();
  const auto m = document_.measureFeature(0);
  ASSERT_TRUE(m);
  const std::vector<VertexId> path = feature.path();
  ASSERT_EQ(m->points.size(), path.size());
  EXPECT_NEAR(m->arc.back(), document_.featureLength(0), 1e-9);
  for (size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(m->bac[i], document_.fields().bac[static_cast<size_t>(path[i])]);
    EXPECT_EQ(m->meshVertex[i], molar_.toFileId(path[i]));
  }
  EXPECT_EQ(m->turning.front(), 0.0);  // an open curve's ends do not turn
  const std::string csv = ::testing::TempDir() + "/measurements.csv";
  document_.exportMeasurementCsv(csv);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("feature_id,kind,point,mesh_vertex_id,arc_length [model units]", 0), 0u);
  size_t rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, path.size());
}

}  // namespace
}  // namespace meshwire
