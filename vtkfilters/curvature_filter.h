// vtkMeshWireCurvatureFilter: approximate curvature AC (paper 3.2, eq. 1-3; ALGORITHMS.md
// section 1) as the point array "AC" (normalised to [0, 1], vtkFloatArray).
#pragma once

#include "vtkfilters/field_filter.h"

class vtkMeshWireCurvatureFilter : public vtkMeshWireFieldFilter {
 public:
  static vtkMeshWireCurvatureFilter* New();
  vtkTypeMacro(vtkMeshWireCurvatureFilter,
               vtkMeshWireFieldFilter) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireCurvatureFilter(const vtkMeshWireCurvatureFilter&) = delete;
  void operator=(const vtkMeshWireCurvatureFilter&) = delete;

  // A core::CurvatureKind: 0 normal (default), 1 circle, 2 circle-paper, 3 mean, 4 gauss.
  vtkSetClampMacro(CurvatureKind, int, 0, 4);
  vtkGetMacro(CurvatureKind, int);
  void SetCurvatureKind(meshwire::core::CurvatureKind kind) {
    SetCurvatureKind(static_cast<int>(kind));
  }

 protected:
  vtkMeshWireCurvatureFilter() = default;
  ~vtkMeshWireCurvatureFilter() override = default;
  void ApplyOptions(meshwire::core::FieldOptions& options) const override;
  int Stage() const override { return 1; }
  void Execute(meshwire::vtk::MeshState& state, const meshwire::core::FieldOptions& options,
               vtkPolyData* input, vtkPolyData* output,
               vtkInformationVector* outputVector) override;

  int CurvatureKind = 0;
};
