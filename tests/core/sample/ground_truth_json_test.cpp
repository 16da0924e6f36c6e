#include "core/sample/ground_truth_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/mesh/errors.h"
#include "core/sample/molar_generator.h"
#include "tests/core/sample/sample_io_test_util.h"

namespace meshwire::core {
namespace {

SampleMesh twoPointSample() {
  SampleMesh s;
  s.featureNames = {"lip \"upper\"\\1"};
  s.features = {{Vec3(0.0, 0.1, -3e-10), Vec3(1.0 / 3.0, 2.5, 1e6)}};
  s.featureClosed = {true};
  return s;
}

TEST(GroundTruthJson, TwoPointCaseIsExact) {
  EXPECT_EQ(groundTruthJson(twoPointSample()),
            R"({"schema":1,"features":[{"name":"lip \"upper\"\\1","closed":true,)"
            R"("points":[[0,0.1,-3e-10],[0.333333333,2.5,1000000]]}]})");
  EXPECT_EQ(groundTruthJson(SampleMesh{}), R"({"schema":1,"features":[]})");
}

TEST(GroundTruthJson, MolarRoundTripsThroughAJsonParser) {
  const SampleMesh m = generateMolar({30, 1});
  const nlohmann::json j = nlohmann::json::parse(groundTruthJson(m));
  EXPECT_EQ(j.at("schema"), 1);
  ASSERT_EQ(j.at("features").size(), m.features.size());
  for (size_t f = 0; f < m.features.size(); ++f) {
    const auto& jf = j.at("features")[f];
    EXPECT_EQ(jf.at("name").get<std::string>(), m.featureNames[f]);
    EXPECT_EQ(jf.at("closed").get<bool>(), m.featureClosed[f]);
    ASSERT_EQ(jf.at("points").size(), m.features[f].size());
    for (size_t i = 0; i < m.features[f].size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const double v = m.features[f][i][k];
        // %.9g keeps nine significant digits.
        ASSERT_NEAR(jf.at("points")[i][k].get<double>(), v, 5e-9 * std::max(1.0, std::abs(v)));
      }
  }
}

TEST(GroundTruthJson, RejectsWhatJsonCannotCarry) {
  SampleMesh s = twoPointSample();
  s.features[0][1].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(groundTruthJson(s), InvalidArgument);
  SampleMesh t = twoPointSample();
  t.featureClosed.clear();
  EXPECT_THROW(groundTruthJson(t), InvalidArgument);
}

TEST(GroundTruthJson, FileIsTheStringAndAFailedWriteKeepsTheOldFile) {
  const auto dir = test::scratchDir();
  const auto path = (dir / "molar.off.json").string();
  writeGroundTruthJson(path, twoPointSample());
  EXPECT_EQ(test::slurp(path), groundTruthJson(twoPointSample()) + "\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  // Block the temporary file with a directory: the write fails, the old file survives.
  std::filesystem::create_directory(path + ".tmp");
  try {
    writeGroundTruthJson(path, SampleMesh{});
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::slurp(path), groundTruthJson(twoPointSample()) + "\n");
  EXPECT_THROW(writeGroundTruthJson((dir / "missing" / "x.json").string(), SampleMesh{}), IoError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace meshwire::core
