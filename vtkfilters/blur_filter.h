// vtkMeshWireBlurFilter: blurred curvature BAC (paper 3.2.1, eq. 4, Table 1; ALGORITHMS.md
// section 2) as the point array "BAC". Uses the AC of an upstream curvature filter if any.
#pragma once

#include "vtkfilters/field_filter.h"

class vtkMeshWireBlurFilter : public vtkMeshWireFieldFilter {
 public:
  static vtkMeshWireBlurFilter* New();
  vtkTypeMacro(vtkMeshWireBlurFilter,
               vtkMeshWireFieldFilter) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireBlurFilter(const vtkMeshWireBlurFilter&) = delete;
  void operator=(const vtkMeshWireBlurFilter&) = delete;

  // A core::BlurMode: 0 normalized (default), 1 paper, 2 none.
  vtkSetClampMacro(BlurMode, int, 0, 2);
  vtkGetMacro(BlurMode, int);
  void SetBlurMode(meshwire::core::BlurMode mode) { SetBlurMode(static_cast<int>(mode)); }
  // n of the n-ring (default 1).
  vtkSetClampMacro(Rings, int, 1, 64);
  vtkGetMacro(Rings, int);
  // Used only when UseTableSigma is off (units of L in normalized mode, model units in paper).
  vtkSetClampMacro(Sigma, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(Sigma, double);
  // On (default): Table 1's sigma by neighbourhood size.
  vtkSetMacro(UseTableSigma, bool);
  vtkGetMacro(UseTableSigma, bool);
  vtkBooleanMacro(UseTableSigma, bool);

 protected:
  vtkMeshWireBlurFilter();
  ~vtkMeshWireBlurFilter() override = default;
  void ApplyOptions(meshwire::core::FieldOptions& options) const override;
  meshwire::core::FieldStage Stage() const override { return meshwire::core::FieldStage::Blur; }
  std::string InputField() const override { return "AC"; }
  void Execute(meshwire::vtk::MeshState& state, const meshwire::core::FieldOptions& options,
               vtkPolyData* input, vtkPolyData* output,
               vtkInformationVector* outputVector) override;

  int BlurMode = 0;
  int Rings = 1;
  double Sigma = 1.0;
  bool UseTableSigma = true;
};
