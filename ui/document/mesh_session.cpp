// MeshSession: the mesh, its content hash and its one field cache.
#include "ui/document/mesh_session.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "core/mesh/large_array.h"
#include "core/mesh/phase_timer.h"
#include "core/smooth/closest_point.h"

namespace meshwire::ui {
namespace {

std::string fileHash(const std::string& path) {
  // Only a saved session needs the hash: at the lowest priority it waits for idle cores
  // instead of taking a tenth of a second of CPU from the open's mesh build and fields.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 19);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  uint64_t h = 1469598103934665603ULL;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<uint8_t>(buffer[static_cast<size_t>(i)]);
      h *= 1099511628211ULL;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

MeshSession::MeshSession() = default;
MeshSession::~MeshSession() = default;

void MeshSession::setMesh(core::LoadedMesh mesh) {
  meshFields_.reset();
  surface_.reset();
  fieldSet_ = nullptr;
  fieldsReady_ = false;
  meshHash_ = std::async(std::launch::async, fileHash, mesh.path).share();
  mesh_ = std::make_shared<core::LoadedMesh>(std::move(mesh));
  meshFields_ = std::make_shared<core::MeshFields>(mesh_->mesh, fieldOptions_);
  // The colour term (--color-weight) reads the scan's vertex colours, as trace does.
  if (!mesh_->vertexColors.empty()) meshFields_->setVertexColors(mesh_->vertexColors);
}

void MeshSession::setFieldOptions(const core::FieldOptions& options) {
  fieldOptions_ = options;
  if (meshFields_) {
    meshFields_->setOptions(options);
    fieldsReady_ = false;
  }
}

void MeshSession::updateFields(const core::ProgressCallback& progress) {
  if (!meshFields_) return;
  fieldsReady_ = false;
  fieldSet_ = &meshFields_->update(progress);
  // The fields' transients (the curvature's doubles, the stages' scratch) stay resident in the
  // worker's heap otherwise, under the first hover's tree and the display's arrays: on the
  // 2.4M-vertex bunny the open's peak fell from 387 to 376 bytes a vertex (medians), in 7 ms.
  core::PhaseTimer phases;
  core::releaseFreedMemory();
  phases.mark("fields: release memory");
}

bool MeshSession::publishFields() {
  if (!meshFields_ || fieldSet_ == nullptr) return false;
  fieldsReady_ = true;
  return true;
}

const std::string& MeshSession::meshHash() const {
  static const std::string none;
  return meshHash_.valid() ? meshHash_.get() : none;
}

const core::TriangleClosestPoint& MeshSession::surface() const {
  if (!surface_) surface_ = std::make_unique<core::TriangleClosestPoint>(mesh());
  return *surface_;
}

}  // namespace meshwire::ui
