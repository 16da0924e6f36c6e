// Picking the mesh under the cursor: a vtkCellPicker accelerated by a vtkStaticCellLocator built
// once per mesh; the picked surface point (cell + barycentric) and the cell's nearest vertex,
// which the paper snaps (Sec. 3.4).
#pragma once

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <optional>

class vtkCellPicker;
class vtkPolyData;
class vtkProp3D;
class vtkRenderer;
class vtkStaticCellLocator;

namespace meshwire::ui {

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
  // the mesh, its points or its cells changed since the last build.
  void setMesh(vtkPolyData* mesh, vtkProp3D* actor = nullptr);
  vtkPolyData* mesh() const;

  // Display coordinates are VTK's: device pixels, origin bottom-left. Empty when the ray misses
  // the mesh.
  std::optional<PickResult> pick(int displayX, int displayY, vtkRenderer* renderer);

  // How many times the locator was built (the rebuild-once contract is tested).
  int locatorBuilds() const { return builds_; }

  vtkCellPicker* picker() const;

 private:
  void rebuildIfStale();

  vtkSmartPointer<vtkCellPicker> picker_;
  vtkSmartPointer<vtkStaticCellLocator> locator_;
  vtkSmartPointer<vtkPolyData> mesh_;
  vtkSmartPointer<vtkProp3D> actor_;
  vtkMTimeType builtPointsTime_ = 0;
  vtkMTimeType builtCellsTime_ = 0;
  vtkPolyData* builtMesh_ = nullptr;
  int builds_ = 0;
};

}  // namespace meshwire::ui
