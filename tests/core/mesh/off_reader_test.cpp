// OFF reader: valid variants parse to the right geometry, each malformed case is rejected
// with a message naming the file and the line.
#include "core/mesh/off_reader.h"

#include "core/mesh/errors.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace meshwire::core {
namespace {

TEST(OffReader, ParsesCommentsPolygonsAndColours) {
  const std::string text =
      "COFF # coloured\n"
      "# a comment line\n"
      "5 2 0\n"
      "0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 1 1 1 255\n"
      "0.5 0.5 1e0 9 9 9 255\n"
      "4 0 1 2 3\n"
      "3 0 1 4 0.5 0.5 0.5\n";
  OffData data = parseOff("quad.off", text);
  ASSERT_EQ(data.geometry.points.size(), 5u);
  ASSERT_EQ(data.geometry.triangles.size(), 3u);  // quad fan-triangulated + triangle
  EXPECT_EQ(data.geometry.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(data.geometry.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_DOUBLE_EQ(data.geometry.points[4].z(), 1.0);
  ASSERT_EQ(data.colors.size(), 5u);
  EXPECT_EQ(data.colors[1][1], 255);
}

TEST(OffReader, CountsOnTheHeaderLine) {
  OffData data = parseOff("a.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(data.geometry.triangles.size(), 1u);
}

void expectRejected(const std::string& text, const std::string& fragment) {
  try {
    parseOff("bad.off", text);
    FAIL() << "accepted: " << fragment;
  } catch (const InvalidMesh& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.off", 0), 0u) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(OffReader, RejectsEachMalformedCase) {
  expectRejected("", "empty");
  expectRejected("PLY\n3 1 0\n", "not an OFF file");
  expectRejected("OFF\n3 1\n0 0 0\n1 0 0\n", "ends after 2 of 3 vertices");
  expectRejected("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ends after 1 of 2 faces");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "non-finite");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", "non-finite");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "refers to vertex 7");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "refers to vertex -1");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "face 0 has 2 vertices");
  expectRejected("OFF\n1000000000000 1 0\n0 0 0\n", "claims 1000000000000 vertices");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "bad.off:4");
  expectRejected("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "fewer than its 3");
  expectRejected("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "no faces");
  expectRejected(std::string("OFF\n3 1 0\n\x01\x00\xff", 13), "binary");
}

TEST(OffReader, FileErrors) {
  namespace fs = std::filesystem;
  EXPECT_THROW(readOff("/nonexistent/mesh.off"), IoError);
  const fs::path dir = fs::temp_directory_path() / "meshwire_off_dir.off";
  fs::create_directories(dir);
  try {
    readOff(dir.string());
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos);
  }
  const fs::path empty = fs::temp_directory_path() / "meshwire_empty.off";
  std::ofstream(empty).close();
  EXPECT_THROW(readOff(empty.string()), InvalidMesh);
}

}  // namespace
}  // namespace meshwire::core
