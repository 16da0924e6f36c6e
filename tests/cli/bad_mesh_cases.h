// The malformed mesh files of the robustness table (docs/robustness.md), one or more per
// format and failure, with what the message must name: shared by the tests that run them.
#pragma once

#include <string>
#include <vector>

namespace meshwire::test {

struct BadCase {
  std::string name;  // file name; the extension picks the reader
  std::string content;
  std::vector<std::string> expected;  // substrings of the message besides the path
};

// Every case, in the order of docs/robustness.md's table.
std::vector<BadCase> badMeshCases();

}  // namespace meshwire::test
