// Stage-wise field cache and the information key that carries it down a filter chain.
#include "vtkfilters/mesh_state.h"

#include <vtkCellArray.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "core/fields/approximate_curvature.h"
#include "core/fields/curvature_blur.h"
#include "core/fields/edge_costs.h"

namespace meshwire::vtk {
namespace {

bool sameBlur(const core::BlurOptions& a, const core::BlurOptions& b) { return a == b; }
bool sameCost(const core::CostOptions& a, const core::CostOptions& b) { return a == b; }

}  // namespace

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

MeshState::MeshState(core::Mesh mesh, GeometryKey key) : mesh_(std::move(mesh)), key_(key) {}

void MeshState::report(double fraction) const {
  if (progress_ && !progress_(fraction)) throw core::Cancelled();
}

const core::FieldSet& MeshState::updateCurvature(const core::FieldOptions& options) {
  report(0.0);
  if (!curvatureDone_ || curvatureDone_->kind != options.curvature.kind) {
    fields_.ac = core::approximateCurvature(mesh_, options.curvature.kind);
    ++curvatureRuns_;
    curvatureDone_ = options.curvature;
    blurDone_.reset();
    costDone_.reset();
  }
  report(0.4);
  return fields_;
}

const core::FieldSet& MeshState::updateBlur(const core::FieldOptions& options) {
  updateCurvature(options);
  if (!blurDone_ || !sameBlur(*blurDone_, options.blur)) {
    fields_.bac = core::blurCurvature(mesh_, fields_.ac, options.blur);
    ++blurRuns_;
    blurDone_ = options.blur;
    costDone_.reset();
  }
  report(0.6);
  return fields_;
}

const core::FieldSet& MeshState::updateCosts(const core::FieldOptions& options) {
  updateBlur(options);
  if (!costDone_ || !sameCost(*costDone_, options.cost)) {
    core::storeCosts(fields_, core::computeEdgeCosts(mesh_, fields_.bac, options.cost),
                     options.cost);
    ++costRuns_;
    costDone_ = options.cost;
  }
  report(1.0);
  return fields_;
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
  if (!state || !state->State || !(state->State->key() == meshwire::vtk::geometryKey(data))) return nullptr;
  return state;
}

void vtkMeshWireFieldState::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "Stage: " << Stage << "\n";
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
