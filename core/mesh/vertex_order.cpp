// Morton order of vertex positions and the renumbering it induces.
#include "core/mesh/vertex_order.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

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
  const size_t n = points.size();
  std::vector<int> newOfOld(n);
  if (n == 0) return newOfOld;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double scale = double((1 << 21) - 1) / extent;
  std::vector<std::pair<uint64_t, int>> keys(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 q = (points[i] - lo) * scale;
    keys[i] = {spreadBits(uint64_t(q.x())) | spreadBits(uint64_t(q.y())) << 1 |
                   spreadBits(uint64_t(q.z())) << 2,
               static_cast<int>(i)};
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 0; i < n; ++i) newOfOld[keys[i].second] = static_cast<int>(i);
  return newOfOld;
}

void applyVertexOrder(MeshGeometry& geometry, const std::vector<int>& newOfOld) {
  std::vector<Vec3> points(geometry.points.size());
  for (size_t i = 0; i < points.size(); ++i) points[newOfOld[i]] = geometry.points[i];
  geometry.points.swap(points);
  for (Triangle& t : geometry.triangles)
    for (int& v : t) v = newOfOld[v];
  std::stable_sort(geometry.triangles.begin(), geometry.triangles.end(),
            [](const Triangle& a, const Triangle& b) {
              return std::min({a[0], a[1], a[2]}) < std::min({b[0], b[1], b[2]});
            });
}

}  // namespace meshwire::core
