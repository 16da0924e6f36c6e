// The faces around one vertex indexed by their two other corners, so the one-ring walk (paper
// section 3's neighbourhoods) can follow face after face: Mesh's rings and info's summary.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// The corner of t at vertex v (0, 1 or 2), -1 if t does not contain v.
inline int cornerOf(const Triangle& t, int v) {
  return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
}

// The corners that follow v in each of faces[0, count): face i runs v -> a[i] -> b[i].
inline void fanCorners(int v, const std::vector<Triangle>& triangles, const int* faces, int count,
                       std::vector<int>& a, std::vector<int>& b) {
  a.resize(count);
  b.resize(count);
  for (int i = 0; i < count; ++i) {
    const Triangle& t = triangles[faces[i]];
    const int c = cornerOf(t, v);
    a[i] = t[(c + 1) % 3];
    b[i] = t[(c + 2) % 3];
  }
}

// Whether faces (v, a[i], b[i]), i < k, make one closed, consistently oriented fan's corners:
// each a occurs once among the a's and once among the b's (the b's are then the a's
// permuted). Counted pairwise, with no sort and no copy: rings of scans hold about six faces.
inline bool cornersCloseAFan(const int* a, const int* b, int k) {
  for (int i = 0; i < k; ++i) {
    int inA = 0, inB = 0;
    for (int j = 0; j < k; ++j) {
      inA += a[j] == a[i];
      inB += b[j] == a[i];
    }
    if (inA != 1 || inB != 1) return false;
  }
  return true;
}

// One thread's scratch, reused vertex after vertex: every face i of the ring runs v -> a(i) ->
// b(i). Rings of scans hold about six faces, where a linear scan beats sorting them; larger
// ones (fans of a cone's apex) are looked up in sorted copies.
class RingFanIndex {
 public:
  // faces[0, count) are the triangles around v.
  void build(int v, const std::vector<Triangle>& triangles, const int* faces, int count) {
    fanCorners(v, triangles, faces, count, aOf_, bOf_);
    small_ = count <= 16;
    if (small_) return;
    byA_.resize(count);
    byB_.resize(count);
    for (int i = 0; i < count; ++i) {
      byA_[i] = {aOf_[i], i};
      byB_[i] = {bOf_[i], i};
    }
    std::sort(byA_.begin(), byA_.end());
    std::sort(byB_.begin(), byB_.end());
  }

  int count() const { return static_cast<int>(aOf_.size()); }
  int a(int i) const { return aOf_[i]; }
  int b(int i) const { return bOf_[i]; }
  // How many ring faces have `key` as their a (withA) or b (withB); `first` is the smallest
  // such face index, -1 if none.
  int withA(int key, int& first) const { return matches(aOf_, byA_, key, first); }
  int withB(int key, int& first) const { return matches(bOf_, byB_, key, first); }
  // Whether the ring is one closed, consistently oriented fan with distinct corners (every
  // interior vertex of a scan): each a is the a of one face and the b of another, and
  // following each face to the one whose a is its b goes round all of them. `order` is then
  // that walk from face 0, the order the general ring walk finds too.
  bool closedFanOrder(std::vector<int>& order) const {
    const int k = count();
    if (k < 3 || !small_) return false;
    const int* a = aOf_.data();
    const int* b = bOf_.data();
    if (!cornersCloseAFan(a, b, k)) return false;
    // The b's are the a's permuted: every face has exactly one successor.
    order.clear();
    int i = 0;
    do {
      order.push_back(i);
      int next = 0;
      while (a[next] != b[i]) ++next;
      i = next;
    } while (i != 0);
    return static_cast<int>(order.size()) == k;  // shorter: fans joined at v (non-manifold)
  }
  // How many ring faces have x as a corner: the faces on edge v -> x.
  int facesOn(int x) const {
    int faces = 0;
    for (size_t i = 0; i < aOf_.size(); ++i) faces += aOf_[i] == x || bOf_[i] == x;
    return faces;
  }

 private:
  int matches(const std::vector<int>& keys, const std::vector<std::pair<int, int>>& sorted, int key,
              int& first) const {
    if (small_) {
      int found = 0;
      first = -1;
      for (size_t i = 0; i < keys.size(); ++i)
        if (keys[i] == key && found++ == 0) first = static_cast<int>(i);
      return found;
    }
    const auto [lo, hi] =
        std::equal_range(sorted.begin(), sorted.end(), std::make_pair(key, -1),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
    first = lo != hi ? lo->second : -1;
    return static_cast<int>(hi - lo);
  }

  std::vector<int> aOf_, bOf_;
  std::vector<std::pair<int, int>> byA_, byB_;
  bool small_ = true;
};

}  // namespace meshwire::core
