// `info`'s figures in one parallel pass over the vertex -> faces table (paper section 3: the
// same one-ring walk as Mesh's, kept only as long as a vertex's edges are counted).
#include "core/mesh/mesh_summary.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <utility>
#include <vector>

#include "core/mesh/bucket_sort.h"
#include "core/mesh/concurrent_union_find.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/phase_timer.h"
#include "core/mesh/ring_fan_index.h"

namespace meshwire::core {
namespace {

constexpr int kChunkVertices = 1 << 14;

// What one block of vertices contributes, summed in block order afterwards: the edge lengths
// are kept in CSR edge order so their sum rounds as Mesh's serial loop does.
struct ChunkFigures {
  std::vector<double> lengths;  // edges u -> v with u < v, in ring order
  int directedEdges = 0;
  int boundaryEdges = 0;
  int nonManifoldEdges = 0;
};

// One thread's scratch for the ring walk. The walk is Mesh::buildRings's, minus what it stores
// (ring faces, links, flags): the neighbours come out in the order Mesh's CSR lists them.
class RingWalker {
 public:
  // Appends v's neighbours in Mesh's CSR order to `ring` (cleared first).
  void walk(int v, const std::vector<Triangle>& triangles, const int* faces, int count) {
    fan_.build(v, triangles, faces, count);
    used_.assign(count, 0);
    ring.clear();
    starts_.clear();
    // Open fan ends (no face precedes them) first, in face order, then whatever is left.
    for (int i = 0; i < count; ++i) {
      int first = -1;
      if (fan_.withB(fan_.a(i), first) == 0) starts_.push_back(i);
    }
    for (int i = 0; i < count; ++i) starts_.push_back(i);
    for (const int start : starts_) {
      if (used_[start]) continue;
      int i = start;
      push(fan_.a(i));
      while (true) {
        used_[i] = 1;
        push(fan_.b(i));
        int first = -1;
        const int next = fan_.withA(fan_.b(i), first) == 1 ? first : -1;
        if (next < 0 || used_[next]) break;
        i = next;
      }
    }
  }

  // Ring faces (v, a, b) with a == x and with b == x.
  std::pair<int, int> facesOn(int x) const {
    int asA = 0, asB = 0;
    for (int i = 0; i < fan_.count(); ++i) {
      asA += fan_.a(i) == x;
      asB += fan_.b(i) == x;
    }
    return {asA, asB};
  }

  std::vector<int> ring;

 private:
  void push(int x) {
    if (std::find(ring.begin(), ring.end(), x) == ring.end()) ring.push_back(x);
  }

  RingFanIndex fan_;
  std::vector<int> starts_;
  std::vector<uint8_t> used_;
};

}  // namespace

MeshSummary summaryOf(const Mesh& mesh) {
  MeshSummary s;
  s.vertices = mesh.vertexCount();
  s.triangles = mesh.triangleCount();
  s.edges = mesh.undirectedEdgeCount();
  s.boundaryEdges = mesh.boundaryEdgeCount();
  s.nonManifoldEdges = mesh.nonManifoldEdgeCount();
  s.components = mesh.componentCount();
  s.isolatedVertices = mesh.isolatedVertexCount();
  s.meanEdgeLength = mesh.meanEdgeLength();
  s.bbox = mesh.bbox();
  s.flippedFaces = mesh.flippedFaceCount();
  return s;
}

MeshSummary summarizeMesh(MeshGeometry geometry) {
  PhaseTimer timer;
  validateMeshArrays(geometry.points, geometry.triangles);
  timer.mark("validate");
  const std::vector<Vec3>& points = geometry.points;
  const std::vector<Triangle>& triangles = geometry.triangles;
  const int n = static_cast<int>(points.size());
  std::vector<int> vfFaces;
  std::vector<int> vfOffsets = stableBucketSort(
      static_cast<int>(triangles.size()), n,
      [&](int f, auto&& emit) {
        for (int v : triangles[f]) emit(v);
      },
      [&](size_t total) { assignLarge(vfFaces, total); },
      [&](int f, int slot) { vfFaces[slot] = f; });
  timer.mark("vertex faces");

  // Components by the mesh build's lock-free union-find, fed by the walk's edges.
  std::vector<int> parentOf;
  ConcurrentUnionFind sets(parentOf);
  sets.reset(n);
  auto unite = [&](int u, int w) { sets.unite(u, w); };

  // A manifold edge whose two faces run along it in the same direction means orientation
  // would flip faces (and reorder rings): then only the full build gives the figures.
  std::atomic<bool> inconsistent{false};
  const int chunks = (n + kChunkVertices - 1) / kChunkVertices;
  std::vector<ChunkFigures> figures(static_cast<size_t>(chunks));
  // Blocks are handed out one at a time: a core that another process takes for a while
  // delays its current block only, not a fixed half of the mesh.
  std::atomic<int> nextChunk{0};
  parallelFor(
      workerCount(),
      [&](int, int) {
        RingWalker walker;
        for (int c = nextChunk++; c < chunks && !inconsistent.load(std::memory_order_relaxed);
             c = nextChunk++) {
          ChunkFigures& out = figures[c];
          const int vBegin = c * kChunkVertices, vEnd = std::min(n, vBegin + kChunkVertices);
          // About half the ring of each vertex lies above it; one more for an open fan.
          out.lengths.reserve(
              static_cast<size_t>((vfOffsets[vEnd] - vfOffsets[vBegin]) / 2 + (vEnd - vBegin)));
          for (int v = vBegin; v < vEnd; ++v) {
            const int begin = vfOffsets[v], count = vfOffsets[v + 1] - begin;
            if (count == 0) continue;
            walker.walk(v, triangles, vfFaces.data() + begin, count);
            out.directedEdges += static_cast<int>(walker.ring.size());
            for (const int x : walker.ring) {
              if (x < v) continue;  // counted at x
              const auto [asA, asB] = walker.facesOn(x);
              const int faces = asA + asB;
              if (faces == 1) ++out.boundaryEdges;
              if (faces > 2) ++out.nonManifoldEdges;
              if (faces == 2 && asA != 1) inconsistent.store(true, std::memory_order_relaxed);
              out.lengths.push_back((points[v] - points[x]).norm());
              unite(v, x);
            }
          }
        }
      },
      1);
  // Summed in block order, each block in CSR order: the rounding of Mesh's serial loop.
  double lengthSum = 0.0;
  int directedEdges = 0;
  MeshSummary s;
  for (ChunkFigures& chunk : figures) {
    for (const double length : chunk.lengths) lengthSum += length;
    std::vector<double>().swap(chunk.lengths);
    directedEdges += chunk.directedEdges;
    s.boundaryEdges += chunk.boundaryEdges;
    s.nonManifoldEdges += chunk.nonManifoldEdges;
  }
  timer.mark("summary rings");
  if (inconsistent.load()) {
    std::vector<int>().swap(vfFaces);
    std::vector<int>().swap(vfOffsets);
    std::vector<int>().swap(parentOf);
    MeshSummary full = summaryOf(Mesh(std::move(geometry)));
    full.fromFullMesh = true;
    return full;
  }

  s.vertices = n;
  s.triangles = static_cast<int>(triangles.size());
  s.edges = directedEdges / 2;
  s.meanEdgeLength = directedEdges > 0 ? lengthSum / (directedEdges / 2) : 0.0;
  // A root is its set's smallest vertex (parentOf[root] == root once every union is done).
  std::vector<std::pair<int, int>> counts(static_cast<size_t>(chunks));
  parallelFor(
      chunks,
      [&](int cb, int ce) {
        for (int c = cb; c < ce; ++c) {
          int roots = 0, isolated = 0;
          const int vEnd = std::min(n, (c + 1) * kChunkVertices);
          for (int v = c * kChunkVertices; v < vEnd; ++v) {
            if (vfOffsets[v + 1] == vfOffsets[v])
              ++isolated;
            else if (parentOf[v] == v)
              ++roots;
          }
          counts[c] = {roots, isolated};
        }
      },
      1);
  for (const auto& [roots, isolated] : counts) {
    s.components += roots;
    s.isolatedVertices += isolated;
  }
  timer.mark("components");
  // Serial, as Mesh's: min/max of -0 and +0 keep the first one met.
  if (!points.empty()) {
    s.bbox.min = s.bbox.max = points[0];
    for (const Vec3& p : points) {
      s.bbox.min = s.bbox.min.cwiseMin(p);
      s.bbox.max = s.bbox.max.cwiseMax(p);
    }
  }
  timer.mark("bbox");
  return s;
}

}  // namespace meshwire::core
