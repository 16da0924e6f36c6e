// Flood fill over triangle adjacency, blocked at the loop's edges.
#include "core/region/region_cut.h"

#include <algorithm>

#include "core/mesh/errors.h"

namespace meshwire::core {

namespace {

// Calls fn(g) for every triangle g != f sharing the edge (a, b).
template <class Fn>
void forEachAcross(const Mesh& mesh, int f, VertexId a, VertexId b, Fn&& fn) {
  for (int g : mesh.ringFaces(a)) {
    if (g == f) continue;
    const Triangle& t = mesh.triangle(g);
    if (t[0] == b || t[1] == b || t[2] == b) fn(g);
  }
}

}  // namespace

RegionResult regionInside(const Mesh& mesh, const std::vector<VertexId>& closedLoop,
                          VertexId inside) {
  const int nv = mesh.vertexCount();
  if (inside < 0 || inside >= nv)
    throw InvalidArgument("regionInside: inside vertex " + std::to_string(inside) +
                          " out of range");
  for (VertexId v : closedLoop)
    if (v < 0 || v >= nv)
      throw InvalidArgument("regionInside: loop vertex " + std::to_string(v) + " out of range");

  std::vector<VertexId> loop = closedLoop;
  if (loop.size() >= 2 && loop.front() == loop.back()) loop.pop_back();
  RegionResult result;
  if (loop.size() < 3) {
    result.error = "a closed feature needs at least 3 vertices to cut the mesh";
    return result;
  }

  std::vector<uint8_t> loopEdge(mesh.directedEdgeCount(), 0);
  std::vector<EdgeId> loopEdges;
  for (size_t i = 0; i < loop.size(); ++i) {
    const VertexId a = loop[i];
    const VertexId b = loop[(i + 1) % loop.size()];
    const EdgeId e = mesh.findEdge(a, b);
    if (e < 0)
      throw InvalidArgument("regionInside: loop vertices " + std::to_string(a) + " and " +
                            std::to_string(b) + " are not adjacent");
    loopEdge[e] = loopEdge[mesh.reverseEdge(e)] = 1;
    loopEdges.push_back(e);
  }
  if (std::find(loop.begin(), loop.end(), inside) != loop.end()) {
    result.error = "the inside vertex " + std::to_string(inside) +
                   " lies on the closed feature; pick a vertex off the loop";
    return result;
  }
  if (mesh.ringFaces(inside).empty()) {
    result.error = "the inside vertex " + std::to_string(inside) + " has no triangles";
    return result;
  }

  std::vector<uint8_t> reached(mesh.triangleCount(), 0);
  std::vector<int> queue;
  for (int f : mesh.ringFaces(inside))
    if (!reached[f]) {
      reached[f] = 1;
      queue.push_back(f);
    }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int f = queue[head];
    const Triangle& t = mesh.triangle(f);
    for (int k = 0; k < 3; ++k) {
      const VertexId a = t[k];
      const VertexId b = t[(k + 1) % 3];
      if (loopEdge[mesh.findEdge(a, b)]) continue;
      forEachAcross(mesh, f, a, b, [&](int g) {
        if (!reached[g]) {
          reached[g] = 1;
          queue.push_back(g);
        }
      });
    }
  }

  // A separating loop leaves at most one reached triangle on each of its edges; two means the
  // flood went around the loop to its other side.
  for (EdgeId e : loopEdges) {
    const VertexId a = mesh.edgeSource(e);
    const VertexId b = mesh.edgeTarget(e);
    int count = 0;
    forEachAcross(mesh, -1, a, b, [&](int g) { count += reached[g]; });
    if (count >= 2) {
      result.error =
          "the closed feature does not separate the mesh: the triangles on both "
          "sides of its edge " +
          std::to_string(a) + "-" + std::to_string(b) +
          " are connected without crossing it (a loop around a handle, or one "
          "closed through an open boundary or a gap)";
      return result;
    }
  }

  queue.clear();
  for (int f = 0; f < mesh.triangleCount(); ++f)
    if (reached[f]) result.triangles.push_back(f);
  return result;
}

}  // namespace meshwire::core
