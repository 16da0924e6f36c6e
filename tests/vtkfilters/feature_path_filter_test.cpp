// vtkMeshWireFeaturePathFilter: the traced path equals core's traceFeature on the same fields,
// it reuses the upstream fields (no recomputation), smoothing adds a pinned curve, and failures
// (unreachable seed, bad id) give an error and an empty output.
#include "vtkfilters/feature_path_filter.h"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include "core/feature/feature_tracer.h"
#include "core/smooth/feature_spline.h"
#include "core/wrap/live_path.h"
#include "tests/support/test_meshes.h"
#include "tests/vtkfilters/vtk_test_util.h"
#include "vtkfilters/blur_filter.h"
#include "vtkfilters/cost_filter.h"
#include "vtkfilters/curvature_filter.h"
#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/read_mesh.h"
#include "vtkfilters/trace_export.h"

namespace meshwire {
namespace {

std::vector<double> values(vtkDataArray* array) {
  std::vector<double> out;
  if (!array) return out;
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i) out.push_back(array->GetTuple1(i));
  return out;
}

// A cube whose file lists vertex 0 twice (file vertex 1 is a duplicate), plus one isolated
// vertex at the end: mesh vertex v >= 1 is file vertex v + 1.
core::LoadedMesh cubeWithDuplicate() {
  core::MeshGeometry g = test::cube(1.0, 4);
  vtk::FileGeometry file;
  file.points = g.points;
  file.points.insert(file.points.begin() + 1, g.points[0]);
  file.points.push_back(core::Vec3(5, 5, 5));
  for (auto t : g.triangles) {
    for (int& i : t)
      if (i >= 1) ++i;
    file.triangles.push_back(t);
  }
  return vtk::buildLoadedMesh("cube", std::move(file));
}

struct Chain {
  core::LoadedMesh loaded = cubeWithDuplicate();
  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  vtkNew<vtkMeshWireBlurFilter> blur;
  vtkNew<vtkMeshWireCostFilter> cost;
  vtkNew<vtkMeshWireFeaturePathFilter> path;
  vtkNew<test::ErrorObserver> errors;
  Chain() {
    curvature->SetInputData(vtk::toPolyData(loaded));
    blur->SetInputConnection(curvature->GetOutputPort());
    cost->SetInputConnection(blur->GetOutputPort());
    cost->SetCostMode(core::CostMode::Paper);
    path->SetInputConnection(cost->GetOutputPort());
    path->AddObserver(vtkCommand::ErrorEvent, errors);
    path->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  }
  void seeds(std::initializer_list<vtkIdType> ids) {
    vtkNew<vtkIdList> list;
    for (vtkIdType id : ids) list->InsertNextId(id);
    path->SetSeeds(list);
  }
};

TEST(FeaturePathFilter, EqualsCoreTraceAndReusesTheFields) {
  Chain chain;
  const int a = 0, b = chain.loaded.mesh.vertexCount() / 2, c = chain.loaded.mesh.vertexCount() - 2;
  chain.seeds({a, b, c});
  chain.path->SetRefine(0);  // the raw path alone; the refined curve has its own test
  chain.path->Update();
  ASSERT_TRUE(chain.errors->errors.empty()) << chain.errors->all();

  core::FieldOptions options;
  options.cost.mode = core::CostMode::Paper;
  core::MeshFields direct(chain.loaded.mesh, options);
  core::TraceOptions trace;
  trace.seeds = {a, b, c};
  const core::TraceResult expected = core::traceFeature(chain.loaded.mesh, direct.update(), trace);
  ASSERT_TRUE(expected.found);

  vtkPolyData* out = chain.path->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 1);
  EXPECT_EQ(values(out->GetCellData()->GetArray("Kind")), std::vector<double>{0});
  EXPECT_EQ(values(out->GetCellData()->GetArray("Method")), std::vector<double>{1});
  std::vector<double> fileIds;
  for (core::VertexId v : expected.vertexPath)
    fileIds.push_back(static_cast<double>(chain.loaded.toFileId(v)));
  EXPECT_EQ(values(out->GetPointData()->GetArray("MeshVertexId")), fileIds);
  const std::vector<double> isSeed = values(out->GetPointData()->GetArray("IsSeed"));
  ASSERT_EQ(isSeed.size(), expected.vertexPath.size());
  EXPECT_EQ(isSeed.front(), 1);
  EXPECT_EQ(isSeed.back(), 1);
  EXPECT_EQ(std::count(isSeed.begin(), isSeed.end(), 1.0), 3);
  auto* cost = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("param.cost"));
  ASSERT_NE(cost, nullptr);
  EXPECT_EQ(cost->GetValue(0), "paper");  // the upstream options travel with the state

  // The fields came from upstream: no mesh built here, each stage ran once.
  EXPECT_EQ(chain.path->GetMeshBuilds(), 0);
  const vtk::MeshState* state = vtk::meshStateOf(chain.cost->GetOutput());
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(state->costRuns(), 1);
  chain.seeds({c, a});  // new seeds: retrace only
  chain.path->Update();
  EXPECT_EQ(state->curvatureRuns(), 1);
  EXPECT_EQ(state->blurRuns(), 1);
  EXPECT_EQ(state->costRuns(), 1);
  EXPECT_EQ(values(chain.path->GetOutput()->GetPointData()->GetArray("MeshVertexId")).front(),
            static_cast<double>(chain.loaded.toFileId(c)));
}

TEST(FeaturePathFilter, RefinementIsTheTraceCommandsKind2Curve) {
  Chain chain;
  const int a = 3, b = chain.loaded.mesh.vertexCount() - 5;
  chain.seeds({a, b});
  chain.path->Update();  // Refine defaults to feature, as `trace` does
  ASSERT_TRUE(chain.errors->errors.empty()) << chain.errors->all();
  core::FieldOptions options;
  options.cost.mode = core::CostMode::Paper;
  core::MeshFields direct(chain.loaded.mesh, options);
  core::FeatureRequest request;
  request.refine.mode = core::RefineMode::Feature;
  request.cost = options.cost;
  core::FeatureTracer tracer(chain.loaded.mesh, direct.update(), request);
  const core::TracedFeature expected = tracer.trace(std::vector<core::VertexId>{a, b});
  ASSERT_TRUE(expected.refined.has_value());

  vtkPolyData* out = chain.path->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 2);
  const std::vector<double> kinds = values(out->GetCellData()->GetArray("Kind"));
  const auto refined = std::find(kinds.begin(), kinds.end(), 2.0);
  ASSERT_NE(refined, kinds.end());
  vtkNew<vtkIdList> ids;
  out->GetCellPoints(static_cast<vtkIdType>(refined - kinds.begin()), ids);
  ASSERT_EQ(static_cast<size_t>(ids->GetNumberOfIds()), expected.refined->points.size());
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
    double p[3];
    out->GetPoint(ids->GetId(i), p);
    const core::Vec3& q = expected.refined->points[static_cast<size_t>(i)].position;
    EXPECT_NEAR((core::Vec3(p[0], p[1], p[2]) - q).norm(), 0.0, 1e-9) << i;
  }
  auto* refine = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("param.refine"));
  ASSERT_NE(refine, nullptr);
  EXPECT_EQ(refine->GetValue(0), "feature");
}

TEST(FeaturePathFilter, SmoothingAddsAPinnedCurve) {
  Chain chain;
  const int a = 0, b = chain.loaded.mesh.vertexCount() - 2;
  chain.seeds({a, b});
  chain.path->SetSmoothMode(static_cast<int>(core::SmoothMode::BSpline));
  chain.path->SetRefine(0);  // the spline of the edge path itself
  chain.path->Update();
  ASSERT_TRUE(chain.errors->errors.empty()) << chain.errors->all();
  vtkPolyData* out = chain.path->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 2);
  EXPECT_EQ(values(out->GetCellData()->GetArray("Kind")), (std::vector<double>{1, 0}));
  EXPECT_EQ(values(out->GetCellData()->GetArray("FeatureId")), (std::vector<double>{0, 0}));
  const std::vector<double> ids = values(out->GetPointData()->GetArray("MeshVertexId"));
  const std::vector<double> seeds = values(out->GetPointData()->GetArray("IsSeed"));
  const vtkIdType smoothedCount = out->GetCell(0)->GetNumberOfPoints();
  ASSERT_GT(smoothedCount, 2);
  // The clamped spline's ends sit exactly on the seeds (file ids); interior samples are
  // projected (-1) unless they land on a vertex.
  EXPECT_EQ(ids[0], static_cast<double>(chain.loaded.toFileId(a)));
  EXPECT_EQ(ids[smoothedCount - 1], static_cast<double>(chain.loaded.toFileId(b)));
  EXPECT_EQ(seeds[0], 1);
  EXPECT_EQ(seeds[smoothedCount - 1], 1);
  EXPECT_GT(std::count(ids.begin(), ids.begin() + smoothedCount, -1.0), 0);
  auto* smooth =
      vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("param.smooth"));
  ASSERT_NE(smooth, nullptr);
  EXPECT_EQ(smooth->GetValue(0), "bspline");
}

TEST(FeaturePathFilter, FailuresGiveAnErrorAndNoOutput) {
  Chain chain;
  const int isolated = chain.loaded.mesh.vertexCount() - 1;
  ASSERT_TRUE(chain.loaded.mesh.isIsolatedVertex(isolated));
  chain.seeds({0, isolated});
  chain.path->Update();
  EXPECT_NE(chain.errors->all().find("no path"), std::string::npos) << chain.errors->all();
  EXPECT_EQ(chain.path->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(chain.path->GetOutput()->GetPointData()->GetArray("MeshVertexId"), nullptr);

  chain.errors->errors.clear();
  chain.seeds({0, 99999});
  chain.path->Update();
  EXPECT_NE(chain.errors->all().find("seed 99999 is not a vertex"), std::string::npos)
      << chain.errors->all();
  EXPECT_EQ(chain.path->GetOutput()->GetNumberOfCells(), 0);
}

TEST(TraceExport, LivelaneAutomaticSeedsAreKind2) {
  // A long strip so livelane's small window must place automatic seeds.
  core::Mesh mesh(test::grid(40, 2));
  core::FieldSet fields = core::MeshFields(mesh).update();
  core::TraceOptions trace;
  trace.method = core::WrapMethod::Livelane;
  for (int x = 0; x <= 40; ++x) trace.cursor.push_back(41 + x);  // the middle row, left to right
  trace.windowEdges = 3.0;
  const core::TraceResult result = core::traceFeature(mesh, fields, trace);
  ASSERT_TRUE(result.found) << result.noPathReason;
  ASSERT_FALSE(result.autoSeeds.empty());
  const vtk::ExportFeature feature = vtk::exportFeatureOf(result.feature);
  EXPECT_EQ(feature.method, 2);
  ASSERT_EQ(feature.seedPositions.size(), result.autoSeeds.size() + 2);
  EXPECT_EQ(feature.seedKinds.front(), 1);
  EXPECT_EQ(feature.seedKinds.back(), 1);
  for (size_t s = 1; s + 1 < feature.seedKinds.size(); ++s) {
    EXPECT_EQ(feature.seedKinds[s], 2);
    EXPECT_EQ(feature.path[feature.seedPositions[s]], result.autoSeeds[s - 1]);
  }
  EXPECT_EQ(feature.path[feature.seedPositions.back()], 81);
}

}  // namespace
}  // namespace meshwire
