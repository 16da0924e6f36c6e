// Common base of the MeshWire field filters (paper 3.2-3.3 as VTK pipeline stages): finds or
// builds the shared MeshState, runs one stage, copies the input and adds named arrays.
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <string>

#include "vtkfilters/mesh_state.h"

// RequestData never lets an exception out: on any failure the outputs are emptied,
// vtkErrorMacro names the problem and it returns 0. AbortExecute cancels between stages
// (outputs empty, returns 1, no error). An empty input gives empty outputs.
// Input: triangles only (run vtkTriangleFilter first); point ids are the core vertex ids.
// Input array 0 (SetInputArrayToProcess) selects the field a stage reads: the blur filter's
// curvature (default "AC"), the cost filter's blurred curvature (default "BAC"). Any other
// point array (vtkCurvatures' Mean_Curvature, a user's own scalar) is read as |x| / max |x|
// in place of MeshWire's own stage, on a state of this filter's own (selected_field.h).
class vtkMeshWireFieldFilter : public vtkPolyDataAlgorithm {
 public:
  vtkTypeMacro(vtkMeshWireFieldFilter,
               vtkPolyDataAlgorithm) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireFieldFilter(const vtkMeshWireFieldFilter&) = delete;
  void operator=(const vtkMeshWireFieldFilter&) = delete;

  // How many core meshes this filter built from its input (0 when the state came from
  // upstream or the input did not change); for tests of the caching.
  vtkGetMacro(MeshBuilds, int);

 protected:
  vtkMeshWireFieldFilter() = default;
  ~vtkMeshWireFieldFilter() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  // Puts this filter's parameters into `options` (upstream options already there).
  virtual void ApplyOptions(meshwire::core::FieldOptions& options) const = 0;
  // The stage this filter brings the shared fields to.
  virtual meshwire::core::FieldStage Stage() const = 0;
  // Runs the stage and adds this filter's arrays to `output` (a copy of the input) and to
  // any further output ports.
  virtual void Execute(meshwire::vtk::MeshState& state, const meshwire::core::FieldOptions& options,
                       vtkPolyData* input, vtkPolyData* output,
                       vtkInformationVector* outputVector) = 0;

  // MeshWire's own name of the array this stage reads ("" for none: the curvature filter).
  virtual std::string InputField() const { return ""; }

  std::shared_ptr<meshwire::vtk::MeshState> Cache;
  bool CacheIsOwn = false;
  int MeshBuilds = 0;
};
