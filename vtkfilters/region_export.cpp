// Region export: compacts the selected triangles' vertices and writes them atomically.
#include "vtkfilters/region_export.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <unordered_map>

#include "core/mesh/errors.h"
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

void writeRegion(const std::string& path, const core::LoadedMesh& mesh,
                 const core::FeatureRegion& region) {
  if (!region.ok()) throw core::InvalidArgument("region: " + region.error);
  if (!region.cut) return writeRegion(path, mesh, region.triangles);
  const core::CurveCutResult& cut = *region.cut;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> fileIds;
  fileIds->SetName("FileId");
  for (size_t i = 0; i < cut.geometry.points.size(); ++i) {
    const core::Vec3& p = cut.geometry.points[i];
    points->InsertNextPoint(p.x(), p.y(), p.z());
    // A point the cut added is no vertex of the file: -1, as no file id is negative.
    const int v = cut.sourceVertex[i];
    fileIds->InsertNextValue(v >= 0 ? mesh.toFileId(v) : -1);
  }
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdTypeArray> faceIds;
  faceIds->SetName("FaceId");
  for (size_t f = 0; f < cut.geometry.triangles.size(); ++f) {
    const core::Triangle& t = cut.geometry.triangles[f];
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
    faceIds->InsertNextValue(cut.sourceTriangle[f]);
  }
  vtkNew<vtkPolyData> output;
  output->SetPoints(points);
  output->SetPolys(cells);
  output->GetPointData()->AddArray(fileIds);
  output->GetCellData()->AddArray(faceIds);
  addVersionFieldData(output->GetFieldData());
  writePolyDataAtomically(path, output);
}

}  // namespace meshwire::vtk
