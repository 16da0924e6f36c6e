// `info`'s figures in one parallel pass over the vertex -> faces table (paper section 3's
// one-rings, tallied per vertex rather than walked: the figures do not depend on ring order).
#include "core/mesh/mesh_summary.h"

#include <algorithm>
#include <atomic>
#include <numeric>
#include <utility>
#include <vector>

#include "core/mesh/bucket_sort.h"
#include "core/mesh/concurrent_union_find.h"
#include "core/mesh/edge_length_sum.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/phase_timer.h"
#include "core/mesh/ring_fan_index.h"

namespace meshwire::core {
namespace {

// What one block of vertices contributes, summed in block order afterwards.
struct BlockFigures {
  double lengthSum = 0.0;  // edge_length_sum.h's order within the block
  int directedEdges = 0;
  int boundaryEdges = 0;
  int nonManifoldEdges = 0;
};

// One thread's scratch: the neighbours x of v with the faces on either side of edge v-x
// counted, from the corners of v's faces. No ring walk: nothing here depends on the ring's
// order. Rings of scans hold about six faces, where comparing every pair beats sorting (and
// a sort of 12 keys stalls on its own stores); larger fans are sorted.
class NeighbourTally {
 public:
  struct Neighbour {
    int vertex;
    int asA;  // faces (v, x, *): edge v -> x runs along the face
    int asB;  // faces (v, *, x): edge x -> v runs along the face
  };

  // Tallies v's neighbours from its faces[0, count), into `neighbours` (in no fixed order).
  void build(int v, const std::vector<Triangle>& triangles, const int* faces, int count) {
    fanCorners(v, triangles, faces, count, aOf_, bOf_);
    neighbours.clear();
    if (count <= kPairwise) {
      if (!tallyClosedFan(count)) tallyPairwise(count);
    } else {
      tallySorted(count);
    }
  }

  std::vector<Neighbour> neighbours;

 private:
  static constexpr int kPairwise = 32;

  static int occurrences(const int* keys, int count, int x) {
    int found = 0;
    for (int i = 0; i < count; ++i) found += keys[i] == x;
    return found;
  }

  // The common case on a scan, a closed consistently oriented fan: every neighbour follows v
  // in one face and precedes it in another. False if the fan is not so.
  bool tallyClosedFan(int count) {
    if (!cornersCloseAFan(aOf_.data(), bOf_.data(), count)) return false;
    for (int i = 0; i < count; ++i) neighbours.push_back({aOf_[i], 1, 1});
    return true;
  }

  void tallyPairwise(int count) {
    const int* a = aOf_.data();
    const int* b = bOf_.data();
    for (int i = 0; i < count; ++i)
      if (occurrences(a, i, a[i]) == 0)
        neighbours.push_back({a[i], occurrences(a, count, a[i]), occurrences(b, count, a[i])});
    for (int i = 0; i < count; ++i)
      if (occurrences(a, count, b[i]) == 0 && occurrences(b, i, b[i]) == 0)
        neighbours.push_back({b[i], 0, occurrences(b, count, b[i])});
  }

  void tallySorted(int count) {
    keys_.resize(2 * static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
      keys_[2 * i] = uint64_t(aOf_[i]) << 1;
      keys_[2 * i + 1] = uint64_t(bOf_[i]) << 1 | 1;
    }
    std::sort(keys_.begin(), keys_.end());
    for (size_t i = 0; i < keys_.size();) {
      Neighbour n{static_cast<int>(keys_[i] >> 1), 0, 0};
      for (; i < keys_.size() && static_cast<int>(keys_[i] >> 1) == n.vertex; ++i)
        ++((keys_[i] & 1) ? n.asB : n.asA);
      neighbours.push_back(n);
    }
  }

  std::vector<int> aOf_, bOf_;
  std::vector<uint64_t> keys_;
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
  std::vector<BlockFigures> figures(static_cast<size_t>(vertexBlockCount(n)));
  forEachVertexBlock(
      n,
      [&](int block, int vBegin, int vEnd) {
        NeighbourTally tally;
        std::vector<int> upper;
        // Tallied in a local and stored once: the blocks are handed out one at a time, so the
        // two threads work on neighbouring blocks, whose entries share a cache line (written
        // there for every vertex, the pass took twice as long).
        BlockFigures out;
        for (int v = vBegin; v < vEnd; ++v) {
          const int begin = vfOffsets[v], count = vfOffsets[v + 1] - begin;
          if (count == 0) continue;
          tally.build(v, triangles, vfFaces.data() + begin, count);
          out.directedEdges += static_cast<int>(tally.neighbours.size());
          upper.clear();
          for (const NeighbourTally::Neighbour& x : tally.neighbours) {
            if (x.vertex < v) continue;  // counted at x
            const int faces = x.asA + x.asB;
            if (faces == 1) ++out.boundaryEdges;
            if (faces > 2) ++out.nonManifoldEdges;
            if (faces == 2 && x.asA != 1) inconsistent.store(true, std::memory_order_relaxed);
            upper.push_back(x.vertex);
            unite(v, x.vertex);
          }
          sortSmall(upper.data(), upper.data() + upper.size());
          out.lengthSum +=
              upperEdgeLengthSum(points, v, upper.data(), static_cast<int>(upper.size()));
        }
        figures[block] = out;
      },
      [&] { return inconsistent.load(std::memory_order_relaxed); });
  // Summed in block order: the rounding of Mesh's own sum (edge_length_sum.h).
  double lengthSum = 0.0;
  int directedEdges = 0;
  MeshSummary s;
  for (const BlockFigures& chunk : figures) {
    lengthSum += chunk.lengthSum;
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
  std::vector<std::pair<int, int>> counts(static_cast<size_t>(vertexBlockCount(n)));
  forEachVertexBlock(
      n,
      [&](int block, int vBegin, int vEnd) {
        int roots = 0, isolated = 0;
        for (int v = vBegin; v < vEnd; ++v) {
          if (vfOffsets[v + 1] == vfOffsets[v])
            ++isolated;
          else if (parentOf[v] == v)
            ++roots;
        }
        counts[block] = {roots, isolated};
      },
      [] { return false; });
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
