// Reusable Dijkstra engine over the mesh's directed CSR edges (paper 3.4.2, geometric wrapping):
// full trees (scissors), on-the-fly growth that resumes (livewire), sphere windows (livelane).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/wrap/bucket_queue.h"
#include "core/wrap/radix_heap.h"

namespace meshwire::core {

// Livelane's virtual sphere: only vertices with |p - centre| <= radius are entered. When an
// automatic seed is removed, its two segments are routed again inside the union of both seeds'
// windows: `alsoCentre` is the second sphere's centre (same radius).
struct SphereWindow {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
  std::optional<Vec3> alsoCentre;
};

// One shortest-path tree, rooted at a source, over non-negative per-directed-edge weights
// (edge <u, v> relaxed with weights[e], e in CSR order). Vertices are settled in increasing
// (distance, vertex id) order, so stopping and resuming gives exactly the full tree's prefix,
// and ties go to the lowest id. Per-vertex state is stamped with a generation: reset() costs
// O(1), not O(V). Not thread-safe; one instance per concurrent search.
class ShortestPathTree {
 public:
  static constexpr float kInfinity = std::numeric_limits<float>::infinity();

  // Allocates the per-vertex arrays once (12 bytes a vertex). The mesh must outlive the tree.
  explicit ShortestPathTree(const Mesh& mesh);

  // Starts a new search from `source`. `weights` (size directedEdgeCount(), finite, >= 0)
  // must stay alive while the tree is grown. With a window, vertices outside it are never
  // reached (the source is always inside). Throws InvalidArgument on a bad source or size.
  void reset(std::span<const float> weights, VertexId source,
             std::optional<SphereWindow> window = std::nullopt);
  // Vertices v with blocked[v] != 0 are never reached (until the next reset). Closing a loop
  // uses it so the closing segment does not run back along the feature. Must outlive the
  // search; pass an empty span to clear.
  void setBlocked(std::span<const uint8_t> blocked) { blocked_ = blocked; }

  // Settles every vertex reachable from the source (inside the window). On a fresh tree it
  // runs a bucketed label-correcting search (delta-stepping, Meyer & Sanders 2003) instead of
  // Dijkstra: distances and parents are identical (both are the unique fixpoint of
  // d(v) = min_u fl(d(u) + w(u, v)), ties to the predecessor of smallest (distance, id)), but
  // no priority order is kept, which makes it about twice as fast on scan-sized meshes.
  // settledVertices() then lists the vertices in bucket order, not in distance order. Where
  // zero weights make plateaus of equal distance, the parents there form a shortest-path tree
  // (deterministic, acyclic) that may differ from Dijkstra's, whose order on a plateau
  // depends on discovery.
  void growAll();
  // Settles vertices until `target` is settled or nothing is left; returns isSettled(target).
  // Resumes where the previous call stopped; costs nothing if the target is already settled.
  // Dijkstra first; once one call has settled bucketSwitch() vertices without reaching the
  // target, the search goes on from Dijkstra's frontier as the bucketed search, bounded to
  // the target's distance (a far first hover: 2.8x faster on the 2.4M bunny), and later calls
  // resume as Dijkstra from its frontier. Only where every weight is positive: there the two
  // searches give the same distances and parents, so the switch changes no path (on
  // zero-weight plateaus they may not, and Dijkstra keeps the search).
  bool growUntilSettled(VertexId target);
  // Vertices Dijkstra settles in one call before it switches (0: never). Default: the larger
  // of 65,536 and a 32nd of the mesh (lower thresholds measured no faster on the bench's
  // walk of near hovers at 2.4M: 458-464 ms in all, 485-493 ms at 16k and 4k).
  void setBucketSwitch(size_t settledVertices) { bucketSwitch_ = settledVertices; }
  size_t bucketSwitch() const { return bucketSwitch_; }
  // The weight array given to reset() now holds other values (same storage): what the tree
  // keeps about it (the bucket width, whether every weight is positive) is read again.
  void forgetWeights() { facts_ = WeightFacts{}; }

  VertexId source() const { return source_; }
  bool hasSource() const { return source_ >= 0; }
  bool isSettled(VertexId v) const { return nodes_[v].mark == settledMark(); }
  bool isReached(VertexId v) const { return nodes_[v].mark >= reachedMark(); }
  // True once the frontier is empty: every reachable vertex is settled.
  bool exhausted() const { return heap_.empty(); }
  // Shortest distance of a settled vertex (kInfinity otherwise).
  float distance(VertexId v) const { return isSettled(v) ? nodes_[v].dist : kInfinity; }
  // Tree parent of a settled vertex (-1 for the source and for unsettled vertices).
  VertexId parent(VertexId v) const { return isSettled(v) ? nodes_[v].parent : -1; }
  // The tree path source -> v (source first); empty if v is not settled. Repeated queries on
  // one tree (a hover moving along the surface) climb only until they meet the previous
  // path, whose prefix they reuse: the parent walk is a chain of cache misses on big meshes.
  std::vector<VertexId> pathTo(VertexId v) const;
  // Vertices in settling order (the source first).
  std::span<const VertexId> settledVertices() const { return settled_; }
  const std::optional<SphereWindow>& window() const { return window_; }
  const Mesh& mesh() const { return mesh_; }

 private:
  struct Node {
    float dist;
    uint32_t mark;  // 2 * generation: reached (in the heap); 2 * generation + 1: settled
    VertexId parent;
  };
  uint32_t reachedMark() const { return 2 * generation_; }
  uint32_t settledMark() const { return 2 * generation_ + 1; }
  // Dijkstra until `target` is settled, the heap is empty or `settleLimit` vertices are.
  template <bool kWindowed>
  void grow(VertexId target, size_t settleLimit = SIZE_MAX);
  template <bool kWindowed>
  void growToward(VertexId target);
  // Delta-stepping from the source, or (`resume`) from the heap's frontier over the settled
  // vertices; with a target, it stops two buckets after the target's and hands its frontier
  // back to the heap (stopInBuckets).
  template <bool kWindowed>
  void relaxInBuckets(VertexId target = -1, bool resume = false);
  void stopInBuckets(size_t current, size_t tailStart);
  bool weightsPositive();
  // Whether a vertex reached for the first time may enter the search (window, blocked).
  template <bool kWindowed>
  bool entersOnFirstReach(VertexId v) const;
  float bucketWidth();
  bool insideWindow(VertexId v) const;

  const Mesh& mesh_;
  std::vector<Node> nodes_;
  // Lazy deletion: a vertex may sit in the heap several times; stale entries are skipped.
  // Measured on the 603k-vertex bunny: 1.35x faster than the binary heap it replaced.
  RadixHeap heap_;
  std::vector<VertexId> settled_;
  // Delta-stepping's buckets, by absolute index floor(distance / width).
  BucketQueue buckets_;
  // pathTo's memory of the last path: pathPosition_[x] is x's index in lastPath_ when
  // lastPath_ holds x there (entries are checked, never cleared). Allocated at the second
  // query on one tree, so one-off paths (the CLI's trace) do not pay 4 bytes a vertex.
  mutable std::vector<VertexId> lastPath_;
  mutable std::vector<uint32_t> pathPosition_;
  mutable std::vector<VertexId> climb_;
  mutable int pathQueries_ = 0;
  // What the tree has read off one weight array, each when first needed: the bucket width
  // (stale, it would only cost time) and whether every weight is positive (the bucket
  // switch's condition). Dropped when reset() gets another array, or by forgetWeights().
  struct WeightFacts {
    const float* data = nullptr;
    size_t count = 0;
    std::optional<float> width;
    std::optional<bool> positive;
  };
  WeightFacts& weightFacts();
  WeightFacts facts_;
  std::vector<float> sample_;
  std::span<const float> weights_;
  std::optional<SphereWindow> window_;
  std::span<const uint8_t> blocked_;
  VertexId source_ = -1;
  uint32_t generation_ = 0;
  size_t bucketSwitch_;
  bool switched_ = false;  // this search has tried the bucket switch (reset() clears it)
  // Vertices the bounded bucketed search drained at a distance beyond their bucket (a far
  // entry clamped nearer): they may not be final where it stops.
  std::vector<VertexId> drainedEarly_;
};

}  // namespace meshwire::core
