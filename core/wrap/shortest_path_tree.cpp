// Dijkstra with generation stamps and a lazy radix heap (paper 3.4.2).
#include "core/wrap/shortest_path_tree.h"

#include <algorithm>
#include <string>

#include "core/mesh/errors.h"

namespace meshwire::core {

ShortestPathTree::ShortestPathTree(const Mesh& mesh)
    : mesh_(mesh), nodes_(static_cast<size_t>(mesh.vertexCount()), Node{kInfinity, 0u, -1}) {}

void ShortestPathTree::reset(std::span<const float> weights, VertexId source,
                             std::optional<SphereWindow> window) {
  if (source < 0 || source >= mesh_.vertexCount())
    throw InvalidArgument("shortest path source " + std::to_string(source) + " out of range");
  if (static_cast<int>(weights.size()) != mesh_.directedEdgeCount())
    throw InvalidArgument("shortest path weights: " + std::to_string(weights.size()) +
                          " values for " + std::to_string(mesh_.directedEdgeCount()) +
                          " directed edges");
  if (generation_ >= 0x7ffffffeu) {
    // Stamps would wrap: the one O(V) clear every two billion searches.
    for (Node& n : nodes_) n.mark = 0;
    generation_ = 0;
  }
  ++generation_;
  weights_ = weights;
  window_ = window;
  source_ = source;
  heap_.clear();
  settled_.clear();
  nodes_[source] = Node{0.0f, reachedMark(), -1};
  heap_.push(0.0f, source);
}

bool ShortestPathTree::insideWindow(VertexId v) const {
  return (mesh_.point(v) - window_->centre).squaredNorm() <= window_->radius * window_->radius;
}

template <bool kWindowed>
void ShortestPathTree::grow(VertexId target) {
  const int* offsets = mesh_.edgeOffsets().data();
  const VertexId* targets = mesh_.edgeTargets().data();
  const float* w = weights_.data();
  Node* nodes = nodes_.data();
  const uint32_t reached = reachedMark(), settled = settledMark();
  while (!heap_.empty()) {
    const VertexId u = heap_.pop().second;
    Node& nu = nodes[u];
    if (nu.mark == settled) continue;  // a stale entry: u was settled with a smaller key
    nu.mark = settled;
    settled_.push_back(u);
    const float du = nu.dist;
    for (int e = offsets[u], end = offsets[u + 1]; e < end; ++e) {
      const VertexId v = targets[e];
      Node& nv = nodes[v];
      const float dv = du + w[e];
      if (nv.mark >= reached) {
        if (nv.mark == settled || dv >= nv.dist) continue;
      } else {
        if constexpr (kWindowed) {
          if (!insideWindow(v)) continue;
        }
        if (!blocked_.empty() && blocked_[v]) continue;
      }
      nv = Node{dv, reached, u};
      heap_.push(dv, v);
    }
    if (u == target) return;
  }
}

void ShortestPathTree::growAll() {
  if (source_ < 0) return;
  if (window_)
    grow<true>(-1);
  else
    grow<false>(-1);
}

bool ShortestPathTree::growUntilSettled(VertexId target) {
  if (source_ < 0 || target < 0 || target >= mesh_.vertexCount()) return false;
  if (isSettled(target)) return true;
  if (window_)
    grow<true>(target);
  else
    grow<false>(target);
  return isSettled(target);
}

std::vector<VertexId> ShortestPathTree::pathTo(VertexId v) const {
  std::vector<VertexId> path;
  if (v < 0 || v >= mesh_.vertexCount() || !isSettled(v)) return path;
  for (VertexId x = v; x >= 0; x = nodes_[x].parent) path.push_back(x);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace meshwire::core
