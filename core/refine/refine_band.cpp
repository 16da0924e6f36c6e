// The band of a refinement (ALGORITHMS.md section 8, step 1): the triangles around a segment's
// edge path with local ids for their vertices and edges, the incidences and the Steiner tables.
#include <algorithm>

#include "core/refine/path_refiner.h"

namespace meshwire::core {
namespace {

uint64_t edgeKey(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

}  // namespace

int PathRefiner::localVertex(VertexId v) const {
  const auto it = vertexIndex_.find(v);
  return it == vertexIndex_.end() ? -1 : it->second;
}

int PathRefiner::localTriangle(int t) const {
  const auto it = triangleIndex_.find(t);
  return it == triangleIndex_.end() ? -1 : it->second;
}

int PathRefiner::localEdge(VertexId a, VertexId b) const {
  const auto it = edgeIndex_.find(edgeKey(a, b));
  return it == edgeIndex_.end() ? -1 : it->second;
}

// A new band triangle with its vertices and edges (local ids); its patch is filled later.
int PathRefiner::addTriangle(int t) {
  const auto [it, inserted] = triangleIndex_.try_emplace(t, static_cast<int>(triangles_.size()));
  if (!inserted) return it->second;
  triangles_.push_back(t);
  const Triangle& tri = mesh_.triangle(t);
  std::array<int, 3> local{};
  for (int k = 0; k < 3; ++k) {
    if (vertexIndex_.try_emplace(tri[k], static_cast<int>(vertices_.size())).second)
      vertices_.push_back(tri[k]);
    const VertexId a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
    const auto [e, added] = edgeIndex_.try_emplace(edgeKey(a, b), static_cast<int>(edges_.size()));
    if (added) edges_.push_back({std::min(a, b), std::max(a, b)});
    local[k] = e->second;
  }
  triangleEdges_.push_back(local);
  return it->second;
}

void PathRefiner::buildBand(std::span<const VertexId> path, const SurfacePoint& start,
                            const SurfacePoint& end) {
  triangles_.clear();
  triangleIndex_.clear();
  vertices_.clear();
  vertexIndex_.clear();
  edges_.clear();
  edgeIndex_.clear();
  triangleEdges_.clear();
  // The feature may run up to about an edge beside the graph path: every triangle touching
  // a path vertex (and, with more rings, touching those triangles' vertices).
  for (VertexId v : path)
    for (int f : mesh_.ringFaces(v)) addTriangle(f);
  for (int ring = 1; ring < options_.bandRings; ++ring) {
    const size_t count = triangles_.size();
    for (size_t i = 0; i < count; ++i)
      for (VertexId v : mesh_.triangle(triangles_[i]))
        for (int f : mesh_.ringFaces(v)) addTriangle(f);
  }
  for (const SurfacePoint* p : {&start, &end})
    if (p->triangle >= 0) addTriangle(p->triangle);

  // CSR incidences: vertex -> band triangles, edge -> band triangles.
  const int nt = static_cast<int>(triangles_.size());
  const int nv = static_cast<int>(vertices_.size()), ne = static_cast<int>(edges_.size());
  vertexTriOffsets_.assign(nv + 1, 0);
  edgeTriOffsets_.assign(ne + 1, 0);
  for (int lt = 0; lt < nt; ++lt)
    for (int k = 0; k < 3; ++k) {
      ++vertexTriOffsets_[vertexIndex_[mesh_.triangle(triangles_[lt])[k]] + 1];
      ++edgeTriOffsets_[triangleEdges_[lt][k] + 1];
    }
  for (int i = 0; i < nv; ++i) vertexTriOffsets_[i + 1] += vertexTriOffsets_[i];
  for (int i = 0; i < ne; ++i) edgeTriOffsets_[i + 1] += edgeTriOffsets_[i];
  vertexTris_.resize(vertexTriOffsets_[nv]);
  edgeTris_.resize(edgeTriOffsets_[ne]);
  vFill_.assign(vertexTriOffsets_.begin(), vertexTriOffsets_.end() - 1);
  eFill_.assign(edgeTriOffsets_.begin(), edgeTriOffsets_.end() - 1);
  for (int lt = 0; lt < nt; ++lt)
    for (int k = 0; k < 3; ++k) {
      vertexTris_[vFill_[vertexIndex_[mesh_.triangle(triangles_[lt])[k]]]++] = lt;
      edgeTris_[eFill_[triangleEdges_[lt][k]]++] = lt;
    }

  searchVertices_ = nv;
  searchSteiner_ = ne * options_.steinerPoints;
  // Every band triangle is searched: fill all patches at once (per-vertex work shared).
  patches_.resize(nt);
  density_.fill(triangles_, patches_);
  patchReady_.assign(nt, 1);

  // Steiner tables: per triangle its 3 + 3k graph nodes (corners, then k per side) with their
  // barycentric weights and positions, so the search decodes nothing while it relaxes.
  const int k = options_.steinerPoints, stride = 3 + 3 * k;
  triNodes_.resize(static_cast<size_t>(nt) * stride);
  triNodeBary_.resize(triNodes_.size());
  triNodePos_.resize(triNodes_.size());
  for (int lt = 0; lt < nt; ++lt) {
    const Triangle& tri = mesh_.triangle(triangles_[lt]);
    const size_t base = static_cast<size_t>(lt) * stride;
    for (int c = 0; c < 3; ++c) {
      triNodes_[base + c] = vertexIndex_[tri[c]];
      triNodeBary_[base + c] = Eigen::Vector3d::Unit(c);
    }
    for (int c = 0; c < 3; ++c) {
      const int e = triangleEdges_[lt][c];
      for (int j = 0; j < k; ++j) {
        const Node node = steinerNode(e, j);
        triNodes_[base + 3 + c * k + j] = steinerId(e, j);
        triNodeBary_[base + 3 + c * k + j] = baryIn(node, lt);
      }
    }
    for (int j = 0; j < stride; ++j) {
      const Eigen::Vector3d& b = triNodeBary_[base + j];
      triNodePos_[base + j] =
          b[0] * mesh_.point(tri[0]) + b[1] * mesh_.point(tri[1]) + b[2] * mesh_.point(tri[2]);
    }
  }
}

// After the graph search the straightening may leave the band through a vertex's fan: the
// band grows by those triangles (the incidences and Steiner tables serve the search only and
// stay as built).
int PathRefiner::ensureTriangle(int t) {
  const int existing = localTriangle(t);
  if (existing >= 0) return existing;
  const int lt = addTriangle(t);
  patches_.emplace_back();
  patchReady_.push_back(0);
  return lt;
}

}  // namespace meshwire::core
