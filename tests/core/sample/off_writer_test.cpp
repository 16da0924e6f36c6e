#include "core/sample/off_writer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/errors.h"
#include "core/mesh/off_reader.h"
#include "core/sample/crease_block_generator.h"
#include "tests/core/sample/sample_io_test_util.h"

namespace meshwire::core {
namespace {

TEST(OffWriter, OneTriangleIsExact) {
  const auto dir = test::scratchDir();
  const auto path = (dir / "t.off").string();
  MeshGeometry g;
  g.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.1, 1.0 / 3.0, -2.5e-7)};
  g.triangles = {{0, 1, 2}};
  writeOff(path, g);
  EXPECT_EQ(test::slurp(path), "OFF\n3 1 0\n0 0 0\n1 0 0\n0.1 0.333333333 -2.5e-07\n3 0 1 2\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(OffWriter, RoundTripsThroughTheOffReader) {
  const auto dir = test::scratchDir();
  const auto path = (dir / "block.off").string();
  const MeshGeometry g = generateCreaseBlock({12, 3}).geometry;
  writeOff(path, g);
  const OffData back = readOff(path);
  EXPECT_EQ(back.geometry.triangles, g.triangles);
  ASSERT_EQ(back.geometry.points.size(), g.points.size());
  for (size_t i = 0; i < g.points.size(); ++i)
    EXPECT_LT((back.geometry.points[i] - g.points[i]).norm(),
              1e-8 * std::max(1.0, g.points[i].norm()));
  std::filesystem::remove_all(dir);
}

TEST(OffWriter, AFailedWriteNamesThePathAndKeepsTheOldFile) {
  const auto dir = test::scratchDir();
  const auto path = (dir / "old.off").string();
  MeshGeometry g;
  g.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  g.triangles = {{0, 1, 2}};
  writeOff(path, g);
  const std::string before = test::slurp(path);
  std::filesystem::create_directory(path + ".tmp");
  try {
    writeOff(path, MeshGeometry{});
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::slurp(path), before);
  const auto missing = (dir / "no-such-dir" / "x.off").string();
  try {
    writeOff(missing, g);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace meshwire::core
