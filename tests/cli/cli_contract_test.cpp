// The meshwire-cli contract of ARCHITECTURE.md: exactly one JSON object with
// "schema": 1 on stdout on success, the documented fields, and exit codes 2 (usage), 4 (no
// path) and 5 (output not writable, existing files intact) with nothing on stdout.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace meshwire::test {
namespace {

using nlohmann::json;

// A unit square (2 triangles), a separate right triangle at x = 5 and one isolated vertex.
const char* kTwoParts =
    "OFF\n8 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n9 9 9\n"
    "3 0 1 2\n3 0 2 3\n3 4 5 6\n";

json parseSuccess(const CliRun& run) {
  EXPECT_EQ(run.code, 0) << run.err;
  // One object, one line, nothing else.
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  json j = json::parse(run.out);
  EXPECT_TRUE(j.is_object());
  EXPECT_EQ(j.value("schema", 0), 1);
  return j;
}

void expectFailure(const CliRun& run, int code, const std::string& message) {
  EXPECT_EQ(run.code, code) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
}

class CliContract : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cliScratch("contract");
    twoParts_ = writeBytes(dir_ + "/two_parts.off", kTwoParts);
    block_ = dir_ + "/block.off";
    const json sample =
        parseSuccess(runCli({"sample", "crease-block", "-o", block_, "--resolution", "8"}));
    blockVertices_ = sample.at("vertices").get<int>();
  }
  static std::string dir_, twoParts_, block_;
  static int blockVertices_;
};
std::string CliContract::dir_, CliContract::twoParts_, CliContract::block_;
int CliContract::blockVertices_ = 0;

TEST_F(CliContract, InfoCountsTopologyByHand) {
  const json j = parseSuccess(runCli({"info", twoParts_}));
  EXPECT_EQ(j.at("vertices"), 8);
  EXPECT_EQ(j.at("triangles"), 3);
  EXPECT_EQ(j.at("edges"), 8);           // square 5 + triangle 3
  EXPECT_EQ(j.at("boundary_edges"), 7);  // all but the square's diagonal
  EXPECT_EQ(j.at("non_manifold_edges"), 0);
  EXPECT_EQ(j.at("components"), 2);
  EXPECT_EQ(j.at("isolated_vertices"), 1);
  EXPECT_NEAR(j.at("mean_edge_length").get<double>(), (6 + 2 * std::sqrt(2.0)) / 8, 1e-12);
  EXPECT_EQ(j.at("bbox"), json::parse("[0, 0, 0, 9, 9, 9]"));
}

TEST_F(CliContract, SampleWritesMeshAndGroundTruth) {
  const std::string out = dir_ + "/molar.off";
  const json j = parseSuccess(runCli({"sample", "molar", "-o", out, "--resolution", "12"}));
  EXPECT_GT(j.at("vertices").get<int>(), 0);
  EXPECT_GT(j.at("triangles").get<int>(), 0);
  const json info = parseSuccess(runCli({"info", out}));
  EXPECT_EQ(info.at("vertices"), j.at("vertices"));
  EXPECT_EQ(info.at("triangles"), j.at("triangles"));
  const json truth = json::parse(readBytes(out + ".json"));
  ASSERT_FALSE(truth.empty());
}

TEST_F(CliContract, ScanPartSampleIsColouredAndTracesWithTheColourTerm) {
  const std::string out = dir_ + "/scan.off";
  const json j = parseSuccess(runCli(
      {"sample", "scan-part", "-o", out, "--resolution", "60", "--noise", "0.05", "--seed", "2"}));
  EXPECT_EQ(j.at("vertices"), 61 * 49);  // 60 cells along x, 16 / (20 / 60) = 48 along y
  EXPECT_EQ(j.at("triangles"), 2 * 60 * 48);
  EXPECT_EQ(j.at("vertex_colors"), true);
  EXPECT_EQ(j.at("features").size(), 8u);
  EXPECT_EQ(readBytes(out).rfind("COFF\n", 0), 0u);
  const json info = parseSuccess(runCli({"info", out}));
  EXPECT_EQ(info.at("vertices"), j.at("vertices"));
  const json truth = json::parse(readBytes(out + ".json"));
  EXPECT_EQ(truth.at("features").size(), 8u);
  for (const std::string cost :
       {"default", "edge-bac", "robust", "scaled", "scaled-robust", "aniso"})
    parseSuccess(
        runCli({"trace", out, "--seeds", "0,2988", "--cost", cost, "--color-weight", "1"}));
  expectFailure(runCli({"trace", out, "--seeds", "0,2988", "--color-weight", "-1"}), 2,
                "--color-weight");
  // The second pass: every mode runs, `off` is the first path, a bad name is a usage error.
  for (const std::string mode : {"auto", "on", "off"})
    parseSuccess(
        runCli({"trace", out, "--seeds", "0,2988", "--method", "scissors", "--retrace", mode}));
  expectFailure(runCli({"trace", out, "--seeds", "0,2988", "--retrace", "sometimes"}), 2,
                "--retrace");
  expectFailure(runCli({"sample", "molar", "-o", dir_ + "/m.off", "--noise", "0.1"}), 2, "--noise");
  expectFailure(runCli({"sample", "scan-part", "-o", dir_ + "/s.off", "--noise", "2"}), 2, "noise");
}

TEST_F(CliContract, FieldsStatistics) {
  for (const std::string kind : {"normal", "circle", "circle-paper", "mean", "gauss"}) {
    SCOPED_TRACE(kind);
    const json j = parseSuccess(runCli({"fields", block_, "--curvature", kind}));
    EXPECT_EQ(j.at("vertices"), blockVertices_);
    for (const char* field : {"ac", "bac", "cost"})
      for (const char* stat : {"min", "max", "mean"})
        EXPECT_TRUE(std::isfinite(j.at(field).at(stat).get<double>())) << field << stat;
    EXPECT_GE(j.at("ac").at("min").get<double>(), 0.0);
    EXPECT_LE(j.at("ac").at("max").get<double>(), 1.0);
    EXPECT_LE(j.at("ac").at("min").get<double>(), j.at("ac").at("mean").get<double>());
    EXPECT_GE(j.at("cost").at("min").get<double>(), 0.0);
    EXPECT_GE(j.at("feature_vertices").get<int>(), 0);
    EXPECT_TRUE(j.at("timings_ms").is_object());
  }
}

TEST_F(CliContract, SnapTrajectory) {
  const json j = parseSuccess(runCli({"snap", block_, "--vertex", "5"}));
  EXPECT_EQ(j.at("start"), 5);
  const auto trajectory = j.at("trajectory").get<std::vector<int>>();
  ASSERT_FALSE(trajectory.empty());
  EXPECT_EQ(trajectory.front(), 5);
  EXPECT_EQ(trajectory.back(), j.at("end").get<int>());
  EXPECT_EQ(j.at("moves").get<int>(), static_cast<int>(trajectory.size()) - 1);
}

TEST_F(CliContract, TraceSingleSeveralAndLivelane) {
  const std::string a = "0", b = std::to_string(blockVertices_ - 1),
                    m = std::to_string(blockVertices_ / 2);
  const json single =
      parseSuccess(runCli({"trace", block_, "--seeds", a + "," + b, "--smooth", "bspline"}));
  const auto path = single.at("vertex_path").get<std::vector<int>>();
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), 0);
  EXPECT_EQ(path.back(), blockVertices_ - 1);
  EXPECT_GT(single.at("length").get<double>(), 0.0);
  EXPECT_EQ(single.at("seeds"), json::array({0, blockVertices_ - 1}));
  EXPECT_TRUE(single.at("auto_seeds").is_array());
  EXPECT_EQ(single.at("closed"), false);
  EXPECT_GT(single.at("smoothed_length").get<double>(), 0.0);
  EXPECT_TRUE(single.at("timings_ms").is_object());

  const json several = parseSuccess(runCli(
      {"trace", block_, "--seeds", a + "," + m, "--seeds", m + "," + b, "--method", "scissors"}));
  ASSERT_EQ(several.at("features").size(), 2u);
  for (const json& f : several.at("features")) {
    EXPECT_TRUE(f.contains("vertex_path") && f.contains("length") && f.contains("seeds") &&
                f.contains("auto_seeds") && f.contains("closed"));
  }
  EXPECT_EQ(several.at("features")[0].at("vertex_path")[0], 0);
  EXPECT_EQ(several.at("features")[1].at("vertex_path")[0], blockVertices_ / 2);

  const json lane = parseSuccess(
      runCli({"trace", block_, "--method", "livelane", "--cursor", a + "," + m + "," + b}));
  const auto lanePath = lane.at("vertex_path").get<std::vector<int>>();
  ASSERT_FALSE(lanePath.empty());
  EXPECT_EQ(lanePath.front(), 0);
  EXPECT_EQ(lanePath.back(), blockVertices_ - 1);
}

TEST_F(CliContract, UsageErrorsExitTwo) {
  const std::string big = std::to_string(blockVertices_);
  const std::vector<std::vector<std::string>> cases = {
      {"info"},                                     // missing MESH (CLI11)
      {"frobnicate", block_},                       // unknown command
      {"info", block_, "--no-such-option"},         // unknown option
      {"fields", block_, "--curvature", "wiggly"},  // bad value
      {"fields", block_, "--blur-rings", "0"},
      {"fields", block_, "--weights", "1,2"},  // CLI11: needs 3
      {"snap", block_},                        // --vertex required
      {"snap", block_, "--vertex", big},       // id out of range
      {"snap", block_, "--vertex", "-1"},
      {"trace", block_, "--seeds", "0"},         // one seed
      {"trace", block_, "--seeds", "0,x"},       // not an id
      {"trace", block_, "--seeds", "0," + big},  // out of range
      {"trace", block_, "--seeds", "0,1", "--method", "teleport"},
      {"trace", block_, "--cursor", "0,1"},             // --cursor is for livelane
      {"trace", block_},                                // no seeds
      {"trace", block_, "--seeds", "3,3", "--closed"},  // a loop of one vertex
      {"sample", "teapot", "-o", dir_ + "/t.off"},
  };
  for (const auto& args : cases) {
    SCOPED_TRACE(testing::PrintToString(args));
    const CliRun run = runCli(args);
    EXPECT_EQ(run.code, 2) << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_FALSE(run.err.empty());
  }
}

TEST_F(CliContract, NoPathAcrossComponentsExitsFour) {
  for (const std::string method : {"scissors", "livewire", "livelane"}) {
    SCOPED_TRACE(method);
    expectFailure(runCli({"trace", twoParts_, "--seeds", "0,4", "--method", method}), 4, "no path");
    expectFailure(runCli({"trace", twoParts_, "--seeds", "1,7", "--method", method}), 4, "no path");
  }
  // The same seeds within one component trace fine.
  parseSuccess(runCli({"trace", twoParts_, "--seeds", "0,2"}));
}

TEST_F(CliContract, UnwritableOutputExitsFiveAndKeepsFiles) {
  const std::string plain = writeBytes(dir_ + "/plain.txt", "keep me");
  const std::string directory = dir_ + "/outdir.vtp";
  std::filesystem::create_directories(directory);
  writeBytes(directory + "/inside", "also kept");
  const std::string seeds = "0," + std::to_string(blockVertices_ - 1);
  for (const std::string& target : {plain + "/out.vtp", directory}) {
    SCOPED_TRACE(target);
    expectFailure(runCli({"trace", block_, "--seeds", seeds, "-o", target}), 5, target);
    expectFailure(runCli({"fields", block_, "--mesh-out", target}), 5, target);
    expectFailure(runCli({"sample", "molar", "-o", target}), 5, target);
  }
  EXPECT_EQ(readBytes(plain), "keep me");
  EXPECT_TRUE(std::filesystem::is_directory(directory));
  EXPECT_EQ(readBytes(directory + "/inside"), "also kept");
  // Nothing half-written is left beside the targets.
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    entries += e.path().filename().string().find("tmp") != std::string::npos;
  EXPECT_EQ(entries, 0);
}

}  // namespace
}  // namespace meshwire::test

namespace meshwire::test {
namespace {

// Refinement on the CLI: --refine none keeps the edge path and adds nothing; the default adds
// the refined curve's surface points, from the exact seed point to the end, never costing more.
TEST_F(CliContract, RefineAddsSurfacePointsAndNoneKeepsTheEdgePath) {
  const json refined = parseSuccess(runCli({"trace", block_, "--seeds", "0,5"}));
  const json none = parseSuccess(runCli({"trace", block_, "--seeds", "0,5", "--refine", "none"}));
  EXPECT_EQ(refined.at("vertex_path"), none.at("vertex_path"));
  EXPECT_FALSE(none.contains("refined_points"));
  ASSERT_TRUE(refined.contains("refined_points"));
  EXPECT_LE(refined.at("refined_cost").get<double>(), refined.at("edge_path_cost").get<double>());
  EXPECT_GT(refined.at("refined_length").get<double>(), 0.0);
  const json& first = refined.at("refined_points").front();
  EXPECT_EQ(first.at("barycentric").size(), 3u);
  EXPECT_EQ(first.at("position").size(), 3u);

  const json point =
      parseSuccess(runCli({"trace", block_, "--seed-points", "3:0.25:0.25,40:0.5:0.25"}));
  const json& start = point.at("refined_points").front();
  EXPECT_EQ(start.at("triangle"), 3);
  EXPECT_DOUBLE_EQ(start.at("barycentric")[0].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(start.at("barycentric")[1].get<double>(), 0.25);
  const json& end = point.at("refined_points").back();
  EXPECT_EQ(end.at("triangle"), 40);
  expectFailure(runCli({"trace", block_, "--seed-points", "3:0.9:0.9,40:0:0"}), 2, "barycentric");
  expectFailure(runCli({"trace", block_, "--seeds", "0,5", "--refine", "x"}), 2, "refine");
}

}  // namespace
}  // namespace meshwire::test
