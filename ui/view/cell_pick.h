// Picking the mesh under the cursor: a vtkCellPicker accelerated by a GridCellLocator built
// once per mesh; the picked surface point (cell + barycentric) and the cell's nearest vertex,
// which the paper snaps (Sec. 3.4).
#pragma once

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <atomic>
#include <optional>
#include <thread>

class vtkCellPicker;
class vtkPolyData;
class vtkProp3D;
class vtkRenderer;

namespace meshwire::ui {

class GridCellLocator;

struct PickResult {
  vtkIdType cellId = -1;
  std::array<double, 3> position{};  // world coordinates of the ray's hit on the surface
  vtkIdType vertexId = -1;           // the picked cell's vertex nearest to position
  std::array<double, 3> vertexPosition{};
  // A triangle cell: its point ids in cell order and the hit's barycentric weights on them
  // (1 - r - s, r, s from the picker's parametric coordinates, clamped to the triangle).
  // Other cells: ids -1.
  std::array<vtkIdType, 3> trianglePoints{-1, -1, -1};
  std::array<double, 3> barycentric{};
};

class SurfacePicker {
 public:
  SurfacePicker();
  ~SurfacePicker();
  SurfacePicker(const SurfacePicker&) = delete;
  SurfacePicker& operator=(const SurfacePicker&) = delete;

  // The mesh to pick and, optionally, the actor showing it (then only that actor is picked,
  // so markers and lines drawn over the mesh never hide it). The locator is rebuilt only when
  // the mesh, its points or its cells changed since the last build. `background`: the build
  // runs on a thread of its own (a scan's takes a few hundred ms) while the mesh is shown;
  // pick() finds nothing until it is done. The mesh's geometry must not change meanwhile
  // (its point arrays may: the fields are added to them).
  void setMesh(vtkPolyData* mesh, vtkProp3D* actor = nullptr, bool background = false);
  vtkPolyData* mesh() const;
  // False while a background build runs.
  bool ready() const { return !building_.load(); }
  // Blocks until a background build is done (scripted runs and tests pick at once).
  void waitUntilReady();

  // Display coordinates are VTK's: device pixels, origin bottom-left. Empty when the ray misses
  // the mesh.
  std::optional<PickResult> pick(int displayX, int displayY, vtkRenderer* renderer);

  // How many times the locator was built (the rebuild-once contract is tested).
  int locatorBuilds() const { return builds_; }

  vtkCellPicker* picker() const;

 private:
  bool stale() const;  // mesh_ set and non-empty
  void rebuildIfStale();
  void build(vtkPolyData* mesh);

  vtkSmartPointer<vtkCellPicker> picker_;
  vtkSmartPointer<GridCellLocator> locator_;
  vtkSmartPointer<vtkPolyData> mesh_;
  vtkSmartPointer<vtkProp3D> actor_;
  vtkMTimeType builtPointsTime_ = 0;
  vtkMTimeType builtCellsTime_ = 0;
  vtkPolyData* builtMesh_ = nullptr;
  int builds_ = 0;
  std::thread builder_;
  std::atomic<bool> building_{false};
};

}  // namespace meshwire::ui
