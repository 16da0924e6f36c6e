// Stage-wise field cache and the information key that carries it down a filter chain.
#include "vtkfilters/mesh_state.h"

#include <vtkCellArray.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "core/mesh/errors.h"

namespace meshwire::vtk {

GeometryKey geometryKey(vtkPolyData* data) {
  GeometryKey key;
  if (vtkPoints* points = data->GetPoints()) {
    key.points = points;
    key.pointsTime = std::max(points->GetMTime(), points->GetData()->GetMTime());
  }
  if (vtkCellArray* polys = data->GetPolys()) {
    key.polys = polys;
    key.polysTime = polys->GetMTime();
  }
  return key;
}

MeshState::MeshState(core::Mesh mesh, GeometryKey key)
    : mesh_(std::make_shared<const core::Mesh>(std::move(mesh))),
      key_(key),
      fields_(std::make_shared<core::MeshFields>(*mesh_)) {}

MeshState::MeshState(std::shared_ptr<const core::Mesh> mesh,
                     std::shared_ptr<core::MeshFields> fields, GeometryKey key)
    : mesh_(std::move(mesh)), key_(key), fields_(std::move(fields)) {
  if (!mesh_ || !fields_ || &fields_->mesh() != mesh_.get())
    throw core::InvalidArgument("MeshState: the fields must be those of the mesh");
}

const core::FieldSet& MeshState::update(const core::FieldOptions& options, core::FieldStage stage) {
  fields_->setOptions(options);
  return fields_->update(stage, progress_);
}

}  // namespace meshwire::vtk

// vtkMeshWireFieldState is global, as the other VTK classes of this layer.
vtkStandardNewMacro(vtkMeshWireFieldState);

vtkInformationObjectBaseKey* vtkMeshWireFieldState::KEY() {
  static vtkInformationObjectBaseKey* key =
      new vtkInformationObjectBaseKey("MESHWIRE_FIELD_STATE", "vtkMeshWireFieldState");
  return key;
}

vtkMeshWireFieldState* vtkMeshWireFieldState::Find(vtkPolyData* data) {
  if (!data || !data->GetInformation()) return nullptr;
  auto* state = vtkMeshWireFieldState::SafeDownCast(data->GetInformation()->Get(KEY()));
  if (!state || !state->State || !(state->State->key() == meshwire::vtk::geometryKey(data)))
    return nullptr;
  return state;
}

void vtkMeshWireFieldState::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "Stage: " << static_cast<int>(Stage) << "\n";
  os << indent << "Curvature: " << meshwire::core::toString(Options.curvature.kind) << "\n";
  os << indent << "Blur: " << meshwire::core::toString(Options.blur.mode) << "\n";
  os << indent << "Cost: " << meshwire::core::toString(Options.cost.mode) << "\n";
  os << indent << "Vertices: " << (State ? State->mesh().vertexCount() : 0) << "\n";
}

namespace meshwire::vtk {

const MeshState* meshStateOf(vtkPolyData* output) {
  vtkMeshWireFieldState* state = vtkMeshWireFieldState::Find(output);
  return state ? state->State.get() : nullptr;
}

}  // namespace meshwire::vtk
