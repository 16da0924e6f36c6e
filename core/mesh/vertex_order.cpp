// Morton order of vertex positions and the renumbering it induces.
#include "core/mesh/vertex_order.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {
namespace {

// Spreads the low 21 bits of x so two zero bits follow each one.
uint64_t spreadBits(uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::vector<int> mortonOrder(const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> newOfOld;
  assignLarge(newOfOld, points.size());
  if (n == 0) return newOfOld;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double scale = double((1 << 21) - 1) / extent;
  std::vector<std::pair<uint64_t, int>> keys;
  assignLarge(keys, points.size());
  parallelFor(n, [&](int b, int e) {
    for (int i = b; i < e; ++i) {
      const Vec3 q = (points[i] - lo) * scale;
      keys[i] = {spreadBits(uint64_t(q.x())) | spreadBits(uint64_t(q.y())) << 1 |
                     spreadBits(uint64_t(q.z())) << 2,
                 i};
    }
  });
  // Each worker sorts a slice, then the slices are merged pairwise: the same order as one
  // sort (the pairs are distinct), on every core.
  const int parts = std::max(1, std::min(workerCount(), n / 65536));
  std::vector<int> bounds(static_cast<size_t>(parts) + 1);
  for (int p = 0; p <= parts; ++p) bounds[p] = static_cast<int>(int64_t{n} * p / parts);
  parallelFor(
      parts,
      [&](int b, int e) {
        for (int p = b; p < e; ++p)
          std::sort(keys.begin() + bounds[p], keys.begin() + bounds[p + 1]);
      },
      1);
  for (int width = 1; width < parts; width *= 2)
    for (int p = 0; p + width < parts; p += 2 * width)
      std::inplace_merge(keys.begin() + bounds[p], keys.begin() + bounds[p + width],
                         keys.begin() + bounds[std::min(parts, p + 2 * width)]);
  parallelFor(n, [&](int b, int e) {
    for (int i = b; i < e; ++i) newOfOld[keys[i].second] = i;
  });
  return newOfOld;
}

void applyVertexOrder(MeshGeometry& geometry, const std::vector<int>& newOfOld) {
  const int n = static_cast<int>(geometry.points.size());
  std::vector<Vec3> points;
  assignLarge(points, geometry.points.size());
  parallelFor(n, [&](int b, int e) {
    for (int i = b; i < e; ++i) points[newOfOld[i]] = geometry.points[i];
  });
  geometry.points.swap(points);
  std::vector<Vec3>().swap(points);
  const int m = static_cast<int>(geometry.triangles.size());
  parallelFor(m, [&](int b, int e) {
    for (int f = b; f < e; ++f)
      for (int& v : geometry.triangles[f]) v = newOfOld[v];
  });
  // Triangles by their smallest vertex, ties in input order: a counting sort gives what a
  // stable sort does in linear time.
  std::vector<int> start(static_cast<size_t>(n) + 1, 0);
  auto key = [](const Triangle& t) { return std::min({t[0], t[1], t[2]}); };
  for (const Triangle& t : geometry.triangles) ++start[key(t) + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Triangle> sorted;
  assignLarge(sorted, geometry.triangles.size());
  for (const Triangle& t : geometry.triangles) sorted[start[key(t)]++] = t;
  geometry.triangles.swap(sorted);
}

}  // namespace meshwire::core
