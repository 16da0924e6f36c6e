// The core mesh of one input geometry and its fields (paper 3.2-3.3: AC -> BAC -> costs),
// shared by a chain of MeshWire filters so no stage is computed twice for the same options.
#pragma once

#include <vtkObject.h>
#include <vtkType.h>

#include <functional>
#include <memory>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"

class vtkPolyData;
class vtkInformationObjectBaseKey;
class vtkDataObject;

// Spelled out: VTK 9.1's wrapper cannot parse `namespace a::b`.
namespace meshwire {
namespace vtk {

// Identity of a vtkPolyData's geometry: its point and poly containers and their MTimes.
// Filters that CopyStructure share these objects, so the key survives the whole chain; any
// edit of the points or cells changes an MTime and so the key.
struct GeometryKey {
  const void* points = nullptr;
  vtkMTimeType pointsTime = 0;
  const void* polys = nullptr;
  vtkMTimeType polysTime = 0;
  bool operator==(const GeometryKey&) const = default;
};
GeometryKey geometryKey(vtkPolyData* data);

// Stage-wise field cache over one mesh: each stage reruns only when an option it reads (or
// an earlier stage) changed, as core::MeshFields does, but a stage can be brought up to date
// without the later ones (the curvature filter needs no costs). Not thread-safe.
class MeshState {
 public:
  // A state of its own: the mesh built from a filter's input.
  MeshState(core::Mesh mesh, GeometryKey key);
  // A state over a mesh and a field cache someone else keeps (the GUI session's, through
  // vtkMeshWireMeshSource): the chain reads and extends that one cache, never a copy.
  MeshState(std::shared_ptr<const core::Mesh> mesh, std::shared_ptr<core::MeshFields> fields,
            GeometryKey key);
  MeshState(const MeshState&) = delete;
  MeshState& operator=(const MeshState&) = delete;

  const core::Mesh& mesh() const { return *mesh_; }
  const core::MeshFields& fields() const { return *fields_; }
  const GeometryKey& key() const { return key_; }

  // Progress in [0, 1] between stages; returning false throws core::Cancelled.
  void setProgress(core::ProgressCallback progress) { progress_ = std::move(progress); }
  // Up to date for `options` through `stage` (core::MeshFields decides what reruns). Eq. 5
  // itself is evaluated on demand (edgeCost()).
  const core::FieldSet& update(const core::FieldOptions& options, core::FieldStage stage);
  // A user's array in place of a stage (core::MeshFields::imposeField); empty: computed again.
  void imposeField(core::FieldStage stage, std::vector<float> values) {
    fields_->imposeField(stage, std::move(values));
  }

  // The scan's colours for the colour term (core::MeshFields::setVertexColors).
  void setVertexColors(std::vector<std::array<uint8_t, 3>> colors) {
    fields_->setVertexColors(std::move(colors));
  }

  int curvatureRuns() const { return fields_->curvatureRuns(); }
  int blurRuns() const { return fields_->blurRuns(); }
  int costRuns() const { return fields_->costRuns(); }

 private:
  std::shared_ptr<const core::Mesh> mesh_;
  GeometryKey key_;
  std::shared_ptr<core::MeshFields> fields_;
  core::ProgressCallback progress_;
};

}  // namespace vtk
}  // namespace meshwire

// Attached to a MeshWire filter's output (in its vtkInformation under KEY()): the shared state
// and the options the upstream chain used, so the next filter extends rather than recomputes.
class vtkMeshWireFieldState : public vtkObject {
 public:
  static vtkMeshWireFieldState* New();
  vtkTypeMacro(vtkMeshWireFieldState, vtkObject) void PrintSelf(ostream& os,
                                                                vtkIndent indent) override;
  vtkMeshWireFieldState(const vtkMeshWireFieldState&) = delete;
  void operator=(const vtkMeshWireFieldState&) = delete;

  static vtkInformationObjectBaseKey* KEY();
  // The state attached to `data` if its geometry key still matches, else nullptr.
  static vtkMeshWireFieldState* Find(vtkPolyData* data);

  std::shared_ptr<meshwire::vtk::MeshState> State;
  meshwire::core::FieldOptions Options;
  meshwire::core::FieldStage Stage = meshwire::core::FieldStage::Curvature;

 protected:
  vtkMeshWireFieldState() = default;
  ~vtkMeshWireFieldState() override = default;
};

namespace meshwire {
namespace vtk {

// The shared state behind a MeshWire filter's output (tests count stage runs with it).
const MeshState* meshStateOf(vtkPolyData* output);

}  // namespace vtk
}  // namespace meshwire
