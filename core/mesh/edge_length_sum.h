// The sum of a mesh's edge lengths in one fixed order that any thread count reproduces, so the
// mean edge length L (paper section 3's scale) is the same bits from Mesh and from `info`.
#pragma once

#include <algorithm>
#include <atomic>
#include <vector>

#include "core/mesh/mesh_types.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {

// The order: each edge {u, v} counts once at its smaller end u; u's edges are added in
// increasing v (its ring order would tie the sum to how the ring was walked); the vertices of a
// block of kEdgeLengthBlock add up in order, and the blocks' sums in order.
constexpr int kEdgeLengthBlock = 1 << 14;

// |p_u - p_v| summed over upper[0, count), which must be u's neighbours v > u in increasing
// order.
inline double upperEdgeLengthSum(const std::vector<Vec3>& points, int u, const int* upper,
                                 int count) {
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += (points[u] - points[upper[i]]).norm();
  return sum;
}

// Sorts a vertex's few upper neighbours (six or so on a scan, where insertion sort wins).
inline void sortSmall(int* begin, int* end) {
  if (end - begin < 2) return;  // also an empty vector's null data(): no offset from it
  if (end - begin > 16) {
    std::sort(begin, end);
    return;
  }
  // Shifting rather than swapping: swapped neighbours compile to paired loads that wait on
  // the previous iteration's stores.
  for (int* i = begin + 1; i < end; ++i) {
    const int key = *i;
    int* j = i;
    for (; j > begin && j[-1] > key; --j) *j = j[-1];
    *j = key;
  }
}

inline int vertexBlockCount(int vertexCount) {
  return (vertexCount + kEdgeLengthBlock - 1) / kEdgeLengthBlock;
}

// Calls body(block, vBegin, vEnd) for every block of kEdgeLengthBlock vertices, the blocks
// handed out one at a time across the workers (a core another process takes for a while delays
// its current block only, not a fixed half of the mesh); no block is started once stop() holds.
// The caller keeps each block's results by its index and adds them in block order.
template <typename Body, typename Stop>
void forEachVertexBlock(int vertexCount, Body&& body, Stop&& stop) {
  const int blocks = vertexBlockCount(vertexCount);
  std::atomic<int> next{0};
  parallelFor(
      workerCount(),
      [&](int, int) {
        for (int b = next++; b < blocks && !stop(); b = next++)
          body(b, b * kEdgeLengthBlock, std::min(vertexCount, (b + 1) * kEdgeLengthBlock));
      },
      1);
}

// The blocks' sums, each blockSum(vBegin, vEnd) (the in-order sum of upperEdgeLengthSum over
// [vBegin, vEnd)), added in block order.
template <typename BlockSum>
double sumEdgeLengthsInBlocks(int vertexCount, BlockSum&& blockSum) {
  std::vector<double> sums(static_cast<size_t>(vertexBlockCount(vertexCount)), 0.0);
  forEachVertexBlock(
      vertexCount, [&](int b, int vBegin, int vEnd) { sums[b] = blockSum(vBegin, vEnd); },
      [] { return false; });
  double total = 0.0;
  for (const double s : sums) total += s;
  return total;
}

}  // namespace meshwire::core
