// Monotone priority queue for Dijkstra (paper 3.4.2's wrapping): a radix heap over the bit
// patterns of non-negative float distances, popping in (distance, vertex id) order.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// Keys must never drop below the last popped key (Dijkstra with weights >= 0 guarantees it).
// An entry lives in the bucket of the highest bit in which its key differs from the last
// popped key, so each entry moves at most 32 times: pushes are O(1), pops amortised O(32).
// Bucket 0 holds the keys equal to the last popped one, kept sorted by descending vertex id
// so ties pop lowest id first, exactly like a heap on (distance, id).
class RadixHeap {
 public:
  bool empty() const { return size_ == 0; }
  void clear() {
    for (auto& b : buckets_) b.clear();
    last_ = 0;
    size_ = 0;
  }
  void push(float distance, VertexId v) {
    const uint32_t key = std::bit_cast<uint32_t>(distance);
    const int b = bucketOf(key);
    if (b == 0) {
      auto& zero = buckets_[0];
      zero.push_back({key, v});
      // Keep descending ids: a new equal-distance entry is rare (zero-weight edges).
      for (size_t i = zero.size() - 1; i > 0 && zero[i - 1].second < zero[i].second; --i)
        std::swap(zero[i - 1], zero[i]);
    } else {
      buckets_[b].push_back({key, v});
    }
    ++size_;
  }
  // Calls f(distance, v) for every entry, in no order (the heap is left as it is).
  template <typename F>
  void forEach(F&& f) const {
    for (const auto& bucket : buckets_)
      for (const auto& [key, v] : bucket) f(std::bit_cast<float>(key), v);
  }
  // Pops the entry of smallest (distance, id); the heap must not be empty.
  std::pair<float, VertexId> pop() {
    auto& zero = buckets_[0];
    if (zero.empty()) refill();
    const auto [key, v] = zero.back();
    zero.pop_back();
    --size_;
    return {std::bit_cast<float>(key), v};
  }

 private:
  int bucketOf(uint32_t key) const { return key == last_ ? 0 : 32 - std::countl_zero(key ^ last_); }
  void refill() {
    size_t i = 1;
    while (buckets_[i].empty()) ++i;
    auto& source = buckets_[i];
    uint32_t smallest = source[0].first;
    for (const auto& entry : source) smallest = std::min(smallest, entry.first);
    last_ = smallest;
    for (const auto& entry : source) buckets_[bucketOf(entry.first)].push_back(entry);
    source.clear();
    auto& zero = buckets_[0];
    std::sort(zero.begin(), zero.end(),
              [](const auto& a, const auto& b) { return a.second > b.second; });
  }

  std::array<std::vector<std::pair<uint32_t, VertexId>>, 33> buckets_;
  uint32_t last_ = 0;
  size_t size_ = 0;
};

}  // namespace meshwire::core
