// vtkMeshWireSnapper: geometric snapping (paper 3.4.1; ALGORITHMS.md section 4) for pipelines
// and Python, on the fields a MeshWire filter chain attached to its output.
#pragma once

#include <vtkObject.h>

class vtkIdList;
class vtkPolyData;

// Snap(mesh, v, trajectory): hill-climbs from point id v (a core vertex id, as the filters
// use) and returns the end vertex, filling `trajectory` (start first) if given. `mesh` should
// be the output of vtkMeshWireCostFilter (its fields and options are used); any other
// triangle mesh gets the default fields. Errors: vtkErrorMacro and -1.
class vtkMeshWireSnapper : public vtkObject {
 public:
  static vtkMeshWireSnapper* New();
  vtkTypeMacro(vtkMeshWireSnapper, vtkObject) void PrintSelf(ostream& os,
                                                             vtkIndent indent) override;
  vtkMeshWireSnapper(const vtkMeshWireSnapper&) = delete;
  void operator=(const vtkMeshWireSnapper&) = delete;

  // A core::SnapStrategy: 0 adjacent (default), 1 euclidean, 2 hops.
  vtkSetClampMacro(Strategy, int, 0, 2);
  vtkGetMacro(Strategy, int);
  // Euclidean radius in model units; 0 (default): the paper's farthest one-ring neighbour.
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  vtkSetClampMacro(Hops, int, 1, 1000);
  vtkGetMacro(Hops, int);
  // On (default): MeshWire's coarse-to-fine rule; off: the paper's climb alone.
  vtkSetMacro(CoarseToFine, bool);
  vtkGetMacro(CoarseToFine, bool);
  vtkBooleanMacro(CoarseToFine, bool);

  vtkIdType Snap(vtkPolyData* mesh, vtkIdType vertex, vtkIdList* trajectory);

 protected:
  vtkMeshWireSnapper() = default;
  ~vtkMeshWireSnapper() override = default;

  int Strategy = 0;
  double Radius = 0.0;
  int Hops = 3;
  bool CoarseToFine = true;
};
