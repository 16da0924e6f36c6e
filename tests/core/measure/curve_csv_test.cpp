// readCurveCsv: columns found by name (units allowed), polylines split by a feature column,
// and errors that name the file and line.
#include "core/measure/curve_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "meshwire_curve_csv_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(CurveCsv, ReadsPointsInOrder) {
  const Curve c =
      readCurveCsv(writeFile("plain.csv", "x,y,z\n0,0,0\n1,2,3\r\n\n# note\n-1.5,2e-3,4\n"));
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(c[0].size(), 3u);
  EXPECT_EQ(c[0][1], Vec3(1, 2, 3));
  EXPECT_EQ(c[0][2], Vec3(-1.5, 0.002, 4));
}

TEST(CurveCsv, FindsColumnsByNameWithUnitsAndSplitsFeatures) {
  const Curve c = readCurveCsv(writeFile(
      "measure.csv", "feature_id,point,Z [mm],x [mm],y [mm]\n0,0,3,1,2\n0,1,6,4,5\n1,0,9,7,8\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].size(), 2u);
  EXPECT_EQ(c[0][0], Vec3(1, 2, 3));
  EXPECT_EQ(c[1][0], Vec3(7, 8, 9));
}

TEST(CurveCsv, ErrorsNameTheLine) {
  try {
    readCurveCsv(writeFile("bad.csv", "x,y,z\n0,0,0\n1,zz,3\n"));
    FAIL();
  } catch (const InvalidMesh& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3: 'zz' is not a finite number"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(readCurveCsv(writeFile("nohead.csv", "a,b,c\n0,0,0\n")), InvalidMesh);
  EXPECT_THROW(readCurveCsv(writeFile("short.csv", "x,y,z\n0,0\n")), InvalidMesh);
  EXPECT_THROW(readCurveCsv(writeFile("empty.csv", "x,y,z\n")), InvalidMesh);
  EXPECT_THROW(readCurveCsv(writeFile("nan.csv", "x,y,z\nnan,0,0\n")), InvalidMesh);
  EXPECT_THROW(readCurveCsv("/nonexistent/curve.csv"), IoError);
}

}  // namespace
}  // namespace meshwire::core
