// readMesh: every format gives the OFF's mesh, the merge keeps the smallest file id, and every
// malformed input is rejected with a message naming the file and the element or line.
#include "vtkfilters/read_mesh.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "core/mesh/errors.h"
#include "tests/support/test_meshes.h"
#include "tests/vtkfilters/vtk_test_util.h"
#include "vtkfilters/polydata_convert.h"

namespace meshwire {
namespace {

using core::Vec3;

// Triangles as sorted coordinate triples: equal for meshes that differ only in numbering.
std::vector<std::array<std::array<double, 3>, 3>> triangleSet(const core::Mesh& mesh) {
  std::vector<std::array<std::array<double, 3>, 3>> set;
  for (const auto& t : mesh.triangles()) {
    std::array<std::array<double, 3>, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.point(t[k]);
      tri[k] = {p.x(), p.y(), p.z()};
    }
    std::sort(tri.begin(), tri.end());
    set.push_back(tri);
  }
  std::sort(set.begin(), set.end());
  return set;
}

// A mesh whose coordinates are exact in float (STL stores floats).
core::MeshGeometry sampleGeometry() { return test::cube(2.0, 2); }

template <typename Writer>
std::string writeWith(vtkSmartPointer<Writer> writer, const std::string& name, vtkPolyData* data) {
  const std::string path = test::scratchDir() + "/" + name;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  EXPECT_EQ(writer->Write(), 1) << path;
  return path;
}

// The same mesh in the contract's terms: every file id at the same point, and the same
// triangles (as sorted file-id triples), whatever internal numbering the loader chose.
void expectSameMesh(const core::LoadedMesh& a, const core::LoadedMesh& b) {
  ASSERT_EQ(a.mesh.vertexCount(), b.mesh.vertexCount());
  ASSERT_EQ(a.mesh.triangleCount(), b.mesh.triangleCount());
  ASSERT_EQ(a.vertexOfFileId.size(), b.vertexOfFileId.size());
  for (size_t i = 0; i < a.vertexOfFileId.size(); ++i)
    EXPECT_EQ((a.mesh.point(a.vertexOfFileId[i]) - b.mesh.point(b.vertexOfFileId[i])).norm(), 0.0)
        << "file vertex " << i;
  auto fileTriangles = [](const core::LoadedMesh& m) {
    std::vector<std::array<int64_t, 3>> out;
    for (const core::Triangle& t : m.mesh.triangles()) {
      std::array<int64_t, 3> f{m.toFileId(t[0]), m.toFileId(t[1]), m.toFileId(t[2])};
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());  // keep orientation
      out.push_back(f);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(fileTriangles(a), fileTriangles(b));
}

TEST(ReadMesh, EveryFormatGivesTheOffMesh) {
  const core::MeshGeometry g = sampleGeometry();
  const auto off = vtk::readMesh(test::writeFile("sample.off", test::offText(g)));
  ASSERT_EQ(off.mesh.vertexCount(), static_cast<int>(g.points.size()));
  // The polydata carries the OFF file's own vertex order and (oriented) triangles.
  vtkSmartPointer<vtkPolyData> data = vtk::toPolyData(core::Mesh(g));

  auto ply = vtkSmartPointer<vtkPLYWriter>::New();
  ply->SetFileTypeToBinary();
  expectSameMesh(off, vtk::readMesh(writeWith(ply, "sample.ply", data)));
  auto plyAscii = vtkSmartPointer<vtkPLYWriter>::New();
  plyAscii->SetFileTypeToASCII();
  // Upper-case extensions dispatch too (vtkPLYWriter itself insists on ".ply").
  const std::string upper = test::scratchDir() + "/sample_ascii.PLY";
  std::filesystem::rename(writeWith(plyAscii, "sample_ascii.ply", data), upper);
  expectSameMesh(off, vtk::readMesh(upper));
  expectSameMesh(off, vtk::readMesh(writeWith(vtkSmartPointer<vtkXMLPolyDataWriter>::New(),
                                              "sample.vtp", data)));
  auto legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
  expectSameMesh(off, vtk::readMesh(writeWith(legacy, "sample.vtk", data)));
  auto legacyBinary = vtkSmartPointer<vtkPolyDataWriter>::New();
  legacyBinary->SetFileTypeToBinary();
  expectSameMesh(off, vtk::readMesh(writeWith(legacyBinary, "sample_binary.vtk", data)));
  expectSameMesh(
      off, vtk::readMesh(writeWith(vtkSmartPointer<vtkOBJWriter>::New(), "sample.obj", data)));

  // STL has no shared vertices: ids are the order of first appearance, same triangles.
  for (bool binary : {true, false}) {
    auto stl = vtkSmartPointer<vtkSTLWriter>::New();
    if (binary)
      stl->SetFileTypeToBinary();
    else
      stl->SetFileTypeToASCII();
    const auto read = vtk::readMesh(writeWith(stl, binary ? "b.stl" : "a.STL", data));
    EXPECT_EQ(read.mesh.vertexCount(), off.mesh.vertexCount());
    EXPECT_EQ(triangleSet(read.mesh), triangleSet(off.mesh));
    // STL file id i is the i-th distinct point in the order the triangles list them.
    std::vector<int> firstAppearance, seen(g.points.size(), 0);
    for (const core::Triangle& t : g.triangles)
      for (int v : t)
        if (!seen[v]++) firstAppearance.push_back(v);
    ASSERT_EQ(firstAppearance.size(), read.vertexOfFileId.size());
    for (size_t i = 0; i < firstAppearance.size(); ++i) {
      const core::VertexId v = *read.toVertex(static_cast<int64_t>(i));
      EXPECT_EQ(read.toFileId(v), static_cast<int64_t>(i));
      EXPECT_EQ(read.mesh.point(v), g.points[firstAppearance[i]]) << "file id " << i;
    }
  }
}

// A VTK reader's output in the contract's terms: point i at its coordinates, and the triangles
// as point-id triples rotated to start at the smallest (orientation kept), sorted.
struct VtkView {
  std::vector<Vec3> points;
  std::vector<std::array<int64_t, 3>> triangles;
};
template <typename Reader>
VtkView readWithVtk(const std::string& path, bool merging = false) {
  auto reader = vtkSmartPointer<Reader>::New();
  if constexpr (std::is_same_v<Reader, vtkSTLReader>) reader->SetMerging(merging);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  VtkView view;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i) {
    double p[3];
    out->GetPoint(i, p);
    view.points.emplace_back(p[0], p[1], p[2]);
  }
  auto it = ::vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    EXPECT_EQ(n, 3);
    std::array<int64_t, 3> t{ids[0], ids[1], ids[2]};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    view.triangles.push_back(t);
  }
  std::sort(view.triangles.begin(), view.triangles.end());
  return view;
}

// Ours in the same terms: each file id's point, triangles as file-id triples. Orientation is
// compared only where the loader kept the file's (it re-orients faces per component).
VtkView readWithMeshWire(const std::string& path) {
  const core::LoadedMesh loaded = vtk::readMesh(path);
  VtkView view;
  for (size_t i = 0; i < loaded.vertexOfFileId.size(); ++i)
    view.points.push_back(loaded.mesh.point(loaded.vertexOfFileId[i]));
  for (const core::Triangle& t : loaded.mesh.triangles()) {
    std::array<int64_t, 3> f{loaded.toFileId(t[0]), loaded.toFileId(t[1]), loaded.toFileId(t[2])};
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    view.triangles.push_back(f);
  }
  std::sort(view.triangles.begin(), view.triangles.end());
  return view;
}

// Meshes whose files are read by both: an icosphere (irrational coordinates, rounded to float
// by STL) and, when libcgal-demo is installed, CGAL's fandisk.
std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> comparisonMeshes() {
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> meshes;
  meshes.emplace_back("sphere", vtk::toPolyData(core::Mesh(test::icosphere(1.3, 3))));
  if (const std::string fandisk = test::cgalMesh("fandisk.off"); !fandisk.empty())
    meshes.emplace_back("fandisk", vtk::toPolyData(vtk::readMesh(fandisk).mesh));
  return meshes;
}

TEST(ReadMesh, StlWeldMatchesVtkStlReaderMerging) {
  for (const auto& [name, data] : comparisonMeshes()) {
    for (bool binary : {true, false}) {
      SCOPED_TRACE(name + (binary ? " binary" : " ascii"));
      auto writer = vtkSmartPointer<vtkSTLWriter>::New();
      if (binary)
        writer->SetFileTypeToBinary();
      else
        writer->SetFileTypeToASCII();
      const std::string path = writeWith(writer, name + (binary ? "_b.stl" : "_a.stl"), data);
      const VtkView theirs = readWithVtk<vtkSTLReader>(path, true);
      const VtkView ours = readWithMeshWire(path);
      ASSERT_EQ(ours.points.size(), theirs.points.size());
      for (size_t i = 0; i < ours.points.size(); ++i)
        ASSERT_EQ(ours.points[i], theirs.points[i]) << "file id " << i;
      ASSERT_EQ(ours.triangles.size(), theirs.triangles.size());
      // The loader orients faces consistently; these meshes are oriented already, so the
      // triples match with their orientation.
      EXPECT_EQ(ours.triangles, theirs.triangles);
    }
  }
}

TEST(ReadMesh, PlyMatchesVtkPlyReaderInEveryByteOrder) {
  for (const auto& [name, data] : comparisonMeshes()) {
    for (int order = 0; order < 3; ++order) {
      SCOPED_TRACE(name + " order " + std::to_string(order));
      auto writer = vtkSmartPointer<vtkPLYWriter>::New();
      if (order == 0) writer->SetFileTypeToASCII();
      if (order == 1) writer->SetDataByteOrderToLittleEndian();
      if (order == 2) writer->SetDataByteOrderToBigEndian();
      const std::string path = writeWith(writer, name + std::to_string(order) + ".ply", data);
      const VtkView theirs = readWithVtk<vtkPLYReader>(path);
      const VtkView ours = readWithMeshWire(path);
      ASSERT_EQ(ours.points.size(), theirs.points.size());
      for (size_t i = 0; i < ours.points.size(); ++i)
        ASSERT_EQ(ours.points[i], theirs.points[i]) << "file id " << i;
      EXPECT_EQ(ours.triangles, theirs.triangles);
    }
  }
}

TEST(ReadMesh, PlyKeepsVertexColours) {
  core::Mesh mesh(sampleGeometry());
  vtkSmartPointer<vtkPolyData> data = vtk::toPolyData(mesh);
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const unsigned char c[3] = {static_cast<unsigned char>(v), 7,
                                static_cast<unsigned char>(250 - v)};
    rgb->SetTypedTuple(v, c);
  }
  data->GetPointData()->SetScalars(rgb);
  auto writer = vtkSmartPointer<vtkPLYWriter>::New();
  writer->SetArrayName("RGB");
  const auto read = vtk::readMesh(writeWith(writer, "colours.ply", data));
  ASSERT_EQ(read.vertexColors.size(), static_cast<size_t>(mesh.vertexCount()));
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    const core::VertexId v = *read.toVertex(i);  // colours follow the loader's renumbering
    EXPECT_EQ(read.vertexColors[v][0], i);
    EXPECT_EQ(read.vertexColors[v][1], 7);
    EXPECT_EQ(read.vertexColors[v][2], 250 - i);
  }
}

TEST(ReadMesh, MergedPointsMapToTheSmallestFileId) {
  // File vertex 3 repeats vertex 1; vertex 5 is isolated and must be kept.
  const std::string path = test::writeFile("dup.off",
                                           "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n1 1 0\n5 5 5\n"
                                           "3 0 1 2\n3 2 3 4\n");
  const auto loaded = vtk::readMesh(path);
  ASSERT_EQ(loaded.mesh.vertexCount(), 5);
  // Through the maps (the loader renumbers vertices for locality): file 3 is file 1's vertex.
  EXPECT_EQ(*loaded.toVertex(3), *loaded.toVertex(1));
  std::vector<int64_t> reported;
  for (int64_t i = 0; i < 6; ++i) reported.push_back(loaded.toFileId(*loaded.toVertex(i)));
  EXPECT_EQ(reported, (std::vector<int64_t>{0, 1, 2, 1, 4, 5}));
  EXPECT_EQ(loaded.mesh.point(*loaded.toVertex(5)), Vec3(5, 5, 5));
  EXPECT_EQ(loaded.mesh.isolatedVertexCount(), 1);
  EXPECT_EQ(loaded.mesh.undirectedEdgeCount(), 5);  // the two triangles share edge 1-2
}

TEST(ReadMesh, StlIdsAreTheOrderOfFirstAppearance) {
  const std::string path =
      test::writeFile("two.stl",
                      "solid two\n"
                      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                      "vertex 0 1 0\nendloop\nendfacet\n"
                      "facet normal 0 0 1\nouter loop\nvertex 0 1 0\nvertex 1 0 0\n"
                      "vertex 1 1 0\nendloop\nendfacet\nendsolid two\n");
  const auto loaded = vtk::readMesh(path);
  ASSERT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.mesh.point(*loaded.toVertex(0)), Vec3(0, 0, 0));
  EXPECT_EQ(loaded.mesh.point(*loaded.toVertex(1)), Vec3(1, 0, 0));
  EXPECT_EQ(loaded.mesh.point(*loaded.toVertex(2)), Vec3(0, 1, 0));
  EXPECT_EQ(loaded.mesh.point(*loaded.toVertex(3)), Vec3(1, 1, 0));
  for (int64_t i = 0; i < 4; ++i) EXPECT_EQ(loaded.toFileId(*loaded.toVertex(i)), i);
  EXPECT_EQ(loaded.mesh.undirectedEdgeCount(), 5);
}

TEST(ReadMesh, ObjNegativeIndicesQuadsAndSlashes) {
  const std::string path = test::writeFile("quad.obj",
                                           "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\n"
                                           "vn 0 0 1\nf -4/1/1 -3/1/1 -2/1/1 -1/1/1\n");
  const auto loaded = vtk::readMesh(path);
  EXPECT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.mesh.triangleCount(), 2);
}

// A backslash at the end of a line continues it (the format's line continuation), CRLF
// included; a backslash inside a comment does not. Errors name the logical line's first line.
TEST(ReadMesh, ObjLineContinuation) {
  const std::string path = test::writeFile(
      "continued.obj",
      "v 0 0 0\nv 1 \\\r\n 0 0\nv 1 1 0 # not continued \\\nv 0 1 0\nf 1 2 \\\n  3 4\n");
  const auto loaded = vtk::readMesh(path);
  ASSERT_EQ(loaded.mesh.vertexCount(), 4);
  EXPECT_EQ(loaded.mesh.point(*loaded.toVertex(1)), Vec3(1, 0, 0));
  EXPECT_EQ(loaded.mesh.triangleCount(), 2);
  const std::string bad =
      test::writeFile("continued-bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 \\\n 2 x\n");
  try {
    vtk::readMesh(bad);
    ADD_FAILURE() << "accepted";
  } catch (const core::InvalidMesh& e) {
    EXPECT_NE(std::string(e.what()).find(":4: bad vertex reference 'x'"), std::string::npos)
        << e.what();
  }
}

// ---- bad input: each case names the file and the element or line ----

struct BadCase {
  std::string name;
  std::string content;
  std::vector<std::string> expected;  // substrings of the message besides the path
};

void expectRejected(const std::string& path, const std::vector<std::string>& expected) {
  try {
    vtk::readMesh(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const core::InvalidMesh& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    for (const auto& s : expected)
      EXPECT_NE(message.find(s), std::string::npos) << "'" << s << "' not in: " << message;
  } catch (const core::IoError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    for (const auto& s : expected)
      EXPECT_NE(message.find(s), std::string::npos) << "'" << s << "' not in: " << message;
  }
}

const char* kPlyHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";

std::string binaryStl(uint32_t claimed, int actual) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&claimed), 4);
  s.append(static_cast<size_t>(actual) * 50, '\0');
  return s;
}

TEST(ReadMeshBadInput, EachCaseHasItsMessage) {
  std::string garbage;
  for (int i = 0; i < 3000; ++i) garbage.push_back(static_cast<char>((i * 7919 + 13) % 256));
  const std::vector<BadCase> cases = {
      {"empty.off", "", {"empty (0 bytes)"}},
      {"empty.ply", "", {"empty (0 bytes)"}},
      {"empty.stl", "", {"empty (0 bytes)"}},
      {"empty.vtp", "", {"empty (0 bytes)"}},
      {"empty.vtk", "", {"empty (0 bytes)"}},
      {"empty.obj", "", {"empty (0 bytes)"}},
      {"header.ply", "plx\nformat ascii 1.0\nend_header\n", {"not a PLY file"}},
      {"header.vtk", "# not vtk\ntitle\nASCII\nDATASET POLYDATA\n", {"1:", "legacy VTK"}},
      {"grid.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n",
       {"4:", "STRUCTURED_POINTS"}},
      {"header.vtp",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\"></VTKFile>\n",
       {"PolyData"}},
      {"header.stl", "hello this is not an stl file at all", {"not an STL file"}},
      {"huge.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n",
       {"3:", "1000000000000"}},
      {"huge2.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n0000",
       {"3:", "100000000", "can hold at most"}},
      {"huge.vtk",
       "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\nPOINTS 1000000000000 float\n",
       {"5:", "POINTS", "1000000000000"}},
      {"huge.vtp",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData>"
       "<Piece NumberOfPoints=\"1000000000000\" "
       "NumberOfPolys=\"1\"></Piece></PolyData></VTKFile>\n",
       {"piece 0", "NumberOfPoints", "1000000000000"}},
      {"huge.stl", binaryStl(1000000000u, 2), {"1000000000 triangles"}},
      {"zero.stl", binaryStl(0u, 0), {"no triangles"}},
      {"truncated.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0",
       {"ends inside", "'face' number 1"}},
      {"truncated.stl", binaryStl(3u, 2), {"3 triangles", "but the file has"}},
      {"truncated.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 2", {":5:", "2 vertices"}},
      {"nan.ply",
       std::string(kPlyHeader) + "0 0 0\n1 nan 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
       {"vertex 1", "non-finite"}},
      {"inf.obj", "v 0 0 0\nv 1 0 inf\nv 1 1 0\nf 1 2 3\n", {":2:", "vertex 1", "non-finite"}},
      {"nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n", {":4:", "non-finite"}},
      // Found by fuzz_off_reader: finite but so large that the mean edge length overflowed.
      {"hugecoord.off", "OFF\n3 1 0\n0 0 0\n1e190 0 0\n1 1 0\n3 0 1 2\n", {":4:", "beyond +-1e15"}},
      {"hugecoord.obj", "v 0 0 0\nv 1 0 -2e15\nv 1 1 0\nf 1 2 3\n", {":2:", "vertex 1", "beyond"}},
      {"hugecoord.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1e30 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
       {"vertex 2", "beyond +-1e15"}},
      {"hugecoord.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1e20 0 0 "
       "0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
       {"vertex 1", "beyond +-1e15"}},
      {"range.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 7\n",
       {"face 1", "vertex 7"}},
      {"negative.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 -1 2\n3 0 2 3\n",
       {"face 0", "vertex -1"}},
      {"range.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
       "POLYGONS 1 4\n3 0 1 9\n",
       {"face 0", "vertex 9"}},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n", {":4:", "vertex 4"}},
      {"negative.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 -5\n", {":4:", "vertex -5"}},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 3\n", {"face 0", "vertex 3"}},
      {"small.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n2 0 2\n",
       {"face 1", "2 vertices"}},
      // Found by fuzz_file_checks: a list length beyond int64 was cast before its range check.
      {"hugelength.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n" + std::string(70, '1') +
           " 0 1 2\n",
       {"15: bad list length", "'face' number 1"}},
      {"ucharlength.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n256 0 1 2\n",
       {"bad list length '256'", "'face' number 1"}},
      {"fractionlength.ply",
       std::string(kPlyHeader) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3.5 0 1 2\n",
       {"bad list length '3.5'"}},
      {"small.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
       "POLYGONS 1 3\n2 0 1\n",
       {"face 0", "2 vertices"}},
      {"garbage.ply", garbage, {"not a PLY file"}},
      {"garbage.stl", garbage, {"not an STL file"}},
      {"garbage.vtk", garbage, {"legacy VTK"}},
      {"garbage.vtp", garbage, {"VTKFile"}},
      {"garbage.obj", garbage, {"binary data"}},
      {"garbage.off", garbage, {"binary data"}},
      {"noface.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\n", {"no triangles"}},
      {"degenerate.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 0 0\n3 0 1 2\n", {"no triangles"}},
      {"lines.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
       "LINES 1 3\n2 0 1\n",
       {"no triangles"}},
      {"broken.vtp",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData>"
       "<Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float32\" "
       "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1</DataArray></Points>",
       {}},
      {"unknown.xyz", "1 2 3\n", {"unknown mesh format"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    testing::internal::CaptureStderr();
    expectRejected(test::writeFile(c.name, c.content), c.expected);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, "") << "VTK printed instead of throwing";
  }
}

TEST(ReadMeshBadInput, FileSystemProblems) {
  const std::string dir = test::scratchDir() + "/adir.ply";
  std::filesystem::create_directories(dir);
  expectRejected(dir, {"is a directory"});
  expectRejected(test::scratchDir() + "/missing.stl", {"no such file"});
  // Root ignores permission bits: a path through a regular file cannot be opened either.
  const std::string file = test::writeFile("plain.txt", "x");
  expectRejected(file + "/mesh.off", {});
  EXPECT_THROW(vtk::readMesh(file + "/mesh.off"), core::IoError);
}

}  // namespace
}  // namespace meshwire
