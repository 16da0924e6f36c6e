// Morton order of vertex positions and the renumbering it induces.
#include "core/mesh/vertex_order.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "core/mesh/bucket_sort.h"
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

// (Morton key, index) of every point, sorted. A counting sort by the key's top 16 bits (on
// every core, the key computed again where it is placed rather than kept in a second array),
// then each bucket sorted on its own: the order of one sort of the pairs (they are distinct).
// The merge of the 2.4M bunny's points took 99-112 ms sorting halves and merging them, 69-77
// ms so. A cloud that fills one bucket (a far outlier) sorts it on one core.
std::vector<std::pair<uint64_t, int>> sortedMortonKeys(const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<std::pair<uint64_t, int>> keys;
  if (n == 0) return keys;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double scale = double((1 << 21) - 1) / extent;
  auto keyOf = [&](int i) {
    const Vec3 q = (points[i] - lo) * scale;
    return spreadBits(uint64_t(q.x())) | spreadBits(uint64_t(q.y())) << 1 |
           spreadBits(uint64_t(q.z())) << 2;
  };
  constexpr int kTopBits = 16, kShift = 63 - kTopBits;
  const std::vector<int> offsets = stableBucketSort(
      n, 1 << kTopBits, [&](int i, auto&& emit) { emit(static_cast<int>(keyOf(i) >> kShift)); },
      [&](size_t total) { assignLarge(keys, total); },
      [&](int i, int slot) {
        keys[slot] = {keyOf(i), i};
      });
  // Buckets in runs of about equal size, one run a task: a mesh fills few of the buckets.
  const int runs = std::max(1, std::min(4 * workerCount(), n / 65536));
  std::vector<int> runStart(static_cast<size_t>(runs) + 1, 1 << kTopBits);
  for (int b = 0, r = 0; b <= (1 << kTopBits) && r <= runs; ++b)
    while (r <= runs && int64_t{offsets[b]} * runs >= int64_t{n} * r) runStart[r++] = b;
  parallelFor(
      runs,
      [&](int rb, int re) {
        for (int b = runStart[rb]; b < runStart[re]; ++b)
          std::sort(keys.begin() + offsets[b], keys.begin() + offsets[b + 1]);
      },
      1);
  return keys;
}

}  // namespace

std::vector<int> mortonOrder(const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> newOfOld;
  assignLarge(newOfOld, points.size());
  const std::vector<std::pair<uint64_t, int>> keys = sortedMortonKeys(points);
  parallelFor(n, [&](int b, int e) {
    for (int i = b; i < e; ++i) newOfOld[keys[i].second] = i;
  });
  return newOfOld;
}

MergedOrder mergeInMortonOrder(const std::vector<Vec3>& points) {
  std::vector<std::pair<uint64_t, int>> keys = sortedMortonKeys(points);
  const size_t n = points.size();
  MergedOrder out;
  assignLarge(out.vertexOfPoint, n);
  std::vector<int> firstOfVertex;
  assignLarge(firstOfVertex, n);
  // Runs of equal keys hold a point or two; within one, a point is compared with the distinct
  // points already met there (in index order, so the first one met has the smallest index).
  // A long run (many copies of one point) is sorted by position instead of compared pairwise.
  int vertices = 0;
  std::vector<std::pair<int, int>> longRun;  // (index, representative)
  for (size_t runBegin = 0, runEnd = 0; runBegin < n; runBegin = runEnd) {
    runEnd = runBegin + 1;
    while (runEnd < n && keys[runEnd].first == keys[runBegin].first) ++runEnd;
    if (runEnd - runBegin <= 32) {
      for (size_t s = runBegin; s < runEnd; ++s) {
        const int i = keys[s].second;
        int vertex = -1;
        for (size_t r = runBegin; r < s && vertex < 0; ++r) {
          const int j = keys[r].second;
          if (firstOfVertex[out.vertexOfPoint[j]] == j && points[j] == points[i])
            vertex = out.vertexOfPoint[j];
        }
        if (vertex < 0) {
          vertex = vertices++;
          firstOfVertex[vertex] = i;
        }
        out.vertexOfPoint[i] = vertex;
      }
      continue;
    }
    std::vector<int> byPosition;
    for (size_t s = runBegin; s < runEnd; ++s) byPosition.push_back(keys[s].second);
    auto less = [&](int a, int b) {
      const Vec3 &p = points[a], &q = points[b];
      if (p.x() != q.x()) return p.x() < q.x();
      if (p.y() != q.y()) return p.y() < q.y();
      if (p.z() != q.z()) return p.z() < q.z();
      return a < b;
    };
    std::sort(byPosition.begin(), byPosition.end(), less);
    longRun.clear();
    for (size_t k = 0; k < byPosition.size(); ++k) {
      const bool first = k == 0 || points[byPosition[k]] != points[byPosition[k - 1]];
      longRun.push_back({byPosition[k], first ? byPosition[k] : longRun.back().second});
    }
    std::sort(longRun.begin(), longRun.end());
    for (const auto& [i, representative] : longRun) {
      if (representative == i) {
        firstOfVertex[vertices] = i;
        out.vertexOfPoint[i] = vertices++;
      } else {
        out.vertexOfPoint[i] = out.vertexOfPoint[representative];  // representative < i
      }
    }
  }
  // The keys go before the points are allocated, so the points can take their pages: on this
  // VM a load's untouched pages cost it more time than its sorting (README, Performance).
  std::vector<std::pair<uint64_t, int>>().swap(keys);
  firstOfVertex.resize(static_cast<size_t>(vertices));
  assignLarge(out.points, static_cast<size_t>(vertices));
  assignLarge(out.firstPointOfVertex, static_cast<size_t>(vertices));
  parallelFor(vertices, [&](int b, int e) {
    for (int v = b; v < e; ++v) {
      out.points[v] = points[firstOfVertex[v]];
      out.firstPointOfVertex[v] = firstOfVertex[v];
    }
  });
  return out;
}

void sortTrianglesBySmallestVertex(std::vector<Triangle>& triangles, int vertexCount) {
  // A counting sort gives what a stable sort does, in linear time (on every core).
  std::vector<Triangle> sorted;
  stableBucketSort(
      static_cast<int>(triangles.size()), vertexCount,
      [&](int f, auto&& emit) {
        const Triangle& t = triangles[f];
        emit(std::min({t[0], t[1], t[2]}));
      },
      [&](size_t total) { assignLarge(sorted, total); },
      [&](int f, int slot) { sorted[slot] = triangles[f]; });
  triangles.swap(sorted);
}

void applyVertexOrder(MeshGeometry& geometry, const std::vector<int>& newOfOld) {
  const int n = static_cast<int>(geometry.points.size());
  std::vector<Vec3> points;
  assignLarge(points, geometry.points.size(), Vec3::Zero().eval());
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
  // Triangles by their smallest vertex, ties in input order.
  sortTrianglesBySmallestVertex(geometry.triangles, n);
}

}  // namespace meshwire::core
