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
  MeshState(core::Mesh mesh, GeometryKey key);
  MeshState(const MeshState&) = delete;
  MeshState& operator=(const MeshState&) = delete;

  const core::Mesh& mesh() const { return mesh_; }
  const GeometryKey& key() const { return key_; }

  // Progress in [0, 1] between stages; returning false throws core::Cancelled.
  void setProgress(core::ProgressCallback progress) { progress_ = std::move(progress); }
  // Up to date for `options` through the named stage; the returned set has valid ac (1),
  // + bac (2), + featureMask, weight (3). Eq. 5 itself is evaluated on demand (edgeCost()).
  const core::FieldSet& updateCurvature(const core::FieldOptions& options);
  const core::FieldSet& updateBlur(const core::FieldOptions& options);
  const core::FieldSet& updateCosts(const core::FieldOptions& options);
  const core::FieldSet& fields() const { return fields_; }

  int curvatureRuns() const { return curvatureRuns_; }
  int blurRuns() const { return blurRuns_; }
  int costRuns() const { return costRuns_; }

 private:
  void report(double fraction) const;
  core::Mesh mesh_;
  GeometryKey key_;
  core::FieldSet fields_;
  std::optional<core::CurvatureOptions> curvatureDone_;
  std::optional<core::BlurOptions> blurDone_;
  std::optional<core::CostOptions> costDone_;
  core::ProgressCallback progress_;
  int curvatureRuns_ = 0, blurRuns_ = 0, costRuns_ = 0;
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
  int Stage = 0;  // 1 curvature, 2 blur, 3 costs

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
