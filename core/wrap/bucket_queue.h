// Delta-stepping's buckets for ShortestPathTree::growAll (paper 3.4.2's wrapping over whole
// trees): vertices queued by bucket index in fixed-size chunks drawn from one shared pool.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

struct QueuedVertex {
  VertexId v;
  float dist;  // the distance it was queued with: stale once the vertex's own is smaller
};

// A chunk returns to the pool as soon as its entries are processed, so memory follows the
// frontier (a few buckets' worth) instead of every push of the search, and a second search
// reuses the chunks without touching the allocator. Bucket headers are indexed absolutely
// and grow with the largest bucket pushed.
class BucketQueue {
 public:
  static constexpr int kChunk = 512;

  // Empties every bucket; the pool's chunks stay allocated for the next search.
  void clear() {
    for (size_t b = 0; b < used_; ++b) buckets_[b] = Bucket{};
    used_ = 0;
    free_.clear();
    for (int c = 0; c < chunkCount(); ++c) free_.push_back(c);
  }
  size_t bucketCount() const { return used_; }
  bool empty(size_t bucket) const { return bucket >= used_ || buckets_[bucket].head < 0; }

  // The common case inline (the bucket exists and its tail chunk has room): one push per
  // relaxation is the search's most frequent call.
  void push(size_t bucket, QueuedVertex entry) {
    if (bucket < used_) {
      const Bucket& b = buckets_[bucket];
      if (b.tail >= 0 && size_[b.tail] < kChunk) {
        entries_[static_cast<size_t>(b.tail) * kChunk + size_[b.tail]++] = entry;
        return;
      }
    }
    pushSlow(bucket, entry);
  }

  // Calls f(entry) for every entry still queued in the buckets after `bucket`, leaving them
  // queued (a search stopped there hands its frontier on).
  template <typename F>
  void forEachAfter(size_t bucket, F&& f) const {
    for (size_t b = bucket + 1; b < used_; ++b)
      for (int c = buckets_[b].head; c >= 0; c = next_[c])
        for (int i = 0; i < size_[c]; ++i) f(entries_[static_cast<size_t>(c) * kChunk + i]);
  }

  // Calls visit(entry) for every entry of the bucket, in push order. visit may push, to this
  // bucket too: those entries form a new list, left for the next drain. Within a chunk,
  // far(entry) runs kFar entries before visit(entry) and near(entry) kNear before it: a
  // two-stage software pipeline whose first stage fetches what the second needs to address.
  static constexpr int kFar = 8, kNear = 4;
  template <typename Visit, typename Far, typename Near>
  void drain(size_t bucket, Visit&& visit, Far&& far, Near&& near) {
    if (empty(bucket)) return;
    int c = buckets_[bucket].head;
    buckets_[bucket] = Bucket{};
    while (c >= 0) {
      const int n = size_[c];
      for (int i = 0; i < n; ++i) {
        // Re-read by index each time: a push inside visit may grow the pool and move it.
        const QueuedVertex* chunk = entries_.data() + static_cast<size_t>(c) * kChunk;
        if (i + kFar < n) far(chunk[i + kFar]);
        if (i + kNear < n) near(chunk[i + kNear]);
        const QueuedVertex entry = chunk[i];
        visit(entry);
      }
      const int following = next_[c];
      free_.push_back(c);
      c = following;
    }
  }

 private:
  // A push that opens a bucket or a chunk, out of line so push itself stays small.
  [[gnu::noinline]] void pushSlow(size_t bucket, QueuedVertex entry) {
    if (bucket >= used_) {
      if (bucket >= buckets_.size()) buckets_.resize(bucket + 1 + buckets_.size() / 2);
      used_ = bucket + 1;
    }
    Bucket& b = buckets_[bucket];
    if (b.tail < 0 || size_[b.tail] == kChunk) {
      const int c = takeChunk();
      if (b.tail < 0)
        b.head = c;
      else
        next_[b.tail] = c;
      b.tail = c;
    }
    entries_[static_cast<size_t>(b.tail) * kChunk + size_[b.tail]++] = entry;
  }

  struct Bucket {
    int head = -1;
    int tail = -1;
  };
  int chunkCount() const { return static_cast<int>(size_.size()); }
  int takeChunk() {
    int c;
    if (!free_.empty()) {
      c = free_.back();
      free_.pop_back();
    } else {
      c = chunkCount();
      entries_.resize(entries_.size() + kChunk);
      size_.push_back(0);
      next_.push_back(-1);
    }
    size_[c] = 0;
    next_[c] = -1;
    return c;
  }

  std::vector<Bucket> buckets_;
  size_t used_ = 0;
  std::vector<QueuedVertex> entries_;  // chunk c holds [c * kChunk, (c + 1) * kChunk)
  std::vector<int> size_;              // entries in each chunk
  std::vector<int> next_;              // the chunk after it in its bucket, -1 at the tail
  std::vector<int> free_;
};

}  // namespace meshwire::core
