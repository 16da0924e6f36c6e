// Lock-free union-find over int ids, safe to unite from several threads at once: the
// connected components of the mesh build and of `info`'s summary pass.
#pragma once

#include <atomic>
#include <numeric>
#include <utility>
#include <vector>

#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {

// Each set's root is its smallest id (a link always goes from the larger root to the
// smaller), so the result does not depend on the order in which the threads unite.
class ConcurrentUnionFind {
 public:
  // `parent` becomes the forest (every id its own root); it is the caller's storage so the
  // mesh can keep the resolved roots as its component array without a copy.
  explicit ConcurrentUnionFind(std::vector<int>& parent) : parent_(parent) {}

  void reset(int n) {
    assignLarge(parent_, static_cast<size_t>(n));
    parallelFor(n, [&](int b, int e) { std::iota(parent_.begin() + b, parent_.begin() + e, b); });
  }

  int find(int v) const {
    while (true) {
      int p = at(v).load(std::memory_order_relaxed);
      if (p == v) return v;
      const int g = at(p).load(std::memory_order_relaxed);
      // Path halving: v skips to its grandparent (a failed exchange only means less halving).
      if (g != p) at(v).compare_exchange_weak(p, g, std::memory_order_relaxed);
      v = g;
    }
  }

  void unite(int u, int w) const {
    int x = find(u), y = find(w);
    while (x != y) {
      if (x > y) std::swap(x, y);
      // Link root y below x; if y stopped being a root meanwhile, retry from the new roots.
      int expected = y;
      if (at(y).compare_exchange_strong(expected, x, std::memory_order_relaxed)) return;
      x = find(x);
      y = find(y);
    }
  }

  // Every entry replaced by its root, on every core (call after all unites joined).
  void resolve() const {
    parallelFor(static_cast<int>(parent_.size()), [&](int b, int e) {
      for (int v = b; v < e; ++v) parent_[v] = find(v);
    });
  }

 private:
  std::atomic_ref<int> at(int v) const { return std::atomic_ref<int>(parent_[v]); }
  std::vector<int>& parent_;
};

}  // namespace meshwire::core
