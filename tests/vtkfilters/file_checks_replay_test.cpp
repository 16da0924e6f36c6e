// Replays the file-check fuzzer's seeds and every input that once broke it
// (tests/data/fuzz-regressions/file_checks) in the ordinary and sanitizer test builds (issue 7).
#define MESHWIRE_FUZZ_REPLAY
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/file_checks_fuzzer.cpp"

namespace meshwire::fuzz {
namespace {

TEST(FuzzReplay, FileChecks) {
  const char* data = std::getenv("MESHWIRE_TEST_DATA");
  ASSERT_NE(data, nullptr);
  int replayed = 0;
  for (const char* dir : {"fuzz-seeds", "fuzz-regressions"}) {
    const std::filesystem::path folder = std::filesystem::path(data) / dir / "file_checks";
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      SCOPED_TRACE(e.path().string());
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      const std::string bytes = s.str();
      // Traps on a broken invariant; UBSan (scripts/test's sanitizer build) aborts on UB.
      EXPECT_EQ(fuzzFileChecks(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 8) << "seven seeds and the list-length regression";
}

}  // namespace
}  // namespace meshwire::fuzz
