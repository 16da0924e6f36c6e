// Replays the file-check fuzzer's seeds and every input that once broke it
// (tests/data/fuzz-regressions/file_checks) in the ordinary and sanitizer test builds.
#define MESHWIRE_FUZZ_REPLAY
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/fuzz/file_checks_fuzzer.cpp"
#include "tests/support/fuzz_inputs.h"

namespace meshwire::fuzz {
namespace {

TEST(FuzzReplay, FileChecks) {
  ASSERT_NE(std::getenv("MESHWIRE_TEST_DATA"), nullptr);
  int replayed = 0;
  for (const std::string& bytes : test::fuzzInputs("file_checks")) {
    // Traps on a broken invariant; UBSan (scripts/test's sanitizer build) aborts on UB.
    EXPECT_EQ(fuzzFileChecks(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
    ++replayed;
  }
  EXPECT_GE(replayed, 8) << "seven seeds and the list-length regression";
}

}  // namespace
}  // namespace meshwire::fuzz
