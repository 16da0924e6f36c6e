// vtkMeshWireFeaturePathFilter: geometric wrapping between seeds (paper 3.4.2: scissors,
// livewire, livelane) and optional spline post-processing (3.4.3), as export-layout polylines.
#pragma once

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <memory>

#include "vtkfilters/mesh_state.h"

class vtkIdList;

// Input: a triangle mesh, ideally the output of vtkMeshWireCostFilter (its weights are reused;
// otherwise the fields are computed with default options). Input array 0 (SetInputArrayToProcess,
// default "BAC") selects the feature strength: another point array is read as |x| / max |x|
// in place of BAC, and the costs are computed from it. Seeds are MESH vertex ids, i.e. the
// input's point ids (the CLI converts file ids with LoadedMesh::toVertex). Livelane treats the
// seed list as the cursor walk (first = first seed, last = end). Output: the polylines and
// arrays of buildFeaturePolyData (one feature, FeatureId 0); MeshVertexId holds file ids when
// the input has a "FileId" point array (toPolyData(LoadedMesh) adds it), else point ids.
// Failures (bad ids, seeds in different components, non-triangle input) give vtkErrorMacro,
// an empty output and return 0.
class vtkMeshWireFeaturePathFilter : public vtkPolyDataAlgorithm {
 public:
  static vtkMeshWireFeaturePathFilter* New();
  vtkTypeMacro(vtkMeshWireFeaturePathFilter,
               vtkPolyDataAlgorithm) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireFeaturePathFilter(const vtkMeshWireFeaturePathFilter&) = delete;
  void operator=(const vtkMeshWireFeaturePathFilter&) = delete;

  // The seeds are copied; changing them marks the filter modified.
  void SetSeeds(vtkIdList* seeds);
  vtkIdList* GetSeeds();
  // A core::WrapMethod: 0 scissors, 1 livewire (default), 2 livelane.
  vtkSetClampMacro(Method, int, 0, 2);
  vtkGetMacro(Method, int);
  vtkSetMacro(Closed, bool);
  vtkGetMacro(Closed, bool);
  vtkBooleanMacro(Closed, bool);
  // A core::RefineMode: 0 none, 1 feature (default, as `trace --refine feature`): the
  // feature-cost refinement off the edge graph (ALGORITHMS.md section 8), a Kind 2 cell.
  vtkSetClampMacro(Refine, int, 0, 1);
  vtkGetMacro(Refine, int);
  // A core::RetraceMode: 0 auto (default, as `trace --retrace auto`: the second pass on meshes
  // with height noise), 1 on, 2 off.
  vtkSetClampMacro(Retrace, int, 0, 2);
  vtkGetMacro(Retrace, int);
  // Snap every seed (livelane: every cursor vertex) first, as `trace --snap` does.
  vtkSetMacro(Snap, bool);
  vtkGetMacro(Snap, bool);
  vtkBooleanMacro(Snap, bool);
  // A core::SmoothMode: 0 none (default), 1 bspline, 2 seed-spline.
  vtkSetClampMacro(SmoothMode, int, 0, 2);
  vtkGetMacro(SmoothMode, int);
  // Distance between smoothed samples, model units; 0 (default): one sample per path vertex.
  vtkSetClampMacro(SampleSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleSpacing, double);
  // Livelane window: WindowEdges * L (default 8) unless UseAbsoluteWindow, then Window.
  vtkSetClampMacro(WindowEdges, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WindowEdges, double);
  vtkSetClampMacro(Window, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Window, double);
  vtkSetMacro(UseAbsoluteWindow, bool);
  vtkGetMacro(UseAbsoluteWindow, bool);
  vtkBooleanMacro(UseAbsoluteWindow, bool);

  // How many core meshes this filter built itself (0 when the state came from upstream).
  vtkGetMacro(MeshBuilds, int);

 protected:
  vtkMeshWireFeaturePathFilter();
  ~vtkMeshWireFeaturePathFilter() override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  vtkSmartPointer<vtkIdList> Seeds;
  int Method = 1;
  bool Closed = false;
  bool Snap = false;
  int Refine = 1;
  int Retrace = 0;
  int SmoothMode = 0;
  double SampleSpacing = 0.0;
  double WindowEdges = 8.0;
  double Window = 0.0;
  bool UseAbsoluteWindow = false;
  std::shared_ptr<meshwire::vtk::MeshState> Cache;
  bool CacheIsOwn = false;
  int MeshBuilds = 0;
};
