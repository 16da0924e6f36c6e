// Replays the fuzzers' seeds and every input that once broke them (tests/data/fuzz-regressions)
// through the same checks the libFuzzer targets run, in the ordinary test build.
#define MESHWIRE_FUZZ_REPLAY
#include <gtest/gtest.h>

#include "tests/fuzz/fuzz_mesh_decoder.cpp"
#include "tests/fuzz/mesh_algorithms_fuzzer.cpp"
#include "tests/fuzz/off_reader_fuzzer.cpp"
#include "tests/support/fuzz_inputs.h"
#include "tests/support/test_meshes.h"

namespace meshwire::fuzz {
namespace {

std::vector<std::string> inputsOf(const std::string& target) { return test::fuzzInputs(target); }

TEST(FuzzReplay, MeshAlgorithms) {
  const auto inputs = inputsOf("mesh_algorithms");
  ASSERT_GE(inputs.size(), 4u) << "seeds and the closed-loop regression";
  // Traps (not exceptions) on a broken invariant, so a regression fails this test loudly.
  for (const std::string& s : inputs)
    EXPECT_EQ(fuzzMeshAlgorithms(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0);
}

TEST(FuzzReplay, OffReader) {
  const auto inputs = inputsOf("off_reader");
  ASSERT_GE(inputs.size(), 4u);
  for (const std::string& s : inputs)
    EXPECT_EQ(fuzzOffReader(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0);
}

// The regression itself: a closed loop whose seeds are one vertex has nothing to close.
TEST(FuzzReplay, ClosedLoopOverOneVertexIsNotANoPathAcrossComponents) {
  const core::Mesh mesh(meshwire::test::icosphere(1.0, 1));
  core::MeshFields fields(mesh);
  core::TraceOptions options;
  options.seeds = {3, 3};
  options.closed = true;
  const core::TraceResult r = core::traceFeature(mesh, fields.update(), options);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.reason, core::NoPathReason::TooFewSeeds);
}

}  // namespace
}  // namespace meshwire::fuzz
