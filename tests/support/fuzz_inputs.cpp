// fuzzInputs: reads a fuzz target's seed and regression folders.
#include "tests/support/fuzz_inputs.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace meshwire::test {

std::vector<std::string> fuzzInputs(const std::string& target) {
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

}  // namespace meshwire::test
