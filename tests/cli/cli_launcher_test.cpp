// meshwire-cli is a VTK-free launcher that serves `info` on OFF, OBJ, PLY and STL itself and
// execs meshwire-cli-full for the rest: its answers (stdout, stderr, exit code) must be the full
// binary's for good files, bad files, file-system problems and usage errors alike.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/bad_mesh_cases.h"
#include "tests/cli/cli_runner.h"
#include "tests/support/test_meshes.h"

namespace meshwire::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs the same arguments through both executables; they must agree byte for byte.
CliRun expectSameAnswer(const std::vector<std::string>& args) {
  const CliRun launcher = runCli(args);
  const CliRun full = runExecutable(MESHWIRE_CLI_FULL_PATH, args);
  EXPECT_EQ(launcher.code, full.code);
  EXPECT_EQ(launcher.out, full.out);
  EXPECT_EQ(launcher.err, full.err);
  return launcher;
}

std::string text(const core::MeshGeometry& g, const std::string& format) {
  std::ostringstream s;
  s.precision(17);
  if (format == "obj") {
    for (const auto& p : g.points) s << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const auto& t : g.triangles)
      s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  } else if (format == "ply") {
    s << "ply\nformat ascii 1.0\nelement vertex " << g.points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
      << g.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : g.points) s << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const auto& t : g.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  } else {  // ASCII STL: every facet lists its own corners, which the reader welds
    s << "solid t\n";
    for (const auto& t : g.triangles) {
      s << "facet normal 0 0 0\nouter loop\n";
      for (int k = 0; k < 3; ++k) {
        const auto& p = g.points[t[k]];
        s << "vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      }
      s << "endloop\nendfacet\n";
    }
    s << "endsolid t\n";
  }
  return s.str();
}

template <typename T>
void put(std::string& s, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  s.append(bytes, sizeof(T));
}

std::string binaryStl(const core::MeshGeometry& g) {
  std::string s(80, ' ');
  put(s, static_cast<uint32_t>(g.triangles.size()));
  for (const auto& t : g.triangles) {
    for (int k = 0; k < 3; ++k) put(s, 0.0f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) put(s, static_cast<float>(g.points[t[k]][c]));
    put(s, uint16_t{0});
  }
  return s;
}

class CliLauncher : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cliScratch("launcher");
    const core::MeshGeometry sphere = icosphere(1.0, 2), plane = grid(5, 3, true);
    const core::MeshGeometry box = cube(2.0, 3);
    write("sphere.obj", text(sphere, "obj"));
    write("plane.ply", text(plane, "ply"));
    write("box.stl", text(box, "stl"));
    write("sphere.stl", binaryStl(sphere));
    write("plane.OBJ", text(plane, "obj"));  // extensions are matched in any case
    // An isolated vertex and two components, as the contract test counts them by hand.
    write("two_parts.off",
          "OFF\n8 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n9 9 9\n"
          "3 0 1 2\n3 0 2 3\n3 4 5 6\n");
    write("quad.vtk",
          "# vtk DataFile Version 3.0\nq\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
          "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 1 5\n4 0 1 2 3\n");
    // The molar through VTK's own writers (the bench's generator): binary PLY, binary STL, VTP.
    const std::string molar = dir_ + "/molar.off";
    ASSERT_EQ(runCli({"sample", "molar", "-o", molar, "--resolution", "24"}).code, 0);
    for (const char* ext : {"ply", "stl", "vtp"})
      ASSERT_EQ(
          runCli({"bench", molar, "--subdivide", "0", "--write", dir_ + "/molar." + ext}).code, 0);
  }
  static void write(const std::string& name, const std::string& bytes) {
    writeBytes(dir_ + "/" + name, bytes);
  }
  static std::string dir_;
};
std::string CliLauncher::dir_;

TEST_F(CliLauncher, InfoIsTheFullBinarysOnEveryFormat) {
  // Vertex counts after merging, known from the generators: the icosphere's 162, the 6 x 4
  // grid's 24, the cube's 6 n^2 + 2 = 56 (n = 3) once the STL reader welds facet corners.
  const std::vector<std::pair<std::string, int>> meshes = {
      {"two_parts.off", 8}, {"molar.off", 0}, {"sphere.obj", 162}, {"plane.OBJ", 24},
      {"plane.ply", 24},    {"molar.ply", 0}, {"box.stl", 56},     {"sphere.stl", 162},
      {"molar.stl", 0},     {"molar.vtp", 0}, {"quad.vtk", 4}};
  int molarVertices = 0;
  for (const auto& [name, vertices] : meshes) {
    SCOPED_TRACE(name);
    const CliRun run = expectSameAnswer({"info", dir_ + "/" + name});
    ASSERT_EQ(run.code, 0) << run.err;
    const json j = json::parse(run.out);
    if (vertices > 0) {
      EXPECT_EQ(j.at("vertices"), vertices);
    } else {  // the molar: the same mesh in four formats
      if (molarVertices == 0) molarVertices = j.at("vertices").get<int>();
      EXPECT_EQ(j.at("vertices"), molarVertices);
      EXPECT_GT(molarVertices, 500);
    }
  }
}

// One test per extension (they run in parallel): the native ones are what the launcher
// serves itself, .vtp and .vtk what it hands over.
class CliLauncherBadFiles : public testing::TestWithParam<std::string> {};

TEST_P(CliLauncherBadFiles, GiveTheFullBinarysExitCodeAndMessage) {
  const std::string dir = cliScratch("launcher-bad");
  int cases = 0;
  for (const BadCase& c : badMeshCases()) {
    if (fs::path(c.name).extension() != GetParam()) continue;
    SCOPED_TRACE(c.name);
    const std::string path = writeBytes(dir + "/" + c.name, c.content);
    const CliRun run = expectSameAnswer({"info", path});
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.err.find(path), std::string::npos) << run.err;
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, CliLauncherBadFiles,
                         testing::Values(".off", ".obj", ".ply", ".stl", ".vtp", ".vtk"),
                         [](const auto& info) { return info.param.substr(1); });

TEST_F(CliLauncher, FileSystemProblemsAsTheFullBinary) {
  const std::string dir = cliScratch("launcher-fs");
  const std::string plain = writeBytes(dir + "/plain.txt", "x");
  for (const std::string ext : {".off", ".obj", ".ply", ".stl", ".vtp"}) {
    SCOPED_TRACE(ext);
    fs::create_directories(dir + "/adir" + ext);
    fs::create_symlink(dir + "/nowhere", dir + "/dangling" + ext);
    ASSERT_EQ(mkfifo((dir + "/fifo" + ext).c_str(), 0644), 0);
    for (const std::string& path :
         {dir + "/adir" + ext, dir + "/missing" + ext, plain + "/mesh" + ext,
          dir + "/dangling" + ext, dir + "/fifo" + ext}) {
      SCOPED_TRACE(path);
      EXPECT_EQ(expectSameAnswer({"info", path}).code, 3);
    }
  }
}

TEST_F(CliLauncher, UsageHelpAndVersionAsTheFullBinary) {
  const std::string mesh = dir_ + "/two_parts.off";
  const std::vector<std::pair<std::vector<std::string>, int>> cases = {
      {{}, 2},
      {{"info"}, 2},
      {{"info", mesh, mesh}, 2},
      {{"info", mesh, "--no-such-option"}, 2},
      {{"info", "--help"}, 0},
      {{"--help"}, 0},
      {{"--version"}, 0},
      {{"--version", "info", mesh}, 0},
      {{"info", mesh, "--version"}, 2},
      {{"frobnicate", mesh}, 2},
      {{"info", "--", mesh}, 0},
      {{"fields", mesh, "--curvature", "wiggly"}, 2},
  };
  for (const auto& [args, code] : cases) {
    SCOPED_TRACE(testing::PrintToString(args));
    EXPECT_EQ(expectSameAnswer(args).code, code);
  }
  // --help lists every command, not only the launcher's one.
  const std::string help = runCli({"--help"}).out;
  for (const char* command : {"info", "fields", "trace", "bench", "compare"})
    EXPECT_NE(help.find(command), std::string::npos) << command << " missing from:\n" << help;
}

// Copies an executable (a symlink would resolve back to the build tree in /proc/self/exe).
void copyExecutable(const std::string& from, const std::string& to) {
  fs::create_directories(fs::path(to).parent_path());
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

TEST_F(CliLauncher, AloneItServesNativeInfoAndNamesTheMissingFullBinary) {
  const std::string alone = cliScratch("launcher-alone") + "/bin/meshwire-cli";
  copyExecutable(MESHWIRE_CLI_PATH, alone);
  const CliRun served = runExecutable(alone, {"info", dir_ + "/molar.ply"});
  EXPECT_EQ(served.code, 0) << served.err;
  EXPECT_EQ(served.out, runCli({"info", dir_ + "/molar.ply"}).out);
  EXPECT_EQ(runExecutable(alone, {"--version"}).out, runCli({"--version"}).out);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"info", dir_ + "/molar.vtp"}, {"--help"}, {"info"}}) {
    SCOPED_TRACE(testing::PrintToString(args));
    const CliRun run = runExecutable(alone, args);
    EXPECT_EQ(run.code, 1);
    EXPECT_EQ(run.out, "");
    EXPECT_NE(run.err.find("cannot find meshwire-cli-full"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(fs::path(alone).parent_path().string() + "/meshwire-cli-full"),
              std::string::npos)
        << run.err;
  }
}

TEST_F(CliLauncher, InstalledLayoutFindsEachOther) {
  // bin/meshwire-cli and lib/meshwire/meshwire-cli-full, as the package installs them.
  const std::string root = cliScratch("launcher-installed");
  copyExecutable(MESHWIRE_CLI_PATH, root + "/bin/meshwire-cli");
  copyExecutable(MESHWIRE_CLI_FULL_PATH, root + "/lib/meshwire/meshwire-cli-full");
  const CliRun vtp = runExecutable(root + "/bin/meshwire-cli", {"info", dir_ + "/molar.vtp"});
  EXPECT_EQ(vtp.code, 0) << vtp.err;
  EXPECT_EQ(vtp.out, runCli({"info", dir_ + "/molar.vtp"}).out);
  // The full binary's bench times the launcher users run, found from lib/meshwire/.
  const CliRun bench = runExecutable(root + "/lib/meshwire/meshwire-cli-full",
                                     {"bench", dir_ + "/molar.vtp", "--load-only", "--load-files",
                                      dir_ + "/molar.ply", "--repeat", "1"});
  EXPECT_EQ(bench.code, 0) << bench.err;
  EXPECT_GT(json::parse(bench.out).at("load_formats").at(0).at("info_process_ms"), 0.0);
  // Without the launcher, the bench says so rather than timing something else.
  fs::remove(root + "/bin/meshwire-cli");
  const CliRun orphan = runExecutable(root + "/lib/meshwire/meshwire-cli-full",
                                      {"bench", dir_ + "/molar.vtp", "--load-only", "--load-files",
                                       dir_ + "/molar.ply", "--repeat", "1"});
  EXPECT_EQ(orphan.code, 1);
  EXPECT_NE(orphan.err.find("cannot find meshwire-cli"), std::string::npos) << orphan.err;
  EXPECT_NE(orphan.err.find(root + "/bin/meshwire-cli"), std::string::npos) << orphan.err;
}

}  // namespace
}  // namespace meshwire::test
