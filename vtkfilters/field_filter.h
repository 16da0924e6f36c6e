// Common base of the MeshWire field filters (paper 3.2-3.3 as VTK pipeline stages): finds or
// builds the shared MeshState, runs one stage, copies the input and adds named arrays.
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include <memory>

#include "vtkfilters/mesh_state.h"

// RequestData never lets an exception out: on any failure the outputs are emptied,
// vtkErrorMacro names the problem and it returns 0. AbortExecute cancels between stages
// (outputs empty, returns 1, no error). An empty input gives empty outputs.
// Input: triangles only (run vtkTriangleFilter first); point ids are the core vertex ids.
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
  // 1 curvature, 2 blur, 3 costs.
  virtual int Stage() const = 0;
  // Runs the stage and adds this filter's arrays to `output` (a copy of the input) and to
  // any further output ports.
  virtual void Execute(meshwire::vtk::MeshState& state, const meshwire::core::FieldOptions& options,
                       vtkPolyData* input, vtkPolyData* output,
                       vtkInformationVector* outputVector) = 0;

  // The state for `input`: upstream's if attached and current, else this filter's own cache,
  // else a new one built from the input.
  std::shared_ptr<meshwire::vtk::MeshState> StateFor(vtkPolyData* input,
                                                     meshwire::core::FieldOptions& options);

  std::shared_ptr<meshwire::vtk::MeshState> Cache;
  int MeshBuilds = 0;
};
