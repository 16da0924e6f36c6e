// The GUI's committed features on a noisy scan get the same second pass as `trace` (core/
// retrace): the stored segments are the re-traced ones, equal to the CLI's, and later edits
// (a seed inserted on the drawn path) work on them.
#include <gtest/gtest.h>

#include "core/mesh/loaded_mesh.h"
#include "core/retrace/profile_retrace.h"
#include "core/sample/scan_part_generator.h"
#include "tests/document/document_test_util.h"

namespace meshwire {
namespace {

using core::VertexId;
using core::WrapMethod;

class RetraceInDocument : public ::testing::Test {
 protected:
  void SetUp() override {
    part_ = core::generateScanPart({120, 1, 0.10});
    test::openInDocument(document_, core::makeLoadedMesh("scan-part.off", part_.sample.geometry));
  }
  const core::Mesh& mesh() const { return document_.session().mesh(); }
  std::vector<VertexId> seedsOf(size_t feature) const {
    return {part_.info[feature].seeds[0], part_.info[feature].seeds[1]};
  }

  core::ScanPart part_;
  ui::Document document_;
};

TEST_F(RetraceInDocument, CommittedFeatureIsTheCliRetrace) {
  ASSERT_EQ(core::retraceScope(mesh(), core::RetraceMode::Auto), core::RetraceScope::EveryRun);
  const std::vector<VertexId> seeds = seedsOf(0);  // the convex ridge along an S-curve
  ASSERT_TRUE(test::traceInDocument(document_, WrapMethod::Scissors, false, false, seeds))
      << document_.lastError();
  const core::FeaturePath stored = document_.features().back().core();
  const core::TracedFeature cli =
      test::traceAsCli(mesh(), WrapMethod::Scissors, false, false, seeds);
  ASSERT_TRUE(cli.trace.found);
  EXPECT_EQ(stored.segments, cli.trace.feature.segments);
  // And it is the second pass, not the first path: off gives another route.
  core::TraceOptions plain;
  plain.method = WrapMethod::Scissors;
  plain.seeds = seeds;
  const core::TraceResult first = core::traceFeature(mesh(), document_.fields(), plain);
  EXPECT_NE(stored.segments, first.feature.segments);
  EXPECT_EQ(stored.segments.front(), core::retraceSegment(mesh(), first.vertexPath));

  // A seed inserted on a vertex of the drawn (re-traced) path splits it there.
  const std::vector<VertexId>& drawn = stored.segments.front();
  VertexId onPath = -1;
  for (size_t i = drawn.size() / 2; i < drawn.size() && onPath < 0; ++i)
    if (std::find(first.vertexPath.begin(), first.vertexPath.end(), drawn[i]) ==
        first.vertexPath.end())
      onPath = drawn[i];
  ASSERT_GE(onPath, 0) << "the re-traced path shares every vertex with the first";
  const auto at = document_.insertSeed(0, onPath);
  ASSERT_TRUE(at) << document_.lastError();
  EXPECT_EQ(document_.features()[0].path(), stored.path());  // a split, not a re-route
}

}  // namespace
}  // namespace meshwire
