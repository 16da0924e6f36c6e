// vtkMeshWireCostFilter: the eq. 5 costs and wrapping weights (paper 3.3; ALGORITHMS.md
// section 3). Port 0: the mesh + point array "FeatureMask" (fz, uchar). Port 1: the mesh edges
// as lines (each undirected edge once, u < v, in CSR order of u) with cell arrays
// "CostForward"/"CostBackward" (cost(u, v) / cost(v, u)) and "WeightForward"/"WeightBackward".
#pragma once

#include "vtkfilters/field_filter.h"

class vtkMeshWireCostFilter : public vtkMeshWireFieldFilter {
 public:
  static vtkMeshWireCostFilter* New();
  vtkTypeMacro(vtkMeshWireCostFilter,
               vtkMeshWireFieldFilter) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireCostFilter(const vtkMeshWireCostFilter&) = delete;
  void operator=(const vtkMeshWireCostFilter&) = delete;

  // eq. 5 weights (defaults 0.43, 0.43, 0.14) and the fz threshold (0.75).
  vtkSetClampMacro(Wz, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Wz, double);
  vtkSetClampMacro(Wd, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Wd, double);
  vtkSetClampMacro(Wg, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Wg, double);
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  // A core::CostMode: 0 default, 1 paper, 2 length, 3 edge-bac, 4 robust, 5 scaled,
  // 6 scaled-robust, 7 aniso, 8 multiscale, 9 peak (the CLI's --cost names, in that order).
  vtkSetClampMacro(CostMode, int, 0, static_cast<int>(meshwire::core::CostMode::Peak));
  vtkGetMacro(CostMode, int);
  void SetCostMode(meshwire::core::CostMode mode) { SetCostMode(static_cast<int>(mode)); }
  // The edge-length term lambda; used only when UseModeLengthWeight is off.
  vtkSetClampMacro(LengthWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LengthWeight, double);
  // On (default): the cost mode's own length weight.
  vtkSetMacro(UseModeLengthWeight, bool);
  vtkGetMacro(UseModeLengthWeight, bool);
  vtkBooleanMacro(UseModeLengthWeight, bool);

  // Attraction to painted lines (--color-weight; needs the "RGB" colours of the mesh source
  // upstream), 0 = off.
  vtkSetClampMacro(ColorWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ColorWeight, double);
  // On (default): port 1 holds the edges with their costs. Off: port 1 stays empty, for a
  // display that needs only port 0 (the edges of a 2.4M-vertex scan take about 200 MB).
  vtkSetMacro(GenerateEdges, bool);
  vtkGetMacro(GenerateEdges, bool);
  vtkBooleanMacro(GenerateEdges, bool);

  // The edge lines of port 1.
  vtkPolyData* GetEdgeOutput();

 protected:
  vtkMeshWireCostFilter();
  ~vtkMeshWireCostFilter() override = default;
  void ApplyOptions(meshwire::core::FieldOptions& options) const override;
  meshwire::core::FieldStage Stage() const override { return meshwire::core::FieldStage::Costs; }
  std::string InputField() const override { return "BAC"; }
  void Execute(meshwire::vtk::MeshState& state, const meshwire::core::FieldOptions& options,
               vtkPolyData* input, vtkPolyData* output,
               vtkInformationVector* outputVector) override;

  double Wz = 0.43, Wd = 0.43, Wg = 0.14, Threshold = 0.75;
  int CostMode = 0;
  double LengthWeight = 0.0;
  bool UseModeLengthWeight = true;
  double ColorWeight = 0.0;
  bool GenerateEdges = true;
};
