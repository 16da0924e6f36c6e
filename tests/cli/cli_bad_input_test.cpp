// Bad input through the CLI: for every format, each malformed file is generated here
// and must give exit code 3, nothing on stdout, and a stderr message naming the file and the
// line or element (or, for whole-file problems, what is wrong with the file).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "tests/cli/bad_mesh_cases.h"
#include "tests/cli/cli_runner.h"

namespace meshwire::test {
namespace {

void expectRejected(const CliRun& run, const std::string& path,
                    const std::vector<std::string>& expected) {
  EXPECT_EQ(run.code, 3) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find(path), std::string::npos) << "message does not name the file: " << run.err;
  for (const std::string& e : expected)
    EXPECT_NE(run.err.find(e), std::string::npos) << "missing '" << e << "' in: " << run.err;
  // One message, not a VTK dump.
  EXPECT_LE(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(CliBadInput, EveryFormatEveryCaseExitsThreeNamingFileAndElement) {
  const std::string dir = cliScratch("bad");
  // MESHWIRE_ROBUSTNESS_TABLE=FILE writes the answers as markdown rows (docs/robustness.md).
  std::ofstream table;
  if (const char* file = std::getenv("MESHWIRE_ROBUSTNESS_TABLE")) table.open(file);
  for (const BadCase& c : badMeshCases()) {
    SCOPED_TRACE(c.name);
    const std::string path = writeBytes(dir + "/" + c.name, c.content);
    const CliRun run = runCli({"info", path});
    expectRejected(run, path, c.expected);
    if (table) {
      std::string message = run.err.substr(0, run.err.find('\n'));
      if (const size_t at = message.find(path); at != std::string::npos)
        message.replace(at, path.size(), c.name);
      table << "| `" << c.name << "` | " << run.code << " | `" << message << "` |\n";
    }
    // A claimed count is never allocated: the whole run stays small (ASan builds included).
    EXPECT_LT(run.peakRssKb, 400 * 1024) << "peak RSS " << run.peakRssKb << " kB";
  }
}

TEST(CliBadInput, EveryCommandRejectsABadMeshTheSameWay) {
  const std::string path = writeBytes(cliScratch("commands") + "/range.off",
                                      "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 3\n");
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"info", path},
                                             {"fields", path},
                                             {"snap", path, "--vertex", "0"},
                                             {"trace", path, "--seeds", "0,1"}}) {
    SCOPED_TRACE(args[0]);
    expectRejected(runCli(args), path, {"face 0", "vertex 3"});
  }
}

TEST(CliBadInput, FileSystemProblemsForEveryFormat) {
  const std::string dir = cliScratch("fs");
  const std::string plain = writeBytes(dir + "/plain.txt", "x");
  for (const std::string ext : {".off", ".obj", ".ply", ".stl", ".vtp", ".vtk"}) {
    SCOPED_TRACE(ext);
    const std::string directory = dir + "/adir" + ext;
    std::filesystem::create_directories(directory);
    expectRejected(runCli({"info", directory}), directory, {"is a directory"});
    const std::string missing = dir + "/missing" + ext;
    expectRejected(runCli({"info", missing}), missing, {"no such file"});
    // Root ignores permission bits; a path through a regular file fails for everyone.
    const std::string through = plain + "/mesh" + ext;
    expectRejected(runCli({"info", through}), through, {"cannot be opened", "Not a directory"});
    const std::string dangling = dir + "/dangling" + ext;
    std::filesystem::create_symlink(dir + "/nowhere", dangling);
    expectRejected(runCli({"info", dangling}), dangling, {"no such file"});
    // A FIFO would block a reader forever; it is refused before opening.
    const std::string fifo = dir + "/fifo" + ext;
    ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
    expectRejected(runCli({"info", fifo}), fifo, {"not a regular file"});
  }
}

}  // namespace
}  // namespace meshwire::test
