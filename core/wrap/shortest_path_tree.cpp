// Dijkstra with generation stamps and a lazy radix heap, and delta-stepping for whole trees
// (paper 3.4.2).
#include "core/wrap/shortest_path_tree.h"

#include <algorithm>
#include <bit>
#include <string>

#include "core/mesh/errors.h"

namespace meshwire::core {

ShortestPathTree::ShortestPathTree(const Mesh& mesh)
    : mesh_(mesh),
      nodes_(static_cast<size_t>(mesh.vertexCount()), Node{kInfinity, 0u, -1}),
      bucketSwitch_(
          std::max<size_t>(size_t{1} << 16, static_cast<size_t>(mesh.vertexCount()) / 32)) {}

void ShortestPathTree::reset(std::span<const float> weights, VertexId source,
                             std::optional<SphereWindow> window) {
  if (source < 0 || source >= mesh_.vertexCount())
    throw InvalidArgument("shortest path source " + std::to_string(source) + " out of range");
  if (static_cast<int>(weights.size()) != mesh_.directedEdgeCount())
    throw InvalidArgument("shortest path weights: " + std::to_string(weights.size()) +
                          " values for " + std::to_string(mesh_.directedEdgeCount()) +
                          " directed edges");
  weights_ = weights;
  window_ = window;
  source_ = source;
  switched_ = false;
  if (generation_ >= 0x7ffffffeu) {
    // Stamps would wrap: the one O(V) clear every two billion searches.
    for (Node& n : nodes_) n.mark = 0;
    generation_ = 0;
  }
  ++generation_;
  heap_.clear();
  settled_.clear();
  lastPath_.clear();
  pathQueries_ = 0;
  nodes_[source_] = Node{0.0f, reachedMark(), -1};
  heap_.push(0.0f, source_);
}

bool ShortestPathTree::insideWindow(VertexId v) const {
  const Vec3& p = mesh_.point(v);
  const double r2 = window_->radius * window_->radius;
  return (p - window_->centre).squaredNorm() <= r2 ||
         (window_->alsoCentre && (p - *window_->alsoCentre).squaredNorm() <= r2);
}

template <bool kWindowed>
bool ShortestPathTree::entersOnFirstReach(VertexId v) const {
  if constexpr (kWindowed) {
    if (!insideWindow(v)) return false;
  }
  if (!blocked_.empty() && blocked_[v]) return false;
  // v's edges are read when v is settled, a while later: fetching them now hides that memory
  // latency, which dominates the search on meshes beyond the cache (1.2-2x measured).
  const EdgeId first = mesh_.edgeOffsets()[v];
  __builtin_prefetch(mesh_.edgeTargets().data() + first);
  __builtin_prefetch(weights_.data() + first);
  return true;
}

template <bool kWindowed>
void ShortestPathTree::grow(VertexId target, size_t settleLimit) {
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
      } else if (!entersOnFirstReach<kWindowed>(v)) {
        continue;
      }
      nv = Node{dv, reached, u};
      heap_.push(dv, v);
    }
    if (u == target || settled_.size() >= settleLimit) return;
  }
}

// Delta-stepping re-scans a vertex when an edge lighter than the width improves it inside
// its bucket. The robust default costs make crease edges 1/16 of a typical edge, so half
// the mean weight (the former width) let crease bands be re-scanned again and again (603k
// bunny: 201k re-scans, 1.31M pushes). The 10th percentile of a strided sample keeps the
// light edges few (8.6k re-scans, 1.06M pushes: Dijkstra's own count is 1.05M). A sixteenth
// of the mean (about the same width on the bunny, whose 10th percentile is 1/18 of the mean)
// bounds the bucket headers at 8 times the former count when most weights are tiny.
ShortestPathTree::WeightFacts& ShortestPathTree::weightFacts() {
  if (weights_.data() != facts_.data || weights_.size() != facts_.count)
    facts_ = WeightFacts{weights_.data(), weights_.size(), std::nullopt, std::nullopt};
  return facts_;
}

float ShortestPathTree::bucketWidth() {
  WeightFacts& facts = weightFacts();
  if (facts.width) return *facts.width;
  const size_t stride = std::max<size_t>(1, weights_.size() / 4096);
  sample_.clear();
  double sum = 0.0;
  for (size_t e = 0; e < weights_.size(); e += stride) {
    sample_.push_back(weights_[e]);
    sum += weights_[e];
  }
  double width = 1.0;
  if (!sample_.empty()) {
    const auto at =
        sample_.begin() + static_cast<long>(0.1 * static_cast<double>(sample_.size() - 1));
    std::nth_element(sample_.begin(), at, sample_.end());
    width = std::max<double>(*at, sum / static_cast<double>(sample_.size()) / 16.0);
  }
  facts.width = width > 1e-30 && width < 1e30 ? static_cast<float>(width) : 1.0f;
  return *facts.width;
}

namespace {
// Distances are finite or +inf and never negative, where a float's bits order as its value:
// integer compares spare the search the unordered-compare branches of float ones.
uint32_t bitsOf(float d) { return std::bit_cast<uint32_t>(d); }
}  // namespace

template <bool kWindowed>
void ShortestPathTree::relaxInBuckets(VertexId target, bool resume) {
  const int* offsets = mesh_.edgeOffsets().data();
  const VertexId* targets = mesh_.edgeTargets().data();
  const float* w = weights_.data();
  Node* nodes = nodes_.data();
  const uint32_t reached = reachedMark(), settled = settledMark();
  const float inverseWidth = 1.0f / bucketWidth();
  // Far entries are clamped into a nearer bucket: any processing order is correct for a
  // label-correcting search, and the clamp keeps a huge weight from sizing the bucket array.
  constexpr float kMaxBucketsAhead = 1 << 20;
  buckets_.clear();
  auto queue = [&](const QueuedVertex& entry, size_t current) {
    const float ahead = entry.dist * inverseWidth - static_cast<float>(current);
    buckets_.push(current + (ahead <= 0.0f              ? size_t{0}
                             : ahead < kMaxBucketsAhead ? static_cast<size_t>(ahead)
                                                        : static_cast<size_t>(kMaxBucketsAhead)),
                  entry);
  };
  if (resume) {
    // Dijkstra's frontier: its settled vertices are final, every reached one is queued with
    // its distance (stale entries, and those of settled vertices, are dropped here).
    heap_.forEach([&](float dist, VertexId v) {
      if (nodes[v].mark == reached && bitsOf(nodes[v].dist) == bitsOf(dist)) queue({v, dist}, 0);
    });
  } else {
    buckets_.push(0, {source_, 0.0f});
  }
  heap_.clear();  // the buckets take over
  drainedEarly_.clear();
  size_t targetBucket = SIZE_MAX;
  // settled_'s size when buckets current - 2, current - 1 and current began.
  size_t twoBack = settled_.size(), oneBack = twoBack, now = twoBack;
  for (size_t current = 0; current < buckets_.bucketCount(); ++current) {
    twoBack = oneBack;
    oneBack = now;
    now = settled_.size();
    // Two whole buckets past the target's, every vertex drained before them is final (the
    // frontier lies at least a bucket further); those two are checked in stopInBuckets.
    if (targetBucket != SIZE_MAX && current >= targetBucket + 3) {
      stopInBuckets(current - 1, twoBack);
      return;
    }
    while (!buckets_.empty(current)) {
      buckets_.drain(
          current,
          [&](const QueuedVertex& queued) {
            const VertexId u = queued.v;
            Node& nu = nodes[u];
            // Stale: queued again since with a smaller distance.
            if (bitsOf(nu.dist) != bitsOf(queued.dist)) return;
            if (nu.mark != settled) {
              nu.mark = settled;
              settled_.push_back(u);
              if (target >= 0) {
                if (u == target && targetBucket == SIZE_MAX) targetBucket = current;
                // Queued nearer than its distance (the clamp below): not final when stopped.
                if (queued.dist * inverseWidth >= static_cast<float>(current + 2))
                  drainedEarly_.push_back(u);
              }
            }
            const float du = queued.dist;
            for (int e = offsets[u], end = offsets[u + 1]; e < end; ++e) {
              const VertexId v = targets[e];
              Node& nv = nodes[v];
              const float dv = du + w[e];
              const uint32_t dvBits = bitsOf(dv);
              if (nv.mark >= reached) {
                const uint32_t nvBits = bitsOf(nv.dist);
                if (dvBits > nvBits) continue;
                if (dvBits == nvBits) {
                  // A tie: Dijkstra keeps the predecessor it settles first, the one of smallest
                  // (distance, id). A zero step (du == dv) keeps the parent it has: on a plateau
                  // of equal distances that keeps the tree acyclic. The source has no parent.
                  const VertexId p = nv.parent;
                  if (p < 0) continue;
                  const uint32_t duBits = bitsOf(du), dpBits = bitsOf(nodes[p].dist);
                  if (duBits == dvBits || duBits > dpBits || (duBits == dpBits && u > p)) continue;
                  nv.parent = u;
                  continue;
                }
              } else if (entersOnFirstReach<kWindowed>(v)) {
                nv.mark = reached;
              } else {
                continue;
              }
              nv.dist = dv;
              nv.parent = u;
              queue({v, dv}, current);
            }
          },
          // The search waits on memory, not arithmetic, beyond the caches: a vertex's node and
          // CSR offset first, then (once the offset is in) its edges' targets and weights.
          // Bunny, alternating runs (fastest of 15): 603k 37.7 -> 35.2 ms, 2.4M 165 -> 144 ms.
          [&](const QueuedVertex& ahead) {
            __builtin_prefetch(nodes + ahead.v);
            __builtin_prefetch(offsets + ahead.v);
          },
          [&](const QueuedVertex& ahead) {
            const int first = offsets[ahead.v];
            __builtin_prefetch(targets + first);
            __builtin_prefetch(w + first);
          });
    }
  }
}

// The bounded bucketed search stops after bucket `current`: the entries queued beyond it
// are Dijkstra's frontier. Every vertex settled at a distance below the frontier's least is
// final (any later relaxation starts at the frontier, and weights are non-negative); the
// others, at most the last two buckets' and the early drains, go back to the frontier.
void ShortestPathTree::stopInBuckets(size_t current, size_t tailStart) {
  const uint32_t reached = reachedMark(), settled = settledMark();
  uint32_t leastBits = bitsOf(kInfinity);
  buckets_.forEachAfter(current, [&](const QueuedVertex& q) {
    Node& n = nodes_[q.v];
    if (bitsOf(n.dist) != bitsOf(q.dist)) return;  // stale
    heap_.push(q.dist, q.v);
    leastBits = std::min(leastBits, bitsOf(q.dist));
  });
  auto unsettle = [&](VertexId v) {
    Node& n = nodes_[v];
    if (n.mark != settled || bitsOf(n.dist) < leastBits) return false;
    n.mark = reached;
    heap_.push(n.dist, v);  // a second entry if it was queued too: Dijkstra skips the stale one
    return true;
  };
  bool early = false;
  for (VertexId v : drainedEarly_) early = unsettle(v) || early;
  size_t keep = tailStart;
  for (size_t i = tailStart; i < settled_.size(); ++i)
    if (nodes_[settled_[i]].mark == settled && !unsettle(settled_[i]))
      settled_[keep++] = settled_[i];
  settled_.resize(keep);
  if (early)
    settled_.erase(std::remove_if(settled_.begin(), settled_.end(),
                                  [&](VertexId v) { return nodes_[v].mark != settled; }),
                   settled_.end());
}

bool ShortestPathTree::weightsPositive() {
  WeightFacts& facts = weightFacts();
  if (!facts.positive)
    facts.positive =
        std::all_of(weights_.begin(), weights_.end(), [](float w) { return w > 0.0f; });
  return *facts.positive;
}

template <bool kWindowed>
void ShortestPathTree::growToward(VertexId target) {
  if (!switched_ && bucketSwitch_ > 0) {
    grow<kWindowed>(target, settled_.size() + bucketSwitch_);
    if (isSettled(target) || heap_.empty()) return;
    switched_ = true;
    if (weightsPositive()) {
      relaxInBuckets<kWindowed>(target, true);
      if (isSettled(target)) return;  // else Dijkstra goes on from the frontier it left
    }
  }
  grow<kWindowed>(target);
}

void ShortestPathTree::growAll() {
  if (source_ < 0) return;
  // Fresh from reset(): no prefix order to keep, so the faster search builds the whole tree.
  // After growUntilSettled, Dijkstra continues so the settled prefix stays in order.
  const bool fresh = settled_.empty();
  if (fresh && window_)
    relaxInBuckets<true>();
  else if (fresh)
    relaxInBuckets<false>();
  else if (window_)
    grow<true>(-1);
  else
    grow<false>(-1);
}

bool ShortestPathTree::growUntilSettled(VertexId target) {
  if (source_ < 0 || target < 0 || target >= mesh_.vertexCount()) return false;
  if (isSettled(target)) return true;
  if (window_)
    growToward<true>(target);
  else
    growToward<false>(target);
  return isSettled(target);
}

std::vector<VertexId> ShortestPathTree::pathTo(VertexId v) const {
  if (v < 0 || v >= mesh_.vertexCount() || !isSettled(v)) return {};
  if (++pathQueries_ == 1) {
    lastPath_.clear();
    for (VertexId x = v; x >= 0; x = nodes_[x].parent) lastPath_.push_back(x);
    std::reverse(lastPath_.begin(), lastPath_.end());
    return lastPath_;
  }
  if (pathPosition_.empty()) pathPosition_.assign(nodes_.size(), 0u);
  if (pathQueries_ == 2)  // the first path was walked without recording positions
    for (size_t i = 0; i < lastPath_.size(); ++i)
      pathPosition_[lastPath_[i]] = static_cast<uint32_t>(i);
  // Settled parents never change, so the previous path's prefix up to the first vertex
  // met is also the prefix of this one.
  climb_.clear();
  size_t keep = 0;
  for (VertexId x = v; x >= 0; x = nodes_[x].parent) {
    const uint32_t p = pathPosition_[x];
    if (p < lastPath_.size() && lastPath_[p] == x) {
      keep = p + 1;
      break;
    }
    climb_.push_back(x);
  }
  lastPath_.resize(keep);
  for (auto it = climb_.rbegin(); it != climb_.rend(); ++it) {
    pathPosition_[*it] = static_cast<uint32_t>(lastPath_.size());
    lastPath_.push_back(*it);
  }
  return lastPath_;
}

}  // namespace meshwire::core
