// Runs meshwire-cli as a child process (fork + exec) and captures its stdout, stderr, exit
// code and peak resident memory, for the CLI contract tests.
#pragma once

#include <string>
#include <vector>

namespace meshwire::test {

struct CliRun {
  int code = -1;         // exit status, or 128 + signal when killed
  std::string out, err;  // stdout, stderr
  long peakRssKb = 0;    // the child's maximum resident set size
};

// Runs meshwire-cli (the launcher users run) with these arguments.
CliRun runCli(const std::vector<std::string>& args);
// Runs any executable (argv[0] = its path) the same way.
CliRun runExecutable(const std::string& executable, const std::vector<std::string>& args);

// A fresh scratch directory for one test (under the build tree's temp dir).
std::string cliScratch(const std::string& name);
std::string writeBytes(const std::string& path, const std::string& bytes);
std::string readBytes(const std::string& path);

}  // namespace meshwire::test
