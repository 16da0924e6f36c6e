// The field filters: arrays equal core's direct computation, a chain recomputes only the
// changed stage, errors and aborts leave empty outputs, and mean/gauss agree with vtkCurvatures.
#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCurvatures.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>

#include "core/fields/approximate_curvature.h"
#include "core/fields/edge_costs.h"
#include "core/fields/mesh_fields.h"
#include "tests/support/test_meshes.h"
#include "tests/vtkfilters/vtk_test_util.h"
#include "vtkfilters/blur_filter.h"
#include "vtkfilters/cost_filter.h"
#include "vtkfilters/curvature_filter.h"
#include "vtkfilters/polydata_convert.h"

namespace meshwire {
namespace {

// A sphere with deterministic bumps, so curvature varies from vertex to vertex.
core::MeshGeometry bumpySphere() {
  core::MeshGeometry g = test::icosphere(1.0, 3);
  for (auto& p : g.points) p *= 1.0 + 0.08 * std::sin(3 * p.x()) * std::cos(2 * p.y() + p.z());
  return g;
}

TEST(FieldFilters, ArraysEqualCoreDirectComputation) {
  core::Mesh mesh(bumpySphere());
  vtkSmartPointer<vtkPolyData> input = vtk::toPolyData(mesh);
  core::FieldOptions options;
  options.curvature.kind = core::CurvatureKind::Circle;
  options.blur.rings = 2;
  options.blur.sigma = 1.2;
  options.cost.mode = core::CostMode::Paper;
  options.cost.wz = 0.5;
  options.cost.threshold = 0.8;
  core::MeshFields direct(mesh, options);
  const core::FieldSet& expected = direct.update();

  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  curvature->SetInputData(input);
  curvature->SetCurvatureKind(core::CurvatureKind::Circle);
  vtkNew<vtkMeshWireBlurFilter> blur;
  blur->SetInputConnection(curvature->GetOutputPort());
  blur->SetRings(2);
  blur->UseTableSigmaOff();
  blur->SetSigma(1.2);
  vtkNew<vtkMeshWireCostFilter> cost;
  cost->SetInputConnection(blur->GetOutputPort());
  cost->SetCostMode(core::CostMode::Paper);
  cost->SetWz(0.5);
  cost->SetThreshold(0.8);
  cost->Update();

  vtkPolyData* out = cost->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), mesh.vertexCount());
  ASSERT_EQ(out->GetNumberOfPolys(), mesh.triangleCount());
  auto* ac = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("AC"));
  auto* bac = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("BAC"));
  auto* mask = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("FeatureMask"));
  ASSERT_TRUE(ac && bac && mask);
  int features = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    EXPECT_EQ(ac->GetValue(v), expected.ac[v]) << v;
    EXPECT_EQ(bac->GetValue(v), expected.bac[v]) << v;
    EXPECT_EQ(mask->GetValue(v), expected.featureMask[v]) << v;
    features += mask->GetValue(v);
  }
  EXPECT_GT(features, 0);  // the threshold actually separates vertices
  EXPECT_LT(features, mesh.vertexCount());

  vtkPolyData* edges = cost->GetEdgeOutput();
  ASSERT_EQ(edges->GetNumberOfLines(), mesh.undirectedEdgeCount());
  auto* cf = edges->GetCellData()->GetArray("CostForward");
  auto* cb = edges->GetCellData()->GetArray("CostBackward");
  auto* wf = edges->GetCellData()->GetArray("WeightForward");
  auto* wb = edges->GetCellData()->GetArray("WeightBackward");
  ASSERT_TRUE(cf && cb && wf && wb);
  // The fields keep no eq. 5 array; the filter evaluates it (core tests check the values).
  const std::vector<float> expectedCost = core::edgeCostArray(mesh, expected);
  int asymmetric = 0;
  vtkIdType cell = 0;
  auto it = ::vtk::TakeSmartPointer(edges->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell) {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    ASSERT_EQ(n, 2);
    const int u = static_cast<int>(ids[0]), v = static_cast<int>(ids[1]);
    EXPECT_LT(u, v);
    const core::EdgeId e = mesh.findEdge(u, v), r = mesh.findEdge(v, u);
    EXPECT_EQ(cf->GetTuple1(cell), expectedCost[e]);
    EXPECT_EQ(cb->GetTuple1(cell), expectedCost[r]);
    EXPECT_EQ(wf->GetTuple1(cell), expected.weight[e]);
    EXPECT_EQ(wb->GetTuple1(cell), expected.weight[r]);
    if (expected.weight[e] != expected.weight[r]) ++asymmetric;
  }
  EXPECT_GT(asymmetric, 0);  // paper weights are directed: both directions are really shown
}

TEST(FieldFilters, ChainRecomputesOnlyTheChangedStage) {
  vtkSmartPointer<vtkPolyData> input = vtk::toPolyData(core::Mesh(bumpySphere()));
  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  curvature->SetInputData(input);
  vtkNew<vtkMeshWireBlurFilter> blur;
  blur->SetInputConnection(curvature->GetOutputPort());
  vtkNew<vtkMeshWireCostFilter> cost;
  cost->SetInputConnection(blur->GetOutputPort());
  cost->Update();

  const vtk::MeshState* state = vtk::meshStateOf(cost->GetOutput());
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(state, vtk::meshStateOf(curvature->GetOutput()));  // one core mesh for the chain
  EXPECT_EQ(curvature->GetMeshBuilds() + blur->GetMeshBuilds() + cost->GetMeshBuilds(), 1);
  auto runs = [&] {
    return std::array<int, 3>{state->curvatureRuns(), state->blurRuns(), state->costRuns()};
  };
  EXPECT_EQ(runs(), (std::array<int, 3>{1, 1, 1}));

  cost->Update();  // nothing changed
  EXPECT_EQ(runs(), (std::array<int, 3>{1, 1, 1}));

  cost->SetWg(0.3);  // a weight: costs only
  cost->Update();
  EXPECT_EQ(runs(), (std::array<int, 3>{1, 1, 2}));

  blur->SetRings(2);  // blur and what follows
  cost->Update();
  EXPECT_EQ(runs(), (std::array<int, 3>{1, 2, 3}));

  curvature->SetCurvatureKind(core::CurvatureKind::Gauss);  // everything
  cost->Update();
  EXPECT_EQ(runs(), (std::array<int, 3>{2, 3, 4}));
  EXPECT_EQ(curvature->GetMeshBuilds(), 1);

  // Editing the input's points invalidates the mesh itself.
  input->GetPoints()->SetPoint(0, 0.0, 0.0, 1.5);
  input->GetPoints()->Modified();
  cost->Update();
  EXPECT_EQ(curvature->GetMeshBuilds(), 2);
  EXPECT_NE(vtk::meshStateOf(cost->GetOutput()), nullptr);
}

TEST(FieldFilters, BadInputGivesAnErrorAndNoArrays) {
  // A quad is not a triangle: the filter must ask for vtkTriangleFilter, not crash or guess.
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, quad);
  data->SetPoints(points);
  data->SetPolys(polys);

  vtkNew<test::ErrorObserver> observer;
  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  curvature->AddObserver(vtkCommand::ErrorEvent, observer);
  curvature->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  curvature->SetInputData(data);
  curvature->Update();
  ASSERT_FALSE(observer->errors.empty());
  EXPECT_NE(observer->all().find("polygon 0 has 4 vertices"), std::string::npos) << observer->all();
  EXPECT_NE(observer->all().find("vtkTriangleFilter"), std::string::npos);
  EXPECT_EQ(curvature->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(curvature->GetOutput()->GetPointData()->GetArray("AC"), nullptr);

  // A non-finite point, further down a chain: the cost filter reports, both outputs empty.
  data->GetPoints()->SetPoint(2, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  vtkNew<vtkCellArray> tris;
  const vtkIdType t0[3] = {0, 1, 2}, t1[3] = {0, 2, 3};
  tris->InsertNextCell(3, t0);
  tris->InsertNextCell(3, t1);
  data->SetPolys(tris);
  vtkNew<test::ErrorObserver> costObserver;
  vtkNew<vtkMeshWireCostFilter> cost;
  cost->AddObserver(vtkCommand::ErrorEvent, costObserver);
  cost->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, costObserver);
  cost->SetInputData(data);
  cost->Update();
  EXPECT_NE(costObserver->all().find("point 2 has a non-finite coordinate"), std::string::npos)
      << costObserver->all();
  EXPECT_EQ(cost->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(cost->GetOutput()->GetPointData()->GetArray("FeatureMask"), nullptr);
  EXPECT_EQ(cost->GetEdgeOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(cost->GetEdgeOutput()->GetCellData()->GetArray("CostForward"), nullptr);
  EXPECT_EQ(vtk::meshStateOf(cost->GetOutput()), nullptr);
}

TEST(FieldFilters, AbortExecuteCancelsWithEmptyOutput) {
  vtkNew<vtkMeshWireCostFilter> cost;
  cost->SetInputData(vtk::toPolyData(core::Mesh(bumpySphere())));
  int progressEvents = 0;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(&progressEvents);
  abort->SetCallback([](vtkObject* caller, unsigned long, void* client, void* callData) {
    ++*static_cast<int*>(client);
    // Abort once the curvature stage is done (progress 0.4).
    if (*static_cast<double*>(callData) >= 0.4)
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  });
  cost->AddObserver(vtkCommand::ProgressEvent, abort);
  cost->Update();
  EXPECT_GE(progressEvents, 2);
  EXPECT_EQ(cost->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(cost->GetOutput()->GetPointData()->GetArray("FeatureMask"), nullptr);
  EXPECT_EQ(cost->GetEdgeOutput()->GetNumberOfCells(), 0);

  // Without the abort the same filter completes.
  cost->RemoveObserver(abort);
  cost->SetAbortExecute(0);
  cost->Modified();
  cost->Update();
  EXPECT_EQ(cost->GetOutput()->GetNumberOfPoints(), 642);
  EXPECT_NE(cost->GetOutput()->GetPointData()->GetArray("FeatureMask"), nullptr);
}

// SetInputArrayToProcess: vtkCurvatures' mean curvature blurred in place of AC, a user's own
// scalar as BAC for the costs, both against core with that field imposed; a missing array is
// an error naming it; the shared upstream state is not changed by it.
TEST(FieldFilters, SelectedInputArraysReplaceTheStageTheyStandFor) {
  core::Mesh mesh(bumpySphere());
  vtkSmartPointer<vtkPolyData> data = vtk::toPolyData(mesh);
  vtkNew<vtkCurvatures> mean;
  mean->SetInputData(data);
  mean->SetCurvatureTypeToMean();
  mean->Update();
  vtkDataArray* meanValues = mean->GetOutput()->GetPointData()->GetArray("Mean_Curvature");
  ASSERT_NE(meanValues, nullptr);
  std::vector<float> meanField(static_cast<size_t>(mesh.vertexCount()));
  for (int v = 0; v < mesh.vertexCount(); ++v)
    meanField[v] = static_cast<float>(meanValues->GetTuple1(v));
  const std::vector<float> imposedAc =
      core::normalizeImposedField(meanField, mesh.vertexCount(), "mean");

  core::MeshFields expectedFields(mesh);
  expectedFields.imposeField(core::FieldStage::Curvature, imposedAc);
  const core::FieldSet& expected = expectedFields.update();
  core::MeshFields plainFields(mesh);
  const core::FieldSet& plain = plainFields.update();

  vtkNew<vtkMeshWireBlurFilter> blur;
  blur->SetInputConnection(mean->GetOutputPort());
  blur->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Mean_Curvature");
  vtkNew<vtkMeshWireCostFilter> cost;
  cost->SetInputConnection(blur->GetOutputPort());
  cost->Update();
  auto* bac = vtkFloatArray::SafeDownCast(cost->GetOutput()->GetPointData()->GetArray("BAC"));
  ASSERT_NE(bac, nullptr);
  int differ = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    EXPECT_EQ(bac->GetValue(v), expected.bac[v]) << v;
    differ += expected.bac[v] != plain.bac[v];
  }
  EXPECT_GT(differ, mesh.vertexCount() / 2);  // really another field than MeshWire's AC
  auto* wf = cost->GetEdgeOutput()->GetCellData()->GetArray("WeightForward");
  ASSERT_NE(wf, nullptr);
  for (vtkIdType cell = 0; cell < cost->GetEdgeOutput()->GetNumberOfCells(); cell += 97) {
    vtkCell* line = cost->GetEdgeOutput()->GetCell(cell);
    const core::EdgeId e =
        mesh.findEdge(static_cast<int>(line->GetPointId(0)), static_cast<int>(line->GetPointId(1)));
    EXPECT_EQ(wf->GetTuple1(cell), expected.weight[e]) << cell;
  }

  // A user's scalar straight into the cost filter as BAC (after MeshWire's own curvature:
  // the shared state keeps its AC and BAC).
  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  curvature->SetInputData(data);
  curvature->Update();
  vtkNew<vtkPolyData> withUser;
  withUser->ShallowCopy(curvature->GetOutput());
  withUser->GetInformation()->Copy(curvature->GetOutput()->GetInformation());
  vtkNew<vtkFloatArray> user;
  user->SetName("Strength");
  std::vector<float> strength(static_cast<size_t>(mesh.vertexCount()));
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    strength[v] = static_cast<float>(v % 7) - 3.0f;  // signed: read as |x| / max |x|
    user->InsertNextValue(strength[v]);
  }
  withUser->GetPointData()->AddArray(user);
  core::MeshFields userFields(mesh);
  userFields.imposeField(core::FieldStage::Blur,
                         core::normalizeImposedField(strength, mesh.vertexCount(), "s"));
  const core::FieldSet& expectedUser = userFields.update();
  vtkNew<vtkMeshWireCostFilter> userCost;
  userCost->SetInputData(withUser);
  userCost->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Strength");
  userCost->Update();
  auto* mask = vtkUnsignedCharArray::SafeDownCast(
      userCost->GetOutput()->GetPointData()->GetArray("FeatureMask"));
  ASSERT_NE(mask, nullptr);
  for (int v = 0; v < mesh.vertexCount(); ++v)
    EXPECT_EQ(mask->GetValue(v), expectedUser.featureMask[v]) << v;
  EXPECT_EQ(userCost->GetMeshBuilds(), 1);  // its own state, not the curvature filter's
  const vtk::MeshState* shared = vtk::meshStateOf(curvature->GetOutput());
  ASSERT_NE(shared, nullptr);
  EXPECT_EQ(shared->blurRuns(), 0);

  // An array the input does not have: an error naming it, empty output.
  vtkNew<test::ErrorObserver> observer;
  vtkNew<vtkMeshWireBlurFilter> missing;
  missing->AddObserver(vtkCommand::ErrorEvent, observer);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  missing->SetInputData(data);
  missing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Nope");
  missing->Update();
  EXPECT_NE(observer->all().find("'Nope'"), std::string::npos) << observer->all();
  EXPECT_EQ(missing->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(FieldFilters, MeanAndGaussAgreeWithVtkCurvatures) {
  core::Mesh mesh(bumpySphere());
  vtkSmartPointer<vtkPolyData> data = vtk::toPolyData(mesh);
  for (auto [kind, vtkType, name] :
       {std::tuple{core::CurvatureKind::Mean, VTK_CURVATURE_MEAN, "Mean_Curvature"},
        std::tuple{core::CurvatureKind::Gauss, VTK_CURVATURE_GAUSS, "Gauss_Curvature"}}) {
    SCOPED_TRACE(name);
    const std::vector<double> raw = core::rawCurvature(mesh, kind);
    vtkNew<vtkCurvatures> reference;
    reference->SetInputData(data);
    reference->SetCurvatureType(vtkType);
    reference->Update();
    vtkDataArray* values = reference->GetOutput()->GetPointData()->GetArray(name);
    ASSERT_NE(values, nullptr);
    double spread = 0;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
      const double expected = values->GetTuple1(v);
      EXPECT_NEAR(raw[v], expected, 1e-9 * std::max(1.0, std::abs(expected))) << "vertex " << v;
      spread = std::max(spread, std::abs(expected - values->GetTuple1(0)));
    }
    EXPECT_GT(spread, 0.05);  // the bumps make the comparison vertex-specific
  }
}

}  // namespace
}  // namespace meshwire
