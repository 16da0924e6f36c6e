// Dijkstra with generation stamps and a packed-key lazy heap (paper 3.4.2).
#include "core/wrap/shortest_path_tree.h"

#include <algorithm>
#include <bit>
#include <string>

#include "core/mesh/errors.h"

namespace meshwire::core {

namespace {

#ifndef MESHWIRE_HEAP_ARITY
#define MESHWIRE_HEAP_ARITY 2
#endif
// Measured on an 800x800 grid: see the report of issue 3; the arity is kept as a constant so
// the comparison can be repeated.
constexpr size_t kArity = MESHWIRE_HEAP_ARITY;

inline uint64_t packKey(float dist, VertexId v) {
  return (static_cast<uint64_t>(std::bit_cast<uint32_t>(dist)) << 32) | static_cast<uint32_t>(v);
}
inline VertexId keyVertex(uint64_t key) { return static_cast<VertexId>(key & 0xffffffffu); }

inline void heapPush(std::vector<uint64_t>& heap, uint64_t key) {
  size_t i = heap.size();
  heap.push_back(key);
  uint64_t* h = heap.data();
  while (i > 0) {
    size_t p = (i - 1) / kArity;
    if (h[p] <= key) break;
    h[i] = h[p];
    i = p;
  }
  h[i] = key;
}

inline uint64_t heapPop(std::vector<uint64_t>& heap) {
  uint64_t* h = heap.data();
  const uint64_t top = h[0];
  const uint64_t last = heap.back();
  heap.pop_back();
  const size_t n = heap.size();
  if (n == 0) return top;
  size_t i = 0;
  for (;;) {
    size_t c = kArity * i + 1;
    if (c >= n) break;
    size_t best = c;
    const size_t end = std::min(c + kArity, n);
    for (size_t k = c + 1; k < end; ++k)
      if (h[k] < h[best]) best = k;
    if (h[best] >= last) break;
    h[i] = h[best];
    i = best;
  }
  h[i] = last;
  return top;
}

}  // namespace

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
  heapPush(heap_, packKey(0.0f, source));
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
    const uint64_t key = heapPop(heap_);
    const VertexId u = keyVertex(key);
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
      } else if constexpr (kWindowed) {
        if (!insideWindow(v)) continue;
      }
      nv = Node{dv, reached, u};
      heapPush(heap_, packKey(dv, v));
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
