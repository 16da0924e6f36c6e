// Topology construction for Mesh: validation, consistent orientation, CSR one-rings,
// edge data, components and per-face/per-vertex geometry. Everything is O(n * valence).
#include "core/mesh/mesh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <string>

#include "core/mesh/bucket_sort.h"
#include "core/mesh/concurrent_union_find.h"
#include "core/mesh/coordinate_check.h"
#include "core/mesh/edge_length_sum.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/phase_timer.h"
#include "core/mesh/ring_fan_index.h"

namespace meshwire::core {
namespace {

// Vertex -> incident faces, as CSR, each list in face order (a counting sort: linear time, no
// hashing; on every core).
void buildVertexFaces(int vertexCount, const std::vector<Triangle>& triangles,
                      std::vector<int>& offsets, std::vector<int>& faces) {
  offsets = stableBucketSort(
      static_cast<int>(triangles.size()), vertexCount,
      [&](int f, auto&& emit) {
        for (int v : triangles[f]) emit(v);
      },
      [&](size_t total) { assignLarge(faces, total); }, [&](int f, int slot) { faces[slot] = f; });
}

constexpr uint32_t kNoFace = ~uint32_t{0};

}  // namespace

Mesh::Mesh(MeshGeometry geometry)
    : points_(std::move(geometry.points)), triangles_(std::move(geometry.triangles)) {
  PhaseTimer timer;
  validate();
  timer.mark("validate");
  std::vector<int> vfOffsets, vfFaces;
  buildVertexFaces(vertexCount(), triangles_, vfOffsets, vfFaces);
  timer.mark("vertex faces");
  std::vector<uint32_t> across;
  buildAcrossAndValences(vfOffsets, vfFaces, across);
  timer.mark("across+valences");
  const std::vector<uint8_t> faceOrientable = orientFaces(across);
  std::vector<uint32_t>().swap(across);
  timer.mark("orient");
  buildRings(std::move(vfOffsets), std::move(vfFaces));
  timer.mark("rings");
  buildEdgeData();
  timer.mark("edge data");
  buildComponents(faceOrientable);
  timer.mark("components");
  buildBoundingBox();
  timer.mark("bbox");
}

// Both checks look for the first bad element on every core; the message names the first one
// in id order, as a serial scan would (parallelFindFirst).
void validateMeshArrays(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles) {
  const int n = static_cast<int>(points.size());
  const int m = static_cast<int>(triangles.size());
  if (const int v =
          parallelFindFirst(n, [&](int i) { return pointProblem(points[i]).has_value(); });
      v < n)
    throw InvalidMesh("vertex " + std::to_string(v) + " has " + *pointProblem(points[v]));
  auto bad = [&](const Triangle& t) {
    for (int v : t)
      if (v < 0 || v >= n) return true;
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
  };
  if (const int f = parallelFindFirst(m, [&](int i) { return bad(triangles[i]); }); f < m) {
    const Triangle& t = triangles[f];
    for (int v : t) {
      if (v < 0 || v >= n)
        throw InvalidMesh("triangle " + std::to_string(f) + " refers to vertex " +
                          std::to_string(v) + ", but the mesh has " + std::to_string(n) +
                          " vertices");
    }
    throw InvalidMesh("triangle " + std::to_string(f) + " repeats a vertex");
  }
}

void Mesh::validate() const { validateMeshArrays(points_, triangles_); }

VertexId Mesh::edgeSource(EdgeId e) const {
  // The last vertex whose range starts at or before e (empty ranges start after it).
  const auto it = std::upper_bound(edgeOffsets_.begin(), edgeOffsets_.end(), e);
  return static_cast<VertexId>(it - edgeOffsets_.begin()) - 1;
}

EdgeId Mesh::findEdge(VertexId u, VertexId v) const {
  for (EdgeId e = edgeBegin(u); e < edgeEnd(u); ++e)
    if (edgeTargets_[e] == v) return e;
  return -1;
}

// The face across each edge, and each vertex's number of distinct neighbours, from one pass
// over the vertices before orientation (neither depends on it: a flip swaps two corners, not
// the face's vertex set). Each edge is looked up at its smaller endpoint, among the few faces
// already loaded there, instead of from both ends through the triangle array (that lookup
// was a fifth of the mesh build at 2.4M vertices). Vertices are independent: every core.
//
// across[3f + k]: 2 g + s for the one other face g on edge (t[k], t[k+1]) of face f as given,
// s = 1 when g runs along the edge in the same direction; kNoFace for a boundary or
// non-manifold edge (orientation does not cross it). edgeOffsets_[v + 1] gets v's count.
void Mesh::buildAcrossAndValences(const std::vector<int>& vfOffsets,
                                  const std::vector<int>& vfFaces, std::vector<uint32_t>& across) {
  const int n = vertexCount();
  assignLarge(across, size_t{3} * triangleCount());
  assignLarge(edgeOffsets_, static_cast<size_t>(n) + 1, 0);
  parallelFor(n, [&](int vb, int ve) {
    std::vector<int> aOf, bOf, cOf, distinct;
    std::vector<std::pair<int, int>> byCorner;  // (corner vertex, 2 i + side), large rings only
    for (int v = vb; v < ve; ++v) {
      const int begin = vfOffsets[v], count = vfOffsets[v + 1] - begin;
      aOf.resize(count);
      bOf.resize(count);
      cOf.resize(count);
      for (int i = 0; i < count; ++i) {
        const Triangle& t = triangles_[vfFaces[begin + i]];
        const int c = cornerOf(t, v);
        cOf[i] = c;
        aOf[i] = t[(c + 1) % 3];  // the face runs v -> a -> b
        bOf[i] = t[(c + 2) % 3];
      }
      // Rings of scans hold about six faces: linear scans beat sorting them.
      const bool small = count <= 16;
      distinct.clear();
      if (small) {
        for (int i = 0; i < count; ++i)
          for (int x : {aOf[i], bOf[i]})
            if (std::find(distinct.begin(), distinct.end(), x) == distinct.end())
              distinct.push_back(x);
      } else {
        distinct.insert(distinct.end(), aOf.begin(), aOf.end());
        distinct.insert(distinct.end(), bOf.begin(), bOf.end());
        std::sort(distinct.begin(), distinct.end());
        distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
        byCorner.clear();
        for (int i = 0; i < count; ++i) {
          byCorner.push_back({aOf[i], 2 * i});
          byCorner.push_back({bOf[i], 2 * i + 1});
        }
        std::sort(byCorner.begin(), byCorner.end());
      }
      edgeOffsets_[v + 1] = static_cast<int>(distinct.size());
      for (int i = 0; i < count; ++i) {
        const int f = vfFaces[begin + i];
        // Side 0: the edge v -> a, edge cOf[i] of the face; side 1: b -> v, edge cOf[i] + 2.
        for (int side = 0; side < 2; ++side) {
          const int x = side == 0 ? aOf[i] : bOf[i];
          if (x < v) continue;  // looked up at x
          int other = -1, found = 0;
          bool otherFromV = false;  // the other face runs v -> x
          auto consider = [&](int j, bool fromV) {
            if (j == i) return;
            ++found;
            other = j;
            otherFromV = fromV;
          };
          if (small) {
            for (int j = 0; j < count; ++j) {
              if (aOf[j] == x)
                consider(j, true);
              else if (bOf[j] == x)
                consider(j, false);
            }
          } else {
            auto it = std::lower_bound(byCorner.begin(), byCorner.end(), std::make_pair(x, -1));
            for (; it != byCorner.end() && it->first == x; ++it)
              consider(it->second >> 1, (it->second & 1) == 0);
          }
          uint32_t entry = kNoFace;
          if (found == 1) {
            const bool same = (side == 0) == otherFromV;
            entry = 2 * static_cast<uint32_t>(vfFaces[begin + other]) + (same ? 1 : 0);
          }
          across[3 * size_t(f) + (side == 0 ? cOf[i] : (cOf[i] + 2) % 3)] = entry;
        }
      }
    }
  });
  for (int v = 0; v < n; ++v) edgeOffsets_[v + 1] += edgeOffsets_[v];
}

// Breadth-first over faces across manifold edges: a neighbour that traverses the shared edge
// in the same direction is flipped. A conflict marks the component non-orientable. The faces
// across the edges come from buildAcrossAndValences; the search is one serial pass over them.
std::vector<uint8_t> Mesh::orientFaces(const std::vector<uint32_t>& across) {
  const int faceCount = triangleCount();
  // Scans and most files come consistently oriented: no manifold edge is run the same way by
  // both its faces. Then the search below flips nothing and finds every component orientable,
  // so it is skipped: serial, it took a tenth of a second at 2.4M vertices with a core idle.
  const int entries = static_cast<int>(across.size());
  if (parallelFindFirst(entries, [&](int i) { return across[i] != kNoFace && (across[i] & 1); }) ==
      entries) {
    std::vector<uint8_t> all;
    assignLarge(all, static_cast<size_t>(faceCount), uint8_t{1});
    return all;
  }
  std::vector<uint8_t> orientable;
  std::vector<int> faceComponent;
  assignLarge(faceComponent, static_cast<size_t>(faceCount), -1);
  std::vector<uint8_t> flipped;
  assignLarge(flipped, static_cast<size_t>(faceCount), uint8_t{0});
  std::vector<int> queue;
  assignLarge(queue, static_cast<size_t>(faceCount));
  size_t queued = 0;
  int components = 0;
  // The search reads only face-indexed tables: a flip reverses the face's run along each of
  // its edges, so two faces agree as given unless exactly one of them is flipped.
  for (int seed = 0; seed < faceCount; ++seed) {
    if (faceComponent[seed] >= 0) continue;
    const int c = components++;
    orientable.push_back(1);
    faceComponent[seed] = c;
    // `queue` is one array for every component: each face enters it once.
    size_t head = queued;
    queue[queued++] = seed;
    for (; head < queued; ++head) {
      const int f = queue[head];
      for (int k = 0; k < 3; ++k) {
        // Edges in the order of the face's current corners (after a flip, edge k is edge
        // 2 - k as given), so faces are reached in the same order as by walking its corners.
        const uint32_t entry = across[3 * size_t(f) + (flipped[f] ? 2 - k : k)];
        if (entry == kNoFace) continue;
        const int other = static_cast<int>(entry >> 1);
        const bool sameDirection = ((entry & 1) != 0) != (flipped[f] != flipped[other]);
        if (faceComponent[other] < 0) {
          if (sameDirection) {
            flipped[other] = 1;
            ++flippedFaces_;
          }
          faceComponent[other] = c;
          queue[queued++] = other;
        } else if (sameDirection) {
          orientable[c] = 0;
        }
      }
    }
  }
  parallelFor(faceCount, [&](int b, int e) {
    for (int f = b; f < e; ++f)
      if (flipped[f]) std::swap(triangles_[f][1], triangles_[f][2]);
  });
  std::vector<uint8_t> faceOrientable;
  assignLarge(faceOrientable, static_cast<size_t>(faceCount));
  parallelFor(faceCount, [&](int b, int e) {
    for (int f = b; f < e; ++f) faceOrientable[f] = orientable[faceComponent[f]];
  });
  return faceOrientable;
}

// One-rings: around v each face (v, a, b) in CCW order links a -> b; the next face CCW is
// the one whose `a` is this face's `b`. Fans are chained from their open ends first. Lookups
// go through sorted (key, face) pairs so a vertex of valence k costs O(k log k). Vertices are
// independent, so they are built on every core, straight into the CSR arrays placed by the
// valences of buildAcrossAndValences (no per-thread buffers, which held 60 MB at scan scale
// and stayed in the heap afterwards).
void Mesh::buildRings(std::vector<int>&& vfOffsets, std::vector<int>&& vfFaces) {
  const int n = vertexCount();
  // The ring faces are each vertex's faces reordered in place: the table becomes the rings
  // (no second 58 MB array to fault in at scan scale).
  ringOffsets_ = std::move(vfOffsets);
  ringFaces_ = std::move(vfFaces);
  assignLarge(ringLinked_, ringFaces_.size(), uint8_t{0});
  assignLarge(vertexFlags_, static_cast<size_t>(n), uint8_t{0});
  // edgeOffsets_ holds the valences already (buildAcrossAndValences).
  assignLarge(edgeTargets_, static_cast<size_t>(edgeOffsets_[n]));
  assignLarge(edgeFaceCounts_, static_cast<size_t>(edgeOffsets_[n]), uint8_t{0});

  const int chunks = std::max(1, std::min(64, n / 16384));
  const int chunkSize = (n + chunks - 1) / chunks;
  std::vector<int> boundaryEdges(static_cast<size_t>(chunks), 0);
  std::vector<int> nonManifoldEdges(static_cast<size_t>(chunks), 0);
  parallelFor(
      chunks,
      [&](int cb, int ce) {
        std::vector<int> faces, order, starts;
        std::vector<uint8_t> used, linked;
        RingFanIndex fan;
        for (int chunk = cb; chunk < ce; ++chunk) {
          const int vBegin = std::min(n, chunk * chunkSize), vEnd = std::min(n, vBegin + chunkSize);
          // Counted in locals, stored once: neighbouring chunks' counters share a cache line.
          int chunkBoundary = 0, chunkNonManifold = 0;
          for (int v = vBegin; v < vEnd; ++v) {
            const int begin = ringOffsets_[v], count = ringOffsets_[v + 1] - begin;
            faces.assign(ringFaces_.begin() + begin, ringFaces_.begin() + begin + count);
            // v's edges, in ring order, go to [edgeOffsets_[v], edgeOffsets_[v + 1]).
            VertexId* const ring = edgeTargets_.data() + edgeOffsets_[v];
            VertexId* ringEnd = ring;
            fan.build(v, triangles_, faces.data(), count);
            if (fan.closedFanOrder(order)) {
              // The walk below on such a fan: the neighbours are the faces' a's in ring order,
              // every face linked to the next, every edge on two faces (a third of the build).
              for (int t = 0; t < count; ++t) {
                ring[t] = fan.a(order[t]);
                ringFaces_[begin + t] = faces[order[t]];
                ringLinked_[begin + t] = 1;
              }
              std::fill(edgeFaceCounts_.data() + edgeOffsets_[v],
                        edgeFaceCounts_.data() + edgeOffsets_[v] + count, uint8_t{2});
              continue;
            }
            bool nonManifold = false, boundary = false;
            used.assign(count, 0);
            order.clear();
            linked.clear();
            // A neighbour is listed once, where it first appears (a ring holds a few dozen).
            auto pushNeighbour = [&](int x) {
              if (std::find(ring, ringEnd, x) == ringEnd) *ringEnd++ = x;
            };
            // Open fan ends (no face precedes them) first, in face order, then whatever is left.
            starts.clear();
            for (int i = 0; i < count; ++i) {
              int first = -1;
              const int found = fan.withB(fan.a(i), first);
              if (found == 0) starts.push_back(i);
              if (found > 1) nonManifold = true;
            }
            for (int i = 0; i < count; ++i) starts.push_back(i);
            int fans = 0;
            for (int start : starts) {
              if (used[start]) continue;
              ++fans;
              int i = start;
              const size_t fanBegin = order.size();
              pushNeighbour(fan.a(i));
              while (true) {
                used[i] = 1;
                order.push_back(i);
                pushNeighbour(fan.b(i));
                int first = -1;
                const int found = fan.withA(fan.b(i), first);
                if (found > 1) nonManifold = true;
                const int next = found == 1 ? first : -1;
                if (next >= 0 && !used[next]) {
                  linked.push_back(1);
                  i = next;
                  continue;
                }
                const bool closes = next == start && order.size() - fanBegin > 1;
                linked.push_back(closes ? 1 : 0);
                if (!closes) boundary = true;
                break;
              }
            }
            if (fans > 1) nonManifold = true;
            for (int i = 0; i < count; ++i) {
              ringFaces_[begin + i] = faces[order[i]];
              ringLinked_[begin + i] = linked[i];
            }
            vertexFlags_[v] = (boundary ? kBoundary : 0) | (nonManifold ? kNonManifold : 0);
            if (!boundary && !nonManifold && ringEnd - ring == count) {
              // One closed fan whose corners a are all distinct (as many neighbours as faces):
              // each neighbour is the a of one face and the b of the one before, so every edge
              // has two faces (most vertices of a scan; the general count below is quadratic).
              std::fill(edgeFaceCounts_.data() + (ring - edgeTargets_.data()),
                        edgeFaceCounts_.data() + (ringEnd - edgeTargets_.data()), uint8_t{2});
              continue;
            }
            // Faces on edge v -> x: the ring faces (v, a, b) with a == x or b == x.
            for (VertexId* x = ring; x != ringEnd; ++x) {
              const int faces = fan.facesOn(*x);
              edgeFaceCounts_[x - edgeTargets_.data()] = static_cast<uint8_t>(std::min(faces, 255));
              if (v < *x) {
                if (faces == 1) ++chunkBoundary;
                if (faces > 2) ++chunkNonManifold;
              }
            }
          }
          boundaryEdges[chunk] = chunkBoundary;
          nonManifoldEdges[chunk] = chunkNonManifold;
        }
      },
      1);
  boundaryEdges_ = nonManifoldEdges_ = 0;
  for (int chunk = 0; chunk < chunks; ++chunk) {
    boundaryEdges_ += boundaryEdges[chunk];
    nonManifoldEdges_ += nonManifoldEdges[chunk];
  }
}

// The mean edge length (the face counts per edge come with the rings), summed on every core in
// edge_length_sum.h's fixed order: the same bits whatever the thread count, and the same as
// `info`'s summary, which never builds these rings.
void Mesh::buildEdgeData() {
  const int m = directedEdgeCount();
  const double lengthSum = sumEdgeLengthsInBlocks(vertexCount(), [&](int vBegin, int vEnd) {
    std::vector<int> upper;
    double sum = 0.0;
    for (int u = vBegin; u < vEnd; ++u) {
      upper.clear();
      for (EdgeId edge = edgeBegin(u); edge < edgeEnd(u); ++edge)
        if (edgeTargets_[edge] > u) upper.push_back(edgeTargets_[edge]);
      sortSmall(upper.data(), upper.data() + upper.size());
      sum += upperEdgeLengthSum(points_, u, upper.data(), static_cast<int>(upper.size()));
    }
    return sum;
  });
  meanEdgeLength_ = m > 0 ? lengthSum / (m / 2) : 0.0;
}

// Components over edges by a lock-free union-find on every core: a root is only ever linked
// below a smaller root, so each set's root ends as its smallest vertex. Numbering components
// by that vertex gives what a serial search seeded in vertex order does (the ids the
// orientation pass and the tests expect), without its serial walk over every edge.
void Mesh::buildComponents(const std::vector<uint8_t>& faceOrientable) {
  const int n = vertexCount();
  ConcurrentUnionFind sets(component_);
  sets.reset(n);
  parallelFor(n, [&](int b, int e) {
    for (int u = b; u < e; ++u)
      for (int w : neighbors(u))
        if (w > u) sets.unite(u, w);
  });
  sets.resolve();  // joins order the links before these reads
  std::vector<int> idOfRoot;
  assignLarge(idOfRoot, static_cast<size_t>(n));
  int next = 0;
  // Components with triangles first, so their ids match the orientation pass's count.
  for (int v = 0; v < n; ++v)
    if (component_[v] == v && valence(v) > 0) idOfRoot[v] = next++;
  componentCount_ = next;
  isolatedVertices_ = 0;
  for (int v = 0; v < n; ++v)
    if (valence(v) == 0) {
      idOfRoot[v] = next++;
      ++isolatedVertices_;
    }
  parallelFor(n, [&](int b, int e) {
    for (int v = b; v < e; ++v) component_[v] = idOfRoot[component_[v]];
  });
  // Orientation crossed manifold edges only; a component is orientable if all its faces are.
  componentOrientable_.assign(next, 1);
  for (int f = 0; f < triangleCount(); ++f)
    if (!faceOrientable[f]) componentOrientable_[component_[triangles_[f][0]]] = 0;
}

namespace {

Vec3 faceCross(const std::vector<Vec3>& points, const Triangle& t) {
  return (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
}

}  // namespace

Vec3 Mesh::faceNormal(int f) const {
  const Vec3 cross = faceCross(points_, triangles_[f]);
  const double norm = cross.norm();
  return norm > 0.0 ? Vec3(cross / norm) : Vec3::Zero();
}

double Mesh::faceArea(int f) const { return 0.5 * faceCross(points_, triangles_[f]).norm(); }

Vec3 Mesh::vertexNormal(VertexId v) const {
  // Summed in face id order, so the bits do not depend on the ring order.
  const auto ring = ringFaces(v);
  int stackFaces[32];
  std::vector<int> heapFaces;
  int* faces = stackFaces;
  if (ring.size() > std::size(stackFaces)) {
    heapFaces.resize(ring.size());
    faces = heapFaces.data();
  }
  std::copy(ring.begin(), ring.end(), faces);
  std::sort(faces, faces + ring.size());
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < ring.size(); ++i)
    sum += faceCross(points_, triangles_[faces[i]]);  // |cross| = 2 area
  const double norm = sum.norm();
  return norm > 0.0 ? Vec3(sum / norm) : Vec3::Zero();
}

void Mesh::buildBoundingBox() {
  if (!points_.empty()) {
    bbox_.min = bbox_.max = points_[0];
    for (const Vec3& p : points_) {
      bbox_.min = bbox_.min.cwiseMin(p);
      bbox_.max = bbox_.max.cwiseMax(p);
    }
  }
}

}  // namespace meshwire::core
