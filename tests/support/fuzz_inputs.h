// The saved inputs of one fuzz target, for the replay tests: its seeds and every input that
// once broke it (tests/data/fuzz-seeds/TARGET, tests/data/fuzz-regressions/TARGET).
#pragma once

#include <string>
#include <vector>

namespace meshwire::test {

// The files' bytes, seeds first; empty when MESHWIRE_TEST_DATA is not set (outside ctest).
std::vector<std::string> fuzzInputs(const std::string& target);

}  // namespace meshwire::test
