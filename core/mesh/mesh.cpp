// Topology construction for Mesh: validation, consistent orientation, CSR one-rings,
// edge data, components and per-face/per-vertex geometry. Everything is O(n * valence).
#include "core/mesh/mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

// Vertex -> incident faces, as CSR (counting sort: linear time, no hashing).
void buildVertexFaces(int vertexCount, const std::vector<Triangle>& triangles,
                      std::vector<int>& offsets, std::vector<int>& faces) {
  offsets.assign(vertexCount + 1, 0);
  for (const Triangle& t : triangles)
    for (int v : t) ++offsets[v + 1];
  for (int v = 0; v < vertexCount; ++v) offsets[v + 1] += offsets[v];
  faces.resize(offsets.back());
  std::vector<int> cursor(offsets.begin(), offsets.end() - 1);
  for (int f = 0; f < static_cast<int>(triangles.size()); ++f)
    for (int v : triangles[f]) faces[cursor[v]++] = f;
}

// Position of v in triangle t (0..2), or -1.
int cornerOf(const Triangle& t, int v) {
  return t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : -1;
}

}  // namespace

Mesh::Mesh(MeshGeometry geometry)
    : points_(std::move(geometry.points)), triangles_(std::move(geometry.triangles)) {
  const int n = vertexCount();
  for (int v = 0; v < n; ++v) {
    if (auto problem = pointProblem(points_[v]))
      throw InvalidMesh("vertex " + std::to_string(v) + " has " + *problem);
  }
  for (int f = 0; f < triangleCount(); ++f) {
    const Triangle& t = triangles_[f];
    for (int v : t) {
      if (v < 0 || v >= n)
        throw InvalidMesh("triangle " + std::to_string(f) + " refers to vertex " +
                          std::to_string(v) + ", but the mesh has " + std::to_string(n) +
                          " vertices");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw InvalidMesh("triangle " + std::to_string(f) + " repeats a vertex");
  }
  std::vector<int> vfOffsets, vfFaces;
  buildVertexFaces(n, triangles_, vfOffsets, vfFaces);
  const std::vector<uint8_t> faceOrientable = orientFaces(vfOffsets, vfFaces);
  buildRings(vfOffsets, vfFaces);
  buildEdgeData();
  buildComponents(faceOrientable);
  buildBoundingBox();
}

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

// Breadth-first over faces across manifold edges: a neighbour that traverses the shared edge
// in the same direction is flipped. A conflict marks the component non-orientable.
std::vector<uint8_t> Mesh::orientFaces(const std::vector<int>& vfOffsets,
                                       const std::vector<int>& vfFaces) {
  const int faceCount = triangleCount();
  std::vector<uint8_t> orientable;
  std::vector<int> faceComponent(faceCount, -1);
  std::vector<int> queue;
  queue.reserve(faceCount);
  int components = 0;
  for (int seed = 0; seed < faceCount; ++seed) {
    if (faceComponent[seed] >= 0) continue;
    const int c = components++;
    orientable.push_back(1);
    faceComponent[seed] = c;
    queue.clear();
    queue.push_back(seed);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      const Triangle& t = triangles_[f];
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        // Faces on edge {a, b} other than f.
        int other = -1, count = 0;
        for (int i = vfOffsets[a]; i < vfOffsets[a + 1]; ++i) {
          const int g = vfFaces[i];
          if (g != f && cornerOf(triangles_[g], b) >= 0) {
            other = g;
            ++count;
          }
        }
        if (count != 1) continue;  // boundary or non-manifold edge: orientation does not cross
        Triangle& u = triangles_[other];
        const int ca = cornerOf(u, a);
        const bool sameDirection = u[(ca + 1) % 3] == b;
        if (faceComponent[other] < 0) {
          if (sameDirection) {
            std::swap(u[1], u[2]);
            ++flippedFaces_;
          }
          faceComponent[other] = c;
          queue.push_back(other);
        } else if (sameDirection) {
          orientable[c] = 0;
        }
      }
    }
  }
  std::vector<uint8_t> faceOrientable(faceCount);
  for (int f = 0; f < faceCount; ++f) faceOrientable[f] = orientable[faceComponent[f]];
  return faceOrientable;
}

// One-rings: around v each face (v, a, b) in CCW order links a -> b; the next face CCW is
// the one whose `a` is this face's `b`. Fans are chained from their open ends first. Lookups
// go through sorted (key, face) pairs so a vertex of valence k costs O(k log k).
void Mesh::buildRings(const std::vector<int>& vfOffsets, const std::vector<int>& vfFaces) {
  const int n = vertexCount();
  ringOffsets_ = vfOffsets;
  ringFaces_.resize(vfFaces.size());
  ringLinked_.assign(vfFaces.size(), 0);
  vertexFlags_.assign(n, 0);
  edgeOffsets_.assign(n + 1, 0);
  edgeTargets_.clear();
  edgeTargets_.reserve(vfFaces.size() + vfFaces.size() / 8);

  std::vector<int> aOf, bOf, order;
  std::vector<std::pair<int, int>> byA, byB;
  std::vector<uint8_t> used, linked;
  std::vector<int> seen(n, -1);  // seen[x] == v: x already listed as a neighbour of v
  for (int v = 0; v < n; ++v) {
    const int begin = vfOffsets[v], count = vfOffsets[v + 1] - begin;
    aOf.resize(count);
    bOf.resize(count);
    byA.resize(count);
    byB.resize(count);
    for (int i = 0; i < count; ++i) {
      const Triangle& t = triangles_[vfFaces[begin + i]];
      const int c = cornerOf(t, v);
      aOf[i] = t[(c + 1) % 3];
      bOf[i] = t[(c + 2) % 3];
      byA[i] = {aOf[i], i};
      byB[i] = {bOf[i], i};
    }
    std::sort(byA.begin(), byA.end());
    std::sort(byB.begin(), byB.end());
    auto range = [](const std::vector<std::pair<int, int>>& sorted, int key) {
      return std::equal_range(sorted.begin(), sorted.end(), std::make_pair(key, -1),
                              [](const auto& x, const auto& y) { return x.first < y.first; });
    };
    bool nonManifold = false, boundary = false;
    used.assign(count, 0);
    order.clear();
    linked.clear();
    auto pushNeighbour = [&](int x) {
      if (seen[x] == v) return;
      seen[x] = v;
      edgeTargets_.push_back(x);
    };
    // Open fan ends (no face precedes them) first, in face order, then whatever is left.
    std::vector<int> starts;
    for (int i = 0; i < count; ++i) {
      auto [lo, hi] = range(byB, aOf[i]);
      if (lo == hi) starts.push_back(i);
      if (hi - lo > 1) nonManifold = true;
    }
    for (int i = 0; i < count; ++i) starts.push_back(i);
    int fans = 0;
    for (int start : starts) {
      if (used[start]) continue;
      ++fans;
      int i = start;
      const size_t fanBegin = order.size();
      pushNeighbour(aOf[i]);
      while (true) {
        used[i] = 1;
        order.push_back(i);
        pushNeighbour(bOf[i]);
        auto [lo, hi] = range(byA, bOf[i]);
        if (hi - lo > 1) nonManifold = true;
        const int next = hi - lo == 1 ? lo->second : -1;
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
      ringFaces_[begin + i] = vfFaces[begin + order[i]];
      ringLinked_[begin + i] = linked[i];
    }
    vertexFlags_[v] = (boundary ? kBoundary : 0) | (nonManifold ? kNonManifold : 0);
    edgeOffsets_[v + 1] = static_cast<int>(edgeTargets_.size());
  }
  edgeTargets_.shrink_to_fit();
}

void Mesh::buildEdgeData() {
  const int n = vertexCount();
  const int m = directedEdgeCount();
  edgeFaceCounts_.resize(m);
  double lengthSum = 0.0;
  for (int u = 0; u < n; ++u) {
    for (EdgeId e = edgeBegin(u); e < edgeEnd(u); ++e) {
      const int v = edgeTargets_[e];
      int faces = 0;
      for (int f : ringFaces(u))
        if (cornerOf(triangles_[f], v) >= 0) ++faces;
      edgeFaceCounts_[e] = static_cast<uint8_t>(std::min(faces, 255));
      if (u < v) {
        lengthSum += (points_[u] - points_[v]).norm();
        if (faces == 1) ++boundaryEdges_;
        if (faces > 2) ++nonManifoldEdges_;
      }
    }
  }
  meanEdgeLength_ = m > 0 ? lengthSum / (m / 2) : 0.0;
}

void Mesh::buildComponents(const std::vector<uint8_t>& faceOrientable) {
  const int n = vertexCount();
  component_.assign(n, -1);
  std::vector<int> stack;
  int next = 0;
  componentCount_ = 0;
  // Components with triangles first, so their ids match the orientation pass's count.
  for (int s = 0; s < n; ++s) {
    if (component_[s] >= 0 || valence(s) == 0) continue;
    const int c = next++;
    component_[s] = c;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int v : neighbors(u)) {
        if (component_[v] < 0) {
          component_[v] = c;
          stack.push_back(v);
        }
      }
    }
  }
  componentCount_ = next;
  // Orientation crossed manifold edges only; a component is orientable if all its faces are.
  componentOrientable_.assign(componentCount_, 1);
  for (int f = 0; f < triangleCount(); ++f)
    if (!faceOrientable[f]) componentOrientable_[component_[triangles_[f][0]]] = 0;
  isolatedVertices_ = 0;
  for (int v = 0; v < n; ++v) {
    if (component_[v] < 0) {
      component_[v] = next++;
      ++isolatedVertices_;
    }
  }
  componentOrientable_.resize(next, 1);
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
