// The GUI's display chain (mesh source -> curvature -> blur -> costs): the source wraps the
// core's arrays without copying them, and the chain reads the session's one field cache.
#include "vtkfilters/field_chain.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"
#include "tests/support/test_meshes.h"
#include "vtkfilters/blur_filter.h"
#include "vtkfilters/cost_filter.h"
#include "vtkfilters/curvature_filter.h"
#include "vtkfilters/polydata_convert.h"

namespace meshwire {
namespace {

std::shared_ptr<core::LoadedMesh> bumpySphere(bool colors) {
  core::MeshGeometry g = test::icosphere(1.0, 3);
  for (auto& p : g.points) p *= 1.0 + 0.08 * std::sin(3 * p.x()) * std::cos(2 * p.y() + p.z());
  auto loaded = std::make_shared<core::LoadedMesh>(core::makeLoadedMesh("sphere", g));
  if (colors) {
    // A painted band: red where z is near 0.3, grey elsewhere.
    loaded->vertexColors.resize(static_cast<size_t>(loaded->mesh.vertexCount()));
    for (int v = 0; v < loaded->mesh.vertexCount(); ++v) {
      const bool band = std::abs(loaded->mesh.point(v).z() - 0.3) < 0.08;
      loaded->vertexColors[static_cast<size_t>(v)] =
          band ? std::array<uint8_t, 3>{220, 30, 30} : std::array<uint8_t, 3>{128, 128, 128};
    }
  }
  return loaded;
}

core::FieldOptions someOptions() {
  core::FieldOptions options;
  options.curvature.kind = core::CurvatureKind::Circle;
  options.blur.rings = 2;
  options.blur.sigmaTable = {0.9, 1.8, 2.6, 3.6};
  options.cost.mode = core::CostMode::MultiScale;
  options.cost.wz = 0.5;
  options.cost.threshold = 0.7;
  options.cost.lengthWeight = 0.25;
  return options;
}

TEST(FieldChain, SourceWrapsTheCoreArraysWithoutCopying) {
  auto loaded = bumpySphere(true);
  const core::Mesh& mesh = loaded->mesh;
  vtk::FieldChain chain;
  chain.setMesh(loaded, nullptr);
  vtkPolyData* out = chain.meshOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh.vertexCount());
  ASSERT_EQ(out->GetNumberOfPolys(), mesh.triangleCount());
  EXPECT_EQ(out->GetPoints()->GetData()->GetVoidPointer(0),
            static_cast<const void*>(mesh.points().data()));
  EXPECT_EQ(out->GetPolys()->GetConnectivityArray()->GetVoidPointer(0),
            static_cast<const void*>(mesh.triangles().data()));
  for (int f = 0; f < mesh.triangleCount(); f += 97) {
    vtkNew<vtkIdList> ids;
    out->GetCellPoints(f, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(ids->GetId(k), mesh.triangle(f)[k]);
  }
  auto* fileIds = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("FileId"));
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("RGB"));
  ASSERT_TRUE(fileIds && rgb);
  for (int v = 0; v < mesh.vertexCount(); v += 13) {
    EXPECT_EQ(fileIds->GetValue(v), loaded->toFileId(v));
    EXPECT_EQ(rgb->GetValue(3 * v), loaded->vertexColors[static_cast<size_t>(v)][0]);
  }
  // A wrapped array keeps the mesh alive after everything else let it go.
  vtkSmartPointer<vtkDataArray> points = out->GetPoints()->GetData();
  const core::Vec3 p7 = mesh.point(7);
  std::weak_ptr<core::LoadedMesh> watch = loaded;
  loaded.reset();
  chain.setMesh(nullptr, nullptr);
  chain.meshOutput();
  EXPECT_FALSE(watch.expired());
  EXPECT_EQ(points->GetComponent(7, 0), p7.x());
  EXPECT_EQ(points->GetComponent(7, 2), p7.z());
  points = nullptr;
  EXPECT_TRUE(watch.expired());
}

TEST(FieldChain, ReadsTheSessionCacheAndComputesNothingTwice) {
  auto loaded = bumpySphere(true);
  const core::FieldOptions options = someOptions();
  auto fields = std::make_shared<core::MeshFields>(loaded->mesh, options);
  fields->setVertexColors(loaded->vertexColors);
  const core::FieldSet& computed = fields->update();  // the GUI's worker thread
  ASSERT_EQ(fields->curvatureRuns(), 1);

  vtk::FieldChain chain;
  chain.setMesh(loaded, fields);
  chain.configure(options);
  vtkPolyData* out = chain.fieldOutput();
  EXPECT_EQ(fields->curvatureRuns(), 1);
  EXPECT_EQ(fields->blurRuns(), 1);
  EXPECT_EQ(fields->costRuns(), 1);
  auto* ac = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("AC"));
  auto* bac = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("BAC"));
  auto* mask = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("FeatureMask"));
  ASSERT_TRUE(ac && bac && mask);
  for (int v = 0; v < loaded->mesh.vertexCount(); ++v) {
    ASSERT_EQ(ac->GetValue(v), computed.ac[v]) << v;
    ASSERT_EQ(bac->GetValue(v), computed.bac[v]) << v;
    ASSERT_EQ(mask->GetValue(v), computed.featureMask[v]) << v;
  }
  EXPECT_EQ(chain.costFilter()->GetEdgeOutput()->GetNumberOfCells(), 0);  // display: port 0

  // A weight change re-costs the one cache; curvature and blur stay, the geometry too.
  vtkPoints* before = out->GetPoints();
  core::FieldOptions weights = options;
  weights.cost.wz = 0.2;
  chain.configure(weights);
  out = chain.fieldOutput();
  EXPECT_EQ(fields->curvatureRuns(), 1);
  EXPECT_EQ(fields->blurRuns(), 1);
  EXPECT_EQ(fields->costRuns(), 2);
  EXPECT_EQ(fields->options().cost.wz, 0.2);
  EXPECT_EQ(out->GetPoints(), before);
}

TEST(FieldChain, GivesWhatTheFiltersGiveOnACopyOfTheMesh) {
  // The same options on the standalone filters over a plain copy: the display chain shows
  // the same fields a user's own pipeline computes (colour term included, read from RGB).
  auto loaded = bumpySphere(true);
  core::FieldOptions options = someOptions();
  options.cost.colorWeight = 1.5;
  options.blur.sigmaTable = core::kPaperSigmaTable;  // the standalone filters' table
  auto fields = std::make_shared<core::MeshFields>(loaded->mesh, options);
  fields->setVertexColors(loaded->vertexColors);
  fields->update();
  vtk::FieldChain chain;
  chain.setMesh(loaded, fields);
  chain.configure(options);
  vtkPolyData* shown = chain.fieldOutput();

  vtkSmartPointer<vtkPolyData> copy = vtk::toPolyData(*loaded);
  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  curvature->SetInputData(copy);
  curvature->SetCurvatureKind(options.curvature.kind);
  vtkNew<vtkMeshWireBlurFilter> blur;
  blur->SetInputConnection(curvature->GetOutputPort());
  blur->SetRings(options.blur.rings);
  vtkNew<vtkMeshWireCostFilter> cost;
  cost->SetInputConnection(blur->GetOutputPort());
  cost->SetCostMode(options.cost.mode);
  cost->SetWz(options.cost.wz);
  cost->SetThreshold(options.cost.threshold);
  cost->UseModeLengthWeightOff();
  cost->SetLengthWeight(*options.cost.lengthWeight);
  cost->SetColorWeight(options.cost.colorWeight);
  cost->Update();
  const vtk::MeshState* own = vtk::meshStateOf(cost->GetOutput());
  ASSERT_NE(own, nullptr);
  const core::FieldSet& standalone = own->fields().fields();
  const core::FieldSet& session = fields->fields();
  ASSERT_FALSE(session.colorEdge.empty());
  EXPECT_EQ(standalone.colorEdge, session.colorEdge);
  EXPECT_EQ(standalone.weight, session.weight);
  for (const char* name : {"AC", "BAC", "FeatureMask"}) {
    vtkDataArray* a = shown->GetPointData()->GetArray(name);
    vtkDataArray* b = cost->GetOutput()->GetPointData()->GetArray(name);
    ASSERT_TRUE(a && b) << name;
    for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
      ASSERT_EQ(a->GetTuple1(v), b->GetTuple1(v)) << name << " " << v;
  }
}

}  // namespace
}  // namespace meshwire
