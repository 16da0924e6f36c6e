// The Steiner graph of a band and Dijkstra in it (ALGORITHMS.md section 8, step 2; Lanthier,
// Maheshwari & Sack 2001): node ids over the band, pieces costed as relaxed (nothing stored).
#include <algorithm>
#include <functional>
#include <limits>
#include <utility>

#include "core/refine/path_refiner.h"

namespace meshwire::core {

// Node ids: band vertices [0, nv), then k Steiner points per band edge, then the two free
// slots (seeds inside a triangle). nv and the edge count are the band's at search time.
PathRefiner::Node PathRefiner::steinerNode(int edge, int j) const {
  return {1, edge, static_cast<double>(j + 1) / (options_.steinerPoints + 1)};
}

int PathRefiner::steinerId(int edge, int j) const {
  return searchVertices_ + edge * options_.steinerPoints + j;
}

int PathRefiner::freeId(int slot) const { return searchVertices_ + searchSteiner_ + slot; }

PathRefiner::Node PathRefiner::nodeOfId(int id) const {
  if (id < searchVertices_) return {0, id, 0.0};
  if (id < searchVertices_ + searchSteiner_) {
    const int k = options_.steinerPoints, local = id - searchVertices_;
    return steinerNode(local / k, local % k);
  }
  return {2, id - searchVertices_ - searchSteiner_, 0.0};
}

std::vector<int> PathRefiner::shortestNodePath(int source, int target,
                                               std::vector<int>& pieceTriangles) {
  const int stride = 3 + 3 * options_.steinerPoints;
  const int n = searchVertices_ + searchSteiner_ + 2;
  dist_.assign(n, std::numeric_limits<double>::infinity());
  parent_.assign(n, -1);
  parentTri_.assign(n, -1);
  done_.assign(n, 0);
  const bool midpoint = options_.graphQuadrature == 1;
  // A min-heap of (distance, node) in a vector kept between searches (no allocation per
  // segment); popped in that total order, as a priority_queue would.
  const auto later = std::greater<std::pair<double, int>>();
  heap_.clear();
  auto push = [&](double c, int w) {
    heap_.push_back({c, w});
    std::push_heap(heap_.begin(), heap_.end(), later);
  };
  dist_[source] = 0.0;
  push(0.0, source);
  // Relaxes every node of band triangle lt from u (barycentric bu, position pu there).
  auto relax = [&](int u, double d, int lt, const Eigen::Vector3d& bu, const Vec3& pu) {
    const DensityPatch& p = patch(lt);
    // No piece in lt costs less than its length times this: most relaxations fail, and a
    // piece that cannot beat its end's distance even at the bound is skipped before the
    // square root and rho. The margin (1e-12 of the end's distance, far above rounding) keeps
    // every skipped piece one whose full cost would not have improved: the same search.
    const double bound = inverseL_ * density_.rhoLowerBound(p);
    auto visit = [&](int w, const Eigen::Vector3d& bw, const Vec3& pw) {
      if (w == u || done_[w]) return;
      const double known = dist_[w];
      if (known <= d) return;  // rho > 0: no piece lowers d
      if (bound > 0.0 && known < std::numeric_limits<double>::infinity()) {
        const double gap = known - d + 1e-12 * known;
        if ((pw - pu).squaredNorm() * (bound * bound) >= gap * gap) return;
      }
      double c;
      if (midpoint) {
        const Vec3 delta = pw - pu;
        const double length = delta.norm();
        c = length > 0.0 ? d + length * inverseL_ * density_.rho(p, 0.5 * (bu + bw), delta / length)
                         : d;
      } else {
        c = d + pieceCost(density_, p, bu, bw, inverseL_);
      }
      if (c < dist_[w]) {
        dist_[w] = c;
        parent_[w] = u;
        parentTri_[w] = lt;
        push(c, w);
      }
    };
    const size_t base = static_cast<size_t>(lt) * stride;
    for (int j = 0; j < stride; ++j)
      visit(triNodes_[base + j], triNodeBary_[base + j], triNodePos_[base + j]);
    for (int slot = 0; slot < 2; ++slot)
      if (freeUsed_[slot] && freeTriangle_[slot] == triangles_[lt])
        visit(freeId(slot), free_[slot].barycentric, free_[slot].position);
  };
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [d, u] = heap_.back();
    heap_.pop_back();
    if (done_[u]) continue;
    done_[u] = 1;
    if (u == target) break;
    const Node nu = nodeOfId(u);
    if (nu.kind == 2) {
      relax(u, d, localTriangle(freeTriangle_[nu.index]), free_[nu.index].barycentric,
            free_[nu.index].position);
      continue;
    }
    const std::vector<int>& offsets = nu.kind == 0 ? vertexTriOffsets_ : edgeTriOffsets_;
    const std::vector<int>& tris = nu.kind == 0 ? vertexTris_ : edgeTris_;
    for (int i = offsets[nu.index]; i < offsets[nu.index + 1]; ++i) {
      const int lt = tris[i];
      // u's own entry in lt's table gives its weights and position there.
      const size_t base = static_cast<size_t>(lt) * stride;
      const int j = static_cast<int>(
          std::find(triNodes_.begin() + base, triNodes_.begin() + base + stride, u) -
          (triNodes_.begin() + base));
      relax(u, d, lt, triNodeBary_[base + j], triNodePos_[base + j]);
    }
  }
  std::vector<int> ids;
  if (!done_[target]) return ids;
  for (int x = target; x >= 0; x = parent_[x]) ids.push_back(x);
  std::reverse(ids.begin(), ids.end());
  pieceTriangles.clear();
  for (size_t i = 1; i < ids.size(); ++i) pieceTriangles.push_back(parentTri_[ids[i]]);
  return ids;
}

}  // namespace meshwire::core
