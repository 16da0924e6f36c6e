// The loaded mesh and its fields (paper 3.2-3.3) for the GUI: one MeshFields cache, computed
// on a worker thread, and the closest-point hierarchy the smoothing needs. Qt-free.
#pragma once

#include <future>
#include <memory>
#include <string>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"

namespace meshwire::core {
class TriangleClosestPoint;
}

namespace meshwire::ui {

class MeshSession {
 public:
  MeshSession();
  ~MeshSession();
  MeshSession(const MeshSession&) = delete;
  MeshSession& operator=(const MeshSession&) = delete;

  // Takes the mesh; the fields are not computed yet.
  void setMesh(core::LoadedMesh mesh);
  bool hasMesh() const { return mesh_ != nullptr; }
  const core::LoadedMesh& loadedMesh() const { return *mesh_; }
  const core::Mesh& mesh() const { return mesh_->mesh; }
  // The content hash recorded in sessions (FNV-1a 64 of the mesh file's bytes, hex); empty
  // when the file cannot be read. Computed on a thread of its own from setMesh on (a scan's
  // file takes a tenth of a second), waited for here.
  const std::string& meshHash() const;

  void setFieldOptions(const core::FieldOptions& options);
  const core::FieldOptions& fieldOptions() const { return fieldOptions_; }
  // Brings the fields up to date (may run on a worker thread while nothing else touches the
  // session). Throws core::Cancelled when progress returns false.
  void updateFields(const core::ProgressCallback& progress = {});
  // On the GUI thread after updateFields returned: the fields become readable. False when
  // there is nothing to publish.
  bool publishFields();
  bool fieldsReady() const { return fieldsReady_; }
  const core::FieldSet& fields() const { return *fieldSet_; }
  const core::MeshFields* meshFields() const { return meshFields_.get(); }
  // The mesh and its one field cache, for the display's filter chain (vtkMeshWireMeshSource):
  // it reads the fields computed here instead of computing or copying its own.
  std::shared_ptr<const core::LoadedMesh> sharedMesh() const { return mesh_; }
  std::shared_ptr<core::MeshFields> sharedFields() const { return meshFields_; }
  // Built at first use, once per mesh.
  const core::TriangleClosestPoint& surface() const;
  bool surfaceBuilt() const { return surface_ != nullptr; }

 private:
  std::shared_ptr<core::LoadedMesh> mesh_;
  mutable std::shared_future<std::string> meshHash_;
  core::FieldOptions fieldOptions_;
  std::shared_ptr<core::MeshFields> meshFields_;
  const core::FieldSet* fieldSet_ = nullptr;
  bool fieldsReady_ = false;
  mutable std::unique_ptr<core::TriangleClosestPoint> surface_;
};

}  // namespace meshwire::ui
