// Replays the fuzzers' seeds and every input that once broke them (tests/data/fuzz-regressions)
// through the same checks the libFuzzer targets run (issue 7), in the ordinary test build.
#define MESHWIRE_FUZZ_REPLAY
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_mesh_decoder.cpp"
#include "tests/fuzz/mesh_algorithms_fuzzer.cpp"
#include "tests/fuzz/off_reader_fuzzer.cpp"
#include "tests/support/test_meshes.h"

namespace meshwire::fuzz {
namespace {

std::vector<std::string> inputsOf(const std::string& target) {
  const char* data = std::getenv("MESHWIRE_TEST_DATA");
  std::vector<std::string> inputs;
  if (!data) return inputs;
  for (const char* dir : {"fuzz-seeds", "fuzz-regressions"}) {
    const std::filesystem::path folder = std::filesystem::path(data) / dir / target;
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      inputs.push_back(s.str());
    }
  }
  return inputs;
}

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
