// Region export: compacts the selected triangles' vertices and writes them atomically.
#include "vtkfilters/region_export.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <unordered_map>

#include "vtkfilters/feature_export.h"

namespace meshwire::vtk {

void writeRegion(const std::string& path, const core::LoadedMesh& mesh,
                 const std::vector<int>& triangles) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> fileIds;
  fileIds->SetName("FileId");
  vtkNew<vtkCellArray> cells;
  std::unordered_map<int, vtkIdType> local;
  for (int f : triangles) {
    vtkIdType ids[3];
    const core::Triangle& t = mesh.mesh.triangle(f);
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = local.emplace(t[k], points->GetNumberOfPoints());
      if (inserted) {
        const core::Vec3& p = mesh.mesh.point(t[k]);
        points->InsertNextPoint(p.x(), p.y(), p.z());
        fileIds->InsertNextValue(mesh.toFileId(t[k]));
      }
      ids[k] = it->second;
    }
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> region;
  region->SetPoints(points);
  region->SetPolys(cells);
  region->GetPointData()->AddArray(fileIds);
  addVersionFieldData(region->GetFieldData());
  writePolyDataAtomically(path, region);
}

}  // namespace meshwire::vtk
