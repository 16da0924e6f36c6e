// Replays the PLY and STL fuzzers' seeds and every input that once broke them
// (tests/data/fuzz-regressions/{ply,stl}_reader) through the fuzz targets' own checks.
#define MESHWIRE_FUZZ_REPLAY
#include <gtest/gtest.h>


#include "tests/fuzz/ply_reader_fuzzer.cpp"
#include "tests/fuzz/stl_reader_fuzzer.cpp"
#include "tests/support/fuzz_inputs.h"

namespace meshwire::fuzz {
namespace {

int replay(const std::string& target, int (*fuzz)(const uint8_t*, size_t)) {
  int replayed = 0;
  for (const std::string& bytes : test::fuzzInputs(target)) {
    // Traps on a broken promise; UBSan (the sanitizer build) aborts on undefined behaviour.
    EXPECT_EQ(fuzz(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
    ++replayed;
  }
  return replayed;
}

TEST(FuzzReplay, PlyReader) { EXPECT_GE(replay("ply_reader", fuzzPlyReader), 3); }
TEST(FuzzReplay, StlReader) { EXPECT_GE(replay("stl_reader", fuzzStlReader), 3); }

}  // namespace
}  // namespace meshwire::fuzz
