// The VTP exports: read back with vtkXMLPolyDataReader (and python3-vtk9 when installed) every
// array has the right size and values; a failed write names the path and keeps the old file.
#include "vtkfilters/feature_export.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <filesystem>

#include "core/mesh/errors.h"
#include "meshwire/version.h"
#include "tests/support/test_meshes.h"
#include "tests/vtkfilters/vtk_test_util.h"
#include "vtkfilters/read_mesh.h"

namespace meshwire {
namespace {

// A 4x4 grid whose file repeats vertex 0 as file vertex 1, so mesh vertex v >= 1 is file v + 1.
core::LoadedMesh shiftedGrid() {
  core::MeshGeometry g = test::grid(4, 4);
  vtk::FileGeometry file;
  file.points = g.points;
  file.points.insert(file.points.begin() + 1, g.points[0]);
  for (auto t : g.triangles) {
    for (int& i : t)
      if (i >= 1) ++i;
    file.triangles.push_back(t);
  }
  return vtk::buildLoadedMesh("grid", std::move(file));
}

std::vector<double> values(vtkDataArray* array) {
  std::vector<double> out;
  if (!array) return out;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i) out.push_back(array->GetTuple1(i));
  return out;
}

std::string fieldString(vtkPolyData* data, const char* name) {
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() == 1 ? array->GetValue(0)
                                                  : "<missing " + std::string(name) + ">";
}

vtkSmartPointer<vtkPolyData> readBack(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  return data;
}

struct Fixture {
  core::LoadedMesh mesh = shiftedGrid();
  core::FieldSet fields;
  std::vector<vtk::ExportFeature> features;
  vtk::ExportParameters parameters;
  Fixture() {
    core::MeshFields computer(mesh.mesh);
    fields = computer.update();
    // Fake but distinct BAC values, so interpolation is checked against known numbers.
    for (size_t v = 0; v < fields.bac.size(); ++v) fields.bac[v] = 0.01f * static_cast<float>(v);
    vtk::ExportFeature a;
    a.path = {0, 1, 2, 3, 4};
    a.seedPositions = {0, 2, 4};
    a.seedKinds = {1, 2, 1};
    a.method = 2;
    vtk::ExportCurve curve;
    const core::Triangle& t0 = mesh.mesh.triangle(0);
    const core::Vec3 inside =
        0.2 * mesh.mesh.point(t0[0]) + 0.3 * mesh.mesh.point(t0[1]) + 0.5 * mesh.mesh.point(t0[2]);
    curve.points = {mesh.mesh.point(0), inside, mesh.mesh.point(4)};
    curve.meshVertex = {0, -1, 4};
    curve.isSeed = {1, 0, 1};
    curve.triangle = {-1, 0, -1};
    curve.barycentric = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 0.3, 0.5),
                         Eigen::Vector3d::Zero()};
    a.smoothed = curve;
    vtk::ExportFeature b;
    b.path = {6, 7, 12, 6};
    b.seedPositions = {0};
    b.seedKinds = {1};
    b.closed = true;
    b.method = 0;
    features = {a, b};
    parameters.fields.cost.wz = 0.5;
    parameters.fields.blur.sigma = 1.25;
    parameters.smooth = "bspline";
  }
};

TEST(FeatureExport, ReadBackHasEveryArrayWithItsValues) {
  Fixture fx;
  const std::string path = test::scratchDir() + "/features.vtp";
  vtk::writeFeatureExport(path, fx.mesh, fx.fields, fx.features, fx.parameters);
  vtkSmartPointer<vtkPolyData> data = readBack(path);
  ASSERT_EQ(data->GetNumberOfLines(), 3);
  ASSERT_EQ(data->GetNumberOfPoints(), 3 + 5 + 4);
  EXPECT_EQ(values(data->GetCellData()->GetArray("FeatureId")), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(values(data->GetCellData()->GetArray("Kind")), (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(values(data->GetCellData()->GetArray("Closed")), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(values(data->GetCellData()->GetArray("Method")), (std::vector<double>{2, 2, 0}));
  // File ids (the loader renumbers vertices, so go through its map); -1 for the projected
  // sample. The grid's duplicated vertex makes file id != mesh id for most vertices.
  auto file = [&](core::VertexId v) { return static_cast<double>(fx.mesh.toFileId(v)); };
  EXPECT_EQ(values(data->GetPointData()->GetArray("MeshVertexId")),
            (std::vector<double>{file(0), -1, file(4), file(0), file(1), file(2), file(3), file(4),
                                 file(6), file(7), file(12), file(6)}));
  EXPECT_EQ(values(data->GetPointData()->GetArray("IsSeed")),
            (std::vector<double>{1, 0, 1, 1, 0, 2, 0, 1, 1, 0, 0, 0}));
  const std::vector<double> bac = values(data->GetPointData()->GetArray("BAC"));
  ASSERT_EQ(bac.size(), 12u);
  const core::Triangle& t0 = fx.mesh.mesh.triangle(0);
  const double expected =
      0.2 * fx.fields.bac[t0[0]] + 0.3 * fx.fields.bac[t0[1]] + 0.5 * fx.fields.bac[t0[2]];
  EXPECT_NEAR(bac[1], expected, 1e-6);
  EXPECT_FLOAT_EQ(bac[0], 0.0f);
  EXPECT_FLOAT_EQ(bac[2], 0.04f);
  EXPECT_FLOAT_EQ(bac[9], 0.07f);
  // Line connectivity follows the points in order.
  auto it = ::vtk::TakeSmartPointer(data->GetLines()->NewIterator());
  std::vector<vtkIdType> sizes;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    sizes.push_back(n);
  }
  EXPECT_EQ(sizes, (std::vector<vtkIdType>{3, 5, 4}));
  double p[3];
  data->GetPoint(1, p);
  const core::Vec3 inside = fx.features[0].smoothed->points[1];
  EXPECT_EQ(core::Vec3(p[0], p[1], p[2]), inside);

  auto* schema = data->GetFieldData()->GetArray("SchemaVersion");
  ASSERT_NE(schema, nullptr);
  EXPECT_EQ(schema->GetTuple1(0), 1);
  EXPECT_EQ(fieldString(data, "MeshWireVersion"), MESHWIRE_VERSION);
  auto* names = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("MethodNames"));
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->GetNumberOfValues(), 3);
  EXPECT_EQ(names->GetValue(2), "livelane");
  EXPECT_EQ(fieldString(data, "param.curvature"), "normal");
  EXPECT_EQ(fieldString(data, "param.blur"), "normalized");
  EXPECT_EQ(fieldString(data, "param.blur-rings"), "1");
  EXPECT_EQ(fieldString(data, "param.sigma"), "1.25");
  EXPECT_EQ(fieldString(data, "param.sigma-table"), "0.85,1.7,2.5,3.5");
  EXPECT_EQ(fieldString(data, "param.weights"), "0.5,0.43,0.14");
  EXPECT_EQ(fieldString(data, "param.threshold"), "0.75");
  EXPECT_EQ(fieldString(data, "param.cost"), "default");
  EXPECT_EQ(fieldString(data, "param.length-weight"), "0");
  EXPECT_EQ(fieldString(data, "param.color-weight"), "0");
  EXPECT_EQ(fieldString(data, "param.window"), "8L");
  EXPECT_EQ(fieldString(data, "param.smooth"), "bspline");
}

// A refined curve is a Kind 2 cell; its point off the vertices has MeshVertexId -1 and keeps
// its triangle and weights; ArcLength restarts at every polyline.
TEST(FeatureExport, RefinedCurveIsKindTwoWithSurfacePoints) {
  Fixture fx;
  vtk::ExportFeature& a = fx.features[0];
  a.refined = a.smoothed;
  a.smoothed.reset();
  fx.parameters.refine = "feature";
  const std::string path = test::scratchDir() + "/refined.vtp";
  vtk::writeFeatureExport(path, fx.mesh, fx.fields, fx.features, fx.parameters);
  vtkSmartPointer<vtkPolyData> data = readBack(path);
  ASSERT_EQ(data->GetNumberOfLines(), 3);
  EXPECT_EQ(values(data->GetCellData()->GetArray("Kind")), (std::vector<double>{2, 0, 0}));
  const std::vector<double> face = values(data->GetPointData()->GetArray("FaceId"));
  EXPECT_EQ(face[1], 0);
  vtkDataArray* bary = data->GetPointData()->GetArray("Barycentric");
  ASSERT_NE(bary, nullptr);
  EXPECT_EQ(bary->GetNumberOfComponents(), 3);
  EXPECT_DOUBLE_EQ(bary->GetComponent(1, 0), 0.2);
  EXPECT_DOUBLE_EQ(bary->GetComponent(1, 2), 0.5);
  EXPECT_EQ(values(data->GetPointData()->GetArray("MeshVertexId"))[1], -1);
  const std::vector<double> arc = values(data->GetPointData()->GetArray("ArcLength"));
  const auto& curve = *a.refined;
  EXPECT_EQ(arc[0], 0.0);
  EXPECT_NEAR(arc[1], (curve.points[1] - curve.points[0]).norm(), 1e-12);
  EXPECT_EQ(arc[3], 0.0);  // the raw path's polyline starts again
  // A raw-path point names its vertex's lowest-id triangle with weight 1 on that corner.
  const int t = static_cast<int>(face[3]);
  const core::Triangle& tri = fx.mesh.mesh.triangle(t);
  double onCorner = 0;
  for (int k = 0; k < 3; ++k)
    if (tri[k] == a.path[0]) onCorner = bary->GetComponent(3, k);
  EXPECT_EQ(onCorner, 1.0);
  vtkAbstractArray* refine = data->GetFieldData()->GetAbstractArray("param.refine");
  ASSERT_NE(refine, nullptr);
  EXPECT_EQ(refine->GetVariantValue(0).ToString(), "feature");
}

TEST(FeatureExport, MeshWithFieldsReadsBack) {
  Fixture fx;
  const std::string path = test::scratchDir() + "/mesh_fields.vtp";
  core::FieldOptions options;
  options.curvature.kind = core::CurvatureKind::Gauss;
  vtk::writeMeshWithFields(path, fx.mesh, fx.fields, options);
  vtkSmartPointer<vtkPolyData> data = readBack(path);
  ASSERT_EQ(data->GetNumberOfPoints(), fx.mesh.mesh.vertexCount());
  ASSERT_EQ(data->GetNumberOfPolys(), fx.mesh.mesh.triangleCount());
  const auto ac = values(data->GetPointData()->GetArray("AC"));
  const auto bac = values(data->GetPointData()->GetArray("BAC"));
  const auto mask = values(data->GetPointData()->GetArray("FeatureMask"));
  const auto fileIds = values(data->GetPointData()->GetArray("FileId"));
  ASSERT_EQ(ac.size(), fx.fields.ac.size());
  ASSERT_EQ(bac.size(), fx.fields.bac.size());
  ASSERT_EQ(mask.size(), fx.fields.featureMask.size());
  ASSERT_EQ(fileIds.size(), fx.fields.ac.size());
  for (size_t v = 0; v < ac.size(); ++v) {
    EXPECT_EQ(ac[v], fx.fields.ac[v]);
    EXPECT_EQ(bac[v], fx.fields.bac[v]);
    EXPECT_EQ(mask[v], fx.fields.featureMask[v]);
    EXPECT_EQ(fileIds[v], static_cast<double>(fx.mesh.fileIdOfVertex[v]));
  }
  EXPECT_EQ(fieldString(data, "param.curvature"), "gauss");
  EXPECT_EQ(fieldString(data, "MeshWireVersion"), MESHWIRE_VERSION);
  // And readMesh gives the same mesh back.
  const core::LoadedMesh again = vtk::readMesh(path);
  EXPECT_EQ(again.mesh.vertexCount(), fx.mesh.mesh.vertexCount());
  EXPECT_EQ(again.mesh.triangles(), fx.mesh.mesh.triangles());
}

TEST(FeatureExport, Python3VtkReadsTheExport) {
  // Debian's python3-vtk9 belongs to /usr/bin/python3, which a pyenv on PATH may shadow.
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "python3"})
    if (std::system((std::string(candidate) + " -c 'import vtk' >/dev/null 2>&1").c_str()) == 0) {
      python = candidate;
      break;
    }
  if (python.empty()) GTEST_SKIP() << "python3 with vtk (python3-vtk9) is not installed";
  Fixture fx;
  const std::string path = test::scratchDir() + "/python.vtp";
  vtk::writeFeatureExport(path, fx.mesh, fx.fields, fx.features, fx.parameters);
  const std::string script = test::writeFile(
      "names.py",
      "import sys, vtk\n"
      "r = vtk.vtkXMLPolyDataReader()\n"
      "r.SetFileName(sys.argv[1])\n"
      "r.Update()\n"
      "d = r.GetOutput()\n"
      "print(d.GetNumberOfLines())\n"
      "for a in (d.GetCellData(), d.GetPointData(), d.GetFieldData()):\n"
      "    print(sorted(a.GetArrayName(i) for i in range(a.GetNumberOfArrays())))\n");
  FILE* pipe = popen((python + " " + script + " " + path).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  ASSERT_EQ(pclose(pipe), 0) << out;
  EXPECT_EQ(
      out,
      "3\n['Closed', 'FeatureId', 'Kind', 'Method']\n"
      "['ArcLength', 'BAC', 'Barycentric', 'FaceId', 'IsSeed', 'MeshVertexId']\n"
      "['MeshWireVersion', 'MethodNames', 'SchemaVersion', 'param.blur', 'param.blur-rings', "
      "'param.color-weight', 'param.cost', 'param.curvature', 'param.length-weight', "
      "'param.refine', 'param.retrace', 'param.sigma', "
      "'param.sigma-table', 'param.smooth', 'param.threshold', 'param.weights', 'param.window']\n");
}

size_t temporaryFilesIn(const std::string& dir) {
  size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) ++count;
  return count;
}

void expectIoError(const std::function<void()>& write, const std::string& path,
                   const std::string& detail) {
  try {
    write();
    ADD_FAILURE() << "writing " << path << " succeeded";
  } catch (const core::IoError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(detail), std::string::npos) << message;
  }
}

TEST(FeatureExport, FailedWritesNameThePathAndKeepTheOldFile) {
  Fixture fx;
  // Under a regular file (root ignores permission bits, so this is the unwritable case).
  const std::string plain = test::writeFile("plain_parent.txt", "keep me");
  const std::string under = plain + "/features.vtp";
  expectIoError(
      [&] { vtk::writeFeatureExport(under, fx.mesh, fx.fields, fx.features, fx.parameters); },
      under, "not a directory");
  EXPECT_EQ(test::readFileText(plain), "keep me");

  // A directory where the file should be: refused, the directory and its content untouched.
  const std::string dir = test::scratchDir() + "/taken.vtp";
  std::filesystem::create_directories(dir);
  test::writeFile("taken.vtp/inside.txt", "inside");
  expectIoError([&] { vtk::writeMeshWithFields(dir, fx.mesh, fx.fields, {}); }, dir,
                "is a directory");
  EXPECT_EQ(test::readFileText(dir + "/inside.txt"), "inside");

  // A failure after the new data was written but before the rename: the old export survives
  // byte for byte and no temporary file is left behind.
  const std::string old = test::scratchDir() + "/old.vtp";
  vtk::writeFeatureExport(old, fx.mesh, fx.fields, fx.features, fx.parameters);
  const std::string before = test::readFileText(old);
  ASSERT_FALSE(before.empty());
  vtkSmartPointer<vtkPolyData> other = vtk::buildMeshWithFields(fx.mesh, fx.fields, {});
  std::string tempSeen;
  expectIoError(
      [&] {
        vtk::writePolyDataAtomically(old, other, [&](const std::string& temp) {
          tempSeen = temp;
          EXPECT_GT(std::filesystem::file_size(temp), 0u);
          throw std::runtime_error("no space left on device (simulated)");
        });
      },
      old, "simulated");
  EXPECT_FALSE(tempSeen.empty());
  EXPECT_FALSE(std::filesystem::exists(tempSeen));
  EXPECT_EQ(test::readFileText(old), before);
  EXPECT_EQ(temporaryFilesIn(test::scratchDir()), 0u);

  // And a successful rewrite replaces it.
  vtk::writePolyDataAtomically(old, other);
  EXPECT_NE(test::readFileText(old), before);
  EXPECT_EQ(readBack(old)->GetNumberOfPolys(), fx.mesh.mesh.triangleCount());
}

TEST(FeatureExport, BadFeatureIsRejected) {
  Fixture fx;
  fx.features[1].path.push_back(999);
  EXPECT_THROW(vtk::buildFeaturePolyData(fx.mesh.mesh, fx.mesh.fileIdOfVertex, fx.fields.bac,
                                         fx.features, fx.parameters),
               core::InvalidArgument);
}

}  // namespace
}  // namespace meshwire
