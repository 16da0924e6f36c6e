#include "ui/view/cell_pick.h"

#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkMath.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProp3D.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <limits>

#include "ui/view/grid_cell_locator.h"

namespace meshwire::ui {

namespace {

vtkMTimeType cellsTime(vtkPolyData* mesh) {
  vtkMTimeType t = 0;
  for (vtkCellArray* cells :
       {mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips()}) {
    if (cells != nullptr && cells->GetMTime() > t) {
      t = cells->GetMTime();
    }
  }
  return t;
}

// Cell ids are polygon ids: the cell array answers without vtkPolyData's cell map.
bool polygonsOnly(vtkPolyData* mesh) {
  for (vtkCellArray* other : {mesh->GetVerts(), mesh->GetLines(), mesh->GetStrips()})
    if (other != nullptr && other->GetNumberOfCells() > 0) return false;
  return mesh->GetPolys() != nullptr;
}

}  // namespace

SurfacePicker::SurfacePicker()
    : picker_(vtkSmartPointer<vtkCellPicker>::New()),
      locator_(vtkSmartPointer<GridCellLocator>::New()) {
  // A pick is exact to the triangle; the tolerance only matters for lines and vertices.
  picker_->SetTolerance(1e-6);
  picker_->AddLocator(locator_);
}

SurfacePicker::~SurfacePicker() { waitUntilReady(); }

void SurfacePicker::waitUntilReady() {
  if (builder_.joinable()) builder_.join();
}

void SurfacePicker::setMesh(vtkPolyData* mesh, vtkProp3D* actor, bool background) {
  waitUntilReady();  // a build still running reads the previous mesh
  mesh_ = mesh;
  actor_ = actor;
  picker_->InitializePickList();
  if (actor != nullptr) {
    picker_->AddPickList(actor);
    picker_->PickFromListOn();
  } else {
    picker_->PickFromListOff();
  }
  if (!background || mesh == nullptr || mesh->GetNumberOfCells() == 0 || !stale()) {
    rebuildIfStale();
    return;
  }
  // What the build would compute lazily and the renderer reads too (the bounds) is computed
  // here first, so the two threads only read the geometry. A mesh of polygons alone needs no
  // cell map (8 bytes a cell): the locator and pick() read its cell array; others get one.
  double bounds[6];
  mesh->GetBounds(bounds);
  if (!polygonsOnly(mesh)) mesh->BuildCells();
  building_ = true;
  builder_ = std::thread([this, keep = vtkSmartPointer<vtkPolyData>(mesh)] {
    build(keep);
    building_ = false;
  });
}

vtkPolyData* SurfacePicker::mesh() const { return mesh_; }
vtkCellPicker* SurfacePicker::picker() const { return picker_; }

bool SurfacePicker::stale() const {
  const vtkMTimeType pointsTime =
      mesh_->GetPoints() != nullptr ? mesh_->GetPoints()->GetMTime() : 0;
  return !(builtMesh_ == mesh_.Get() && pointsTime == builtPointsTime_ &&
           cellsTime(mesh_) == builtCellsTime_);
}

void SurfacePicker::rebuildIfStale() {
  if (mesh_ == nullptr || mesh_->GetNumberOfCells() == 0 || !stale()) {
    return;
  }
  build(mesh_);
}

void SurfacePicker::build(vtkPolyData* mesh) {
  locator_->SetDataSet(mesh);
  locator_->BuildLocator();
  builtMesh_ = mesh;
  builtPointsTime_ = mesh->GetPoints() != nullptr ? mesh->GetPoints()->GetMTime() : 0;
  builtCellsTime_ = cellsTime(mesh);
  ++builds_;
}

std::optional<PickResult> SurfacePicker::pick(int displayX, int displayY, vtkRenderer* renderer) {
  if (mesh_ == nullptr || renderer == nullptr || mesh_->GetNumberOfCells() == 0 ||
      building_.load()) {
    return std::nullopt;
  }
  waitUntilReady();  // the build is done: collect its thread
  rebuildIfStale();
  if (picker_->Pick(displayX, displayY, 0.0, renderer) == 0) {
    return std::nullopt;
  }
  // Another prop (without a pick list) may have been hit: only the mesh counts.
  if (picker_->GetDataSet() != mesh_.Get() || picker_->GetCellId() < 0) {
    return std::nullopt;
  }
  PickResult result;
  result.cellId = picker_->GetCellId();
  picker_->GetPickPosition(result.position.data());

  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  if (polygonsOnly(mesh_))
    mesh_->GetPolys()->GetCellAtId(result.cellId, npts, ids);
  else
    mesh_->GetCellPoints(result.cellId, npts, ids);
  double best = std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < npts; ++i) {
    double p[3];
    mesh_->GetPoint(ids[i], p);
    const double d = vtkMath::Distance2BetweenPoints(p, result.position.data());
    if (d < best) {
      best = d;
      result.vertexId = ids[i];
      result.vertexPosition = {p[0], p[1], p[2]};
    }
  }
  if (result.vertexId < 0) {
    return std::nullopt;
  }
  if (npts == 3) {
    double pcoords[3];
    picker_->GetPCoords(pcoords);
    std::array<double, 3> w{1.0 - pcoords[0] - pcoords[1], pcoords[0], pcoords[1]};
    double sum = 0.0;
    for (double& x : w) {
      x = std::clamp(x, 0.0, 1.0);  // a hit on an edge may round just outside
      sum += x;
    }
    if (sum > 0.0) {
      for (int k = 0; k < 3; ++k) {
        result.trianglePoints[static_cast<size_t>(k)] = ids[k];
        result.barycentric[static_cast<size_t>(k)] = w[static_cast<size_t>(k)] / sum;
      }
    }
  }
  return result;
}

}  // namespace meshwire::ui
