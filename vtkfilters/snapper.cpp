// Snapping on a filter chain's shared state: the same core::snapVertex and fields as
// `meshwire-cli snap`, the snap guide field derived from the state's AC.
#include "vtkfilters/snapper.h"

#include <vtkIdList.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <memory>

#include "core/fields/snap_guide.h"
#include "core/wrap/snapping.h"
#include "vtkfilters/mesh_state.h"
#include "vtkfilters/polydata_convert.h"

// A global class for VTK's Python wrapper, as the filters.
namespace core = meshwire::core;
using namespace meshwire::vtk;

vtkStandardNewMacro(vtkMeshWireSnapper);

void vtkMeshWireSnapper::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "Strategy: " << Strategy << "\n";
  os << indent << "Radius: " << Radius << "\n";
  os << indent << "Hops: " << Hops << "\n";
  os << indent << "CoarseToFine: " << CoarseToFine << "\n";
}

vtkIdType vtkMeshWireSnapper::Snap(vtkPolyData* mesh, vtkIdType vertex, vtkIdList* trajectory) {
  if (trajectory) trajectory->Reset();
  if (!mesh) {
    vtkErrorMacro(<< "no mesh");
    return -1;
  }
  try {
    std::shared_ptr<MeshState> state;
    core::FieldOptions options;
    if (vtkMeshWireFieldState* upstream = vtkMeshWireFieldState::Find(mesh)) {
      state = upstream->State;
      options = upstream->Options;
    } else {
      state = std::make_shared<MeshState>(toCoreMesh(mesh), geometryKey(mesh));
    }
    if (vertex < 0 || vertex >= state->mesh().vertexCount()) {
      vtkErrorMacro(<< "vertex " << vertex << " is not in the mesh (" << state->mesh().vertexCount()
                    << " vertices)");
      return -1;
    }
    // A copy with the guide field, which the stage cache does not keep.
    core::FieldSet fields = state->update(options, core::FieldStage::Costs);
    if (CoarseToFine) fields.snapGuide = core::snapGuideField(state->mesh(), fields.ac);
    core::SnapOptions snap;
    snap.strategy = static_cast<core::SnapStrategy>(Strategy);
    if (Radius > 0) snap.radius = Radius;
    snap.hops = Hops;
    snap.coarseToFine = CoarseToFine;
    const core::SnapResult result =
        core::snapVertex(state->mesh(), fields, static_cast<core::VertexId>(vertex), snap);
    if (trajectory)
      for (core::VertexId v : result.trajectory) trajectory->InsertNextId(v);
    return result.end;
  } catch (const std::exception& e) {
    vtkErrorMacro(<< "snap failed: " << e.what());
    return -1;
  }
}
