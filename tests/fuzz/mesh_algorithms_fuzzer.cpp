// libFuzzer target: fields (paper 3.2-3.3), snapping (3.4.1), wrapping with all three methods
// and LivePath edits (3.4.2) and smoothing (3.4.3) on small decoded meshes.
// Invariants broken = __builtin_trap(), so libFuzzer keeps the input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

#include "core/feature/feature_tracer.h"
#include "core/fields/edge_costs.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/errors.h"
#include "core/mesh/mesh.h"
#include "core/wrap/live_path.h"
#include "core/wrap/snapping.h"
#include "tests/fuzz/fuzz_mesh_decoder.h"

namespace meshwire::fuzz {
namespace {

using core::VertexId;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

void requireWalk(const core::Mesh& mesh, const std::vector<VertexId>& path) {
  for (size_t i = 0; i + 1 < path.size(); ++i) require(mesh.findEdge(path[i], path[i + 1]) >= 0);
}

bool connected(const core::Mesh& mesh, const std::vector<VertexId>& vertices) {
  for (VertexId v : vertices)
    if (mesh.isIsolatedVertex(v) || mesh.componentOf(v) != mesh.componentOf(vertices[0]))
      return false;
  return true;
}

void checkFields(const core::Mesh& mesh, const core::FieldSet& f) {
  require(f.ac.size() == static_cast<size_t>(mesh.vertexCount()));
  require(f.bac.size() == f.ac.size() && f.featureMask.size() == f.ac.size());
  require(f.weight.size() == static_cast<size_t>(mesh.directedEdgeCount()));
  for (float a : f.ac) require(std::isfinite(a) && a >= 0.0f && a <= 1.0f);
  for (float b : f.bac) require(std::isfinite(b));
  for (float w : f.weight) require(std::isfinite(w) && w >= 0.0f);
  // eq. 5 is evaluated where read now (FieldSet::cost stays empty): check every edge's value.
  for (float c : core::edgeCostArray(mesh, f)) require(std::isfinite(c));
}

void checkSnap(const core::Mesh& mesh, const core::FieldSet& f, VertexId start,
               const core::SnapOptions& options) {
  const core::SnapResult r = core::snapVertex(mesh, f, start, options);
  require(r.start == start && !r.trajectory.empty());
  require(r.trajectory.front() == start && r.trajectory.back() == r.end);
  require(r.moves == static_cast<int>(r.trajectory.size()) - 1);
  // Coarse-to-fine: first a one-ring climb on snapGuide, then the paper's climb on F, each
  // strictly increasing (so the snap ends). The longest guide-climbing prefix is a safe split.
  size_t k = 0;
  if (options.coarseToFine && f.snapGuide.size() == f.bac.size())
    while (k + 1 < r.trajectory.size() &&
           mesh.findEdge(r.trajectory[k], r.trajectory[k + 1]) >= 0 &&
           f.snapGuide[r.trajectory[k + 1]] > f.snapGuide[r.trajectory[k]])
      ++k;
  for (size_t i = k; i + 1 < r.trajectory.size(); ++i)
    require(f.potential(r.trajectory[i + 1]) > f.potential(r.trajectory[i]));
}

void checkTrace(const core::Mesh& mesh, const core::FieldSet& f, const FuzzCase& c) {
  core::FeatureTracer tracer(mesh, f, c.request);
  core::TracedFeature feature;
  try {
    feature = tracer.trace(c.vertices);
  } catch (const core::InvalidArgument&) {
    // Only a smoothing request the path cannot satisfy may refuse: a closed loop over fewer
    // than three distinct vertices (the CLI reports it as a usage error).
    core::FeatureRequest plain = c.request;
    plain.smooth.mode = core::SmoothMode::None;
    core::FeatureTracer unsmoothed(mesh, f, plain);
    const core::TracedFeature raw = unsmoothed.trace(c.vertices);
    const std::set<VertexId> distinct(raw.trace.vertexPath.begin(), raw.trace.vertexPath.end());
    require(raw.trace.found && raw.trace.closed && distinct.size() < 3);
    return;
  }
  const std::vector<VertexId> used = feature.snappedFrom.empty() ? c.vertices : [&] {
    std::vector<VertexId> snapped;
    for (VertexId v : c.vertices)
      snapped.push_back(core::snapVertex(mesh, f, v, c.request.snapOptions).end);
    return snapped;
  }();
  const core::TraceResult& t = feature.trace;
  if (!t.found) {
    require(!t.noPathReason.empty());
    if (t.reason == core::NoPathReason::DifferentComponent) require(!connected(mesh, used));
    // Scissors and livewire find a path whenever the seeds share a component, except for a
    // loop whose seeds are all one vertex (nothing to close).
    if (c.request.method != core::WrapMethod::Livelane && connected(mesh, used))
      require(c.request.closed && t.reason == core::NoPathReason::TooFewSeeds);
    return;
  }
  require(!t.vertexPath.empty() && t.vertexPath.front() == used.front());
  requireWalk(mesh, t.vertexPath);
  require(std::isfinite(t.length) && t.length >= 0.0);
  require(std::abs(t.length - core::pathLength(mesh, t.vertexPath)) <= 1e-9 * (1.0 + t.length));
  if (feature.smoothed) {
    const core::SmoothedCurve& s = *feature.smoothed;
    require(!s.points.empty() && std::isfinite(s.length));
    require(s.meshVertex.size() == s.points.size() && s.triangle.size() == s.points.size());
    for (const core::Vec3& p : s.points) require(p.allFinite());
  }
}

void checkLivePath(const core::Mesh& mesh, const core::FieldSet& f, const FuzzCase& c) {
  core::LivePathOptions options;
  options.method = c.request.method;
  core::LivePath live(mesh, f.weight, options);
  const int nv = mesh.vertexCount();
  for (uint8_t op : c.liveOps) {
    const VertexId v = (op >> 3) % nv;
    const int index = (op >> 3) % 4;
    switch (op % 8) {
      case 0:
        live.start(v);
        break;
      case 1:
        if (auto path = live.hover(v)) {
          require(!path->empty() && path->back() == v);
          requireWalk(mesh, *path);
        }
        break;
      case 2:
        live.commit();
        break;
      case 3:
        live.undoLastSeed();
        break;
      case 4:
        live.closeLoop();
        break;
      case 5:
        live.finish();
        break;
      case 6:
        live.moveSeed(index, v);
        break;
      default:
        live.deleteSeed(index);
        break;
    }
    require(live.segments().size() + 1 >= live.seeds().size() || live.seeds().empty());
    requireWalk(mesh, live.featurePath());
  }
}

}  // namespace

int fuzzMeshAlgorithms(const uint8_t* data, size_t size) {
  FuzzCase c = decodeFuzzCase(data, size);
  if (c.geometry.triangles.empty()) return 0;  // every reader rejects such a mesh
  const core::Mesh mesh(std::move(c.geometry));
  core::MeshFields fields(mesh, c.fields);
  const core::FieldSet& f = fields.update();
  checkFields(mesh, f);
  for (VertexId v : c.vertices) checkSnap(mesh, f, v, c.request.snapOptions);
  checkTrace(mesh, f, c);
  checkLivePath(mesh, f, c);
  return 0;
}

}  // namespace meshwire::fuzz

#ifndef MESHWIRE_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshwire::fuzz::fuzzMeshAlgorithms(data, size);
}
#endif
