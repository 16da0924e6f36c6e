// Each bad file built byte by byte: truncations, bad counts, non-finite and huge coordinates,
// out-of-range indices, garbage, for OFF, OBJ, PLY (ASCII, binary, big-endian), STL, VTP, VTK.
#include "tests/cli/bad_mesh_cases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace meshwire::test {
namespace {

std::string garbage(size_t n) {
  std::string s;
  for (size_t i = 0; i < n; ++i) s.push_back(static_cast<char>((i * 7919 + 13) % 256));
  return s;
}

const char* kTriangle = "0 0 0\n1 0 0\n1 1 0\n";

std::string plyHeader(const std::string& format, const std::string& nv, const std::string& nf) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + nv +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + nf +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

template <typename T>
std::string bytesOf(T value) {
  return std::string(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Binary little-endian PLY: three vertices, then faces given as (count, ids...).
std::string binaryPly(const std::string& nv, const std::vector<float>& xyz,
                      const std::vector<std::vector<int>>& faces, size_t cut = 0,
                      bool bigEndian = false) {
  std::string s = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian", nv,
                            std::to_string(faces.size()));
  auto put = [&](auto value) {
    std::string b = bytesOf(value);
    if (bigEndian) std::reverse(b.begin(), b.end());
    s += b;
  };
  for (float f : xyz) put(f);
  for (const auto& face : faces) {
    s += static_cast<char>(face.size());
    for (int id : face) put(static_cast<int32_t>(id));
  }
  return cut ? s.substr(0, s.size() - cut) : s;
}

std::string asciiStl(const std::vector<std::string>& vertexLines, bool close = true) {
  std::string s = "solid t\nfacet normal 0 0 1\nouter loop\n";
  for (const auto& v : vertexLines) s += "vertex " + v + "\n";
  if (close) s += "endloop\nendfacet\nendsolid t\n";
  return s;
}

std::string binaryStl(uint32_t claimed, const std::vector<std::array<float, 9>>& triangles) {
  std::string s(80, ' ');
  s += bytesOf(claimed);
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) s += bytesOf(0.0f);
    for (float f : t) s += bytesOf(f);
    s += std::string(2, '\0');
  }
  return s;
}

std::string vtp(const std::string& nv, const std::string& np, const std::string& points,
                const std::string& connectivity, const std::string& offsets) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\"><PolyData><Piece NumberOfPoints=\"" +
         nv + "\" NumberOfPolys=\"" + np +
         "\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">" +
         points +
         "</DataArray></Points><Polys><DataArray type=\"Int64\" Name=\"connectivity\" "
         "format=\"ascii\">" +
         connectivity +
         "</DataArray><DataArray type=\"Int64\" "
         "Name=\"offsets\" format=\"ascii\">" +
         offsets + "</DataArray></Polys></Piece></PolyData></VTKFile>\n";
}

const char* kVtkHeader = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n";

}  // namespace

std::vector<BadCase> badMeshCases() {
  const std::string tri = kTriangle;
  const std::string ascii = "ascii";
  const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  return {
      // ---- OFF (core reader) ----
      {"empty.off", "", {"empty (0 bytes)"}},
      {"header.off", "OFX\n3 1 0\n" + tri + "3 0 1 2\n", {":1:", "not an OFF file"}},
      {"counts.off", "OFF\n4 1 0\n" + tri + "3 0 1 2\n", {":6:", "ends after 0 of 1 faces"}},
      {"truncated.off", "OFF\n3 1 0\n" + tri + "3 0 1", {":6:", "face 0", "fewer than its 3"}},
      {"truncated-vertices.off",
       "OFF\n3 1 0\n0 0 0\n1 0",
       {":2:", "claims 3 vertices", "19 bytes"}},
      {"short-vertex.off",
       "OFF\n3 1 0\n0 0 0\n1 0\n1 1 0\n3 0 1 2\n# padding the file\n",
       {":4:", "vertex 1", "fewer than 3"}},
      {"nan.off",
       "OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n",
       {":4:", "vertex 1", "non-finite"}},
      {"inf.off",
       "OFF\n3 1 0\n0 0 0\n1 0 inf\n1 1 0\n3 0 1 2\n",
       {":4:", "vertex 1", "non-finite"}},
      {"huge-coordinate.off",
       "OFF\n3 1 0\n0 0 0\n1e190 0 0\n1 1 0\n3 0 1 2\n",
       {":4:", "vertex 1", "beyond +-1e15"}},
      {"range.off", "OFF\n3 1 0\n" + tri + "3 0 1 3\n", {":6:", "face 0", "vertex 3"}},
      {"negative.off", "OFF\n3 1 0\n" + tri + "3 0 -1 2\n", {":6:", "face 0", "vertex -1"}},
      {"small-face.off", "OFF\n3 1 0\n" + tri + "2 0 1\n", {":6:", "face 0", "2 vertices"}},
      {"huge.off", "OFF\n1000000000000 1 0\n" + tri + "3 0 1 2\n", {":2:", "1000000000000"}},
      {"garbage.off", garbage(3000), {"binary data"}},
      {"no-triangles.off", "OFF\n3 0 0\n" + tri, {"no faces with three or more vertices"}},
      // ---- OBJ (own parser; no counts in the format) ----
      {"empty.obj", "", {"empty (0 bytes)"}},
      {"truncated.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 2", {":5:", "2 vertices"}},
      {"short-vertex.obj",
       "v 0 0 0\nv 1 0\nv 1 1 0\nf 1 2 3\n",
       {":2:", "vertex 1", "fewer than 3"}},
      {"nan.obj", "v 0 0 0\nv 1 0 nan\nv 1 1 0\nf 1 2 3\n", {":2:", "vertex 1", "non-finite"}},
      {"inf.obj", "v 0 0 0\nv 1 0 inf\nv 1 1 0\nf 1 2 3\n", {":2:", "vertex 1", "non-finite"}},
      {"huge-coordinate.obj",
       "v 0 0 0\nv 1 0 3e16\nv 1 1 0\nf 1 2 3\n",
       {":2:", "vertex 1", "beyond +-1e15"}},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n", {":4:", "vertex 4"}},
      {"negative.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 -5\n", {":4:", "vertex -5"}},
      {"zero-index.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 0\n", {":4:", "'0'"}},
      {"huge-index.obj",
       "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 1000000000000\n",
       {":4:", "1000000000000"}},
      {"small-face.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2\n", {":4:", "2 vertices"}},
      {"garbage.obj", garbage(3000), {"binary data"}},
      {"no-triangles.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n", {"no triangles"}},
      // ---- PLY ascii and binary ----
      {"empty.ply", "", {"empty (0 bytes)"}},
      {"header.ply", "plx\nformat ascii 1.0\nend_header\n", {"not a PLY file"}},
      {"no-end-header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", {"end_header"}},
      {"counts.ply", plyHeader(ascii, "3", "2") + tri + "3 0 1 2\n", {"'face' number 1", "of 2"}},
      {"truncated.ply",
       plyHeader(ascii, "3", "1") + tri + "3 0",
       {"ends inside", "'face' number 0"}},
      {"word.ply",
       plyHeader(ascii, "3", "1") + "0 0 0\n1 x 0\n1 1 0\n3 0 1 2\n",
       {"11:", "'vertex' number 1", "'x'"}},
      {"nan.ply",
       plyHeader(ascii, "3", "1") + "0 0 0\n1 nan 0\n1 1 0\n3 0 1 2\n",
       {"vertex 1", "non-finite"}},
      {"inf.ply",
       plyHeader(ascii, "3", "1") + "0 0 0\n1 inf 0\n1 1 0\n3 0 1 2\n",
       {"vertex 1", "non-finite"}},
      {"huge-coordinate.ply",
       plyHeader(ascii, "3", "1") + "0 0 0\n1 -1e30 0\n1 1 0\n3 0 1 2\n",
       {"vertex 1", "beyond +-1e15"}},
      {"range.ply", plyHeader(ascii, "3", "1") + tri + "3 0 1 7\n", {"face 0", "vertex 7"}},
      {"negative.ply", plyHeader(ascii, "3", "1") + tri + "3 0 -1 2\n", {"face 0", "vertex -1"}},
      {"small-face.ply",
       plyHeader(ascii, "3", "1") + tri + "2 0 1\n",
       {"13:", "face 0", "2 vertices"}},
      {"huge.ply",
       plyHeader(ascii, "1000000000000", "1") + tri + "3 0 1 2\n",
       {"3:", "1000000000000"}},
      {"huge-fits-int.ply",
       plyHeader("binary_little_endian", "100000000", "1") + "0000",
       {"3:", "100000000", "can hold at most"}},
      {"binary-truncated.ply",
       binaryPly("3", xyz, {{0, 1, 2}}, 4),
       {"ends inside", "'face' number 0"}},
      {"binary-nan.ply",
       binaryPly("3", {0, 0, 0, nan, 0, 0, 1, 1, 0}, {{0, 1, 2}}),
       {"vertex 1", "non-finite"}},
      {"binary-inf.ply",
       binaryPly("3", {0, 0, 0, 1, inf, 0, 1, 1, 0}, {{0, 1, 2}}),
       {"vertex 1", "non-finite"}},
      {"binary-range.ply", binaryPly("3", xyz, {{0, 1, 9}}), {"face 0", "vertex 9"}},
      {"binary-negative.ply", binaryPly("3", xyz, {{0, -1, 2}}), {"face 0", "vertex -1"}},
      {"binary-small-face.ply", binaryPly("3", xyz, {{0, 1}}), {"face 0", "2 vertices"}},
      {"binary-counts.ply", binaryPly("4", xyz, {{0, 1, 2}}), {"face 0", "0 vertices"}},
      {"big-endian-range.ply",
       binaryPly("3", xyz, {{0, 1, 2}, {2, 1, 9}}, 0, true),
       {"face 1", "vertex 9"}},
      {"big-endian-truncated.ply",
       binaryPly("3", xyz, {{0, 1, 2}}, 3, true),
       {"ends inside", "'face' number 0"}},
      {"big-endian-nan.ply",
       binaryPly("3", {0, 0, 0, 1, 0, 0, 1, nan, 0}, {{0, 1, 2}}, 0, true),
       {"vertex 2", "non-finite"}},
      {"garbage.ply", garbage(3000), {"not a PLY file"}},
      {"no-triangles.ply", plyHeader(ascii, "3", "0") + tri, {"no triangles"}},
      // ---- STL ascii ----
      {"empty.stl", "", {"empty (0 bytes)"}},
      {"header.stl", "hello this is not an stl file at all", {"not an STL file"}},
      {"truncated.stl", asciiStl({"0 0 0", "1 0"}, false), {"line 5"}},
      {"word.stl", asciiStl({"0 0 x", "1 0 0", "1 1 0"}), {"line 4"}},
      {"nan.stl", asciiStl({"0 0 0", "nan 0 0", "1 1 0"}), {"vertex 1", "non-finite"}},
      {"inf.stl", asciiStl({"0 0 0", "inf 0 0", "1 1 0"}), {"vertex 1", "non-finite"}},
      {"huge-coordinate.stl",
       asciiStl({"0 0 0", "1e20 0 0", "1 1 0"}),
       {"vertex 1", "beyond +-1e15"}},
      {"small-face.stl", asciiStl({"0 0 0", "1 0 0"}), {"line 6", "'endloop'"}},
      {"no-triangles.stl", "solid t\nendsolid t\n", {"no vertices"}},
      {"no-outer.stl",
       "solid t\nfacet normal 0 0 1\nloop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n",
       {"line 3", "facet 0", "'outer'"}},
      {"ends-in-facet.stl", "solid t\nfacet normal 0 0 1\nouter loop\n", {"line 3", "facet 0"}},
      {"degenerate.stl", asciiStl({"0 0 0", "0 0 0", "0 0 0"}), {"no triangles"}},
      // ---- STL binary ----
      {"binary-counts.stl",
       binaryStl(3, {{0, 0, 0, 1, 0, 0, 1, 1, 0}}),
       {"claims 3 triangles", "but the file has"}},
      {"binary-huge.stl",
       binaryStl(4000000000u, {{0, 0, 0, 1, 0, 0, 1, 1, 0}}),
       {"claims 4000000000 triangles"}},
      {"binary-zero.stl", binaryStl(0, {}), {"no triangles"}},
      {"binary-nan.stl", binaryStl(1, {{0, 0, 0, nan, 0, 0, 1, 1, 0}}), {"vertex 1", "non-finite"}},
      {"binary-inf.stl", binaryStl(1, {{0, 0, 0, 1, 0, 0, 1, inf, 0}}), {"vertex 2", "non-finite"}},
      {"binary-degenerate.stl", binaryStl(1, {{1, 1, 1, 1, 1, 1, 1, 1, 1}}), {"no triangles"}},
      {"garbage.stl", garbage(3000), {"not an STL file"}},
      // ---- VTP ----
      {"empty.vtp", "", {"empty (0 bytes)"}},
      {"header.vtp",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\"></VTKFile>\n",
       {"PolyData"}},
      {"counts.vtp", vtp("4", "1", "0 0 0 1 0 0 0 1 0", "0 1 2", "3"), {"piece 0", "too short"}},
      {"counts-polys.vtp",
       vtp("3", "2", "0 0 0 1 0 0 0 1 0", "0 1 2", "3"),
       {"piece 0", "offsets"}},
      {"truncated.vtp",
       vtp("3", "1", "0 0 0 1 0 0 0 1 0", "0 1 2", "3").substr(0, 150),
       {"line 2"}},
      {"nan.vtp", vtp("3", "1", "0 0 0 nan 0 0 0 1 0", "0 1 2", "3"), {"vertex 1", "non-finite"}},
      {"inf.vtp", vtp("3", "1", "0 0 0 1 inf 0 0 1 0", "0 1 2", "3"), {"vertex 1", "non-finite"}},
      {"huge-coordinate.vtp",
       vtp("3", "1", "0 0 0 1 1e20 0 0 1 0", "0 1 2", "3"),
       {"vertex 1", "beyond +-1e15"}},
      {"range.vtp", vtp("3", "1", "0 0 0 1 0 0 0 1 0", "0 1 7", "3"), {"face 0", "vertex 7"}},
      {"negative.vtp", vtp("3", "1", "0 0 0 1 0 0 0 1 0", "0 -1 2", "3"), {"face 0", "vertex -1"}},
      {"small-face.vtp", vtp("3", "1", "0 0 0 1 0 0 0 1 0", "0 1", "2"), {"face 0", "2 vertices"}},
      {"huge.vtp",
       vtp("1000000000000", "1", "0 0 0", "0 1 2", "3"),
       {"piece 0", "NumberOfPoints", "1000000000000"}},
      {"garbage.vtp", garbage(3000), {"VTKFile"}},
      {"no-triangles.vtp", vtp("3", "0", "0 0 0 1 0 0 0 1 0", "", ""), {"no triangles"}},
      // ---- legacy VTK ----
      {"empty.vtk", "", {"empty (0 bytes)"}},
      {"header.vtk", "# not vtk\ntitle\nASCII\nDATASET POLYDATA\n", {"1:", "legacy VTK"}},
      {"grid.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n",
       {"4:", "STRUCTURED_POINTS"}},
      {"counts.vtk",
       std::string(kVtkHeader) + "POINTS 4 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
       {"7:", "'POLYGONS'"}},
      {"counts-polys.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 5\n3 0 1 2\n",
       {"7:", "declares 5 values", "hold 4"}},
      {"truncated.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1",
       {"8:", "ends inside POLYGONS", "cell 0"}},
      {"truncated-points.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1",
       {"6:", "ends inside POINTS", "8 of 9"}},
      {"binary-truncated.vtk",
       "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n\x01\x02\x03",
       {"6:", "ends inside POINTS"}},
      {"nan.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 nan 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
       {"6:", "vertex 1", "non-finite"}},
      {"inf.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 inf 0\nPOLYGONS 1 4\n3 0 1 2\n",
       {"6:", "vertex 2", "non-finite"}},
      {"huge-coordinate.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1e20 0\nPOLYGONS 1 4\n3 0 1 2\n",
       {"6:", "vertex 2", "beyond +-1e15"}},
      {"range.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 9\n",
       {"8:", "face 0", "vertex 9"}},
      {"negative.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 -1 2\n",
       {"8:", "face 0", "vertex -1"}},
      {"small-face.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 3\n2 0 1\n",
       {"8:", "face 0", "2 vertices"}},
      {"huge.vtk",
       "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\nPOINTS 1000000000000 float\n",
       {"5:", "POINTS", "1000000000000"}},
      {"garbage.vtk", garbage(3000), {"legacy VTK"}},
      {"no-triangles.vtk",
       std::string(kVtkHeader) + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nLINES 1 3\n2 0 1\n",
       {"no triangles"}},
      // ---- unknown extension ----
      {"mesh.xyz", "1 2 3\n", {"unknown mesh format"}},
  };
}

}  // namespace meshwire::test
