// Replays the PLY and STL fuzzers' seeds and every input that once broke them
// (tests/data/fuzz-regressions/{ply,stl}_reader) through the fuzz targets' own checks.
#define MESHWIRE_FUZZ_REPLAY
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/ply_reader_fuzzer.cpp"
#include "tests/fuzz/stl_reader_fuzzer.cpp"

namespace meshwire::fuzz {
namespace {

int replay(const std::string& target, int (*fuzz)(const uint8_t*, size_t)) {
  const char* data = std::getenv("MESHWIRE_TEST_DATA");
  if (!data) return 0;
  int replayed = 0;
  for (const char* dir : {"fuzz-seeds", "fuzz-regressions"}) {
    const std::filesystem::path folder = std::filesystem::path(data) / dir / target;
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      SCOPED_TRACE(e.path().string());
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      const std::string bytes = s.str();
      // Traps on a broken promise; UBSan (the sanitizer build) aborts on undefined behaviour.
      EXPECT_EQ(fuzz(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
      ++replayed;
    }
  }
  return replayed;
}

TEST(FuzzReplay, PlyReader) { EXPECT_GE(replay("ply_reader", fuzzPlyReader), 3); }
TEST(FuzzReplay, StlReader) { EXPECT_GE(replay("stl_reader", fuzzStlReader), 3); }

}  // namespace
}  // namespace meshwire::fuzz
