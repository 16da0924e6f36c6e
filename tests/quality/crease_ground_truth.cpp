// Crease edges by dihedral angle, crease chains between corners, and the on-crease share.
#include "tests/quality/crease_ground_truth.h"

#include <algorithm>
#include <cmath>

namespace meshwire::test {

using core::EdgeId;
using core::Mesh;
using core::VertexId;

std::vector<uint8_t> creaseEdges(const Mesh& mesh, double degrees) {
  const double cosLimit = std::cos(degrees * M_PI / 180.0);
  std::vector<uint8_t> crease(mesh.directedEdgeCount(), 0);
  const auto& normals = mesh.faceNormals();
  for (VertexId u = 0; u < mesh.vertexCount(); ++u) {
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      if (mesh.edgeFaceCount(e) != 2) continue;
      const VertexId v = mesh.edgeTarget(e);
      int faces[2], found = 0;
      for (int f : mesh.ringFaces(u)) {
        const auto& t = mesh.triangle(f);
        if ((t[0] == v || t[1] == v || t[2] == v) && found < 2) faces[found++] = f;
      }
      if (found == 2 && normals[faces[0]].dot(normals[faces[1]]) < cosLimit) crease[e] = 1;
    }
  }
  return crease;
}

std::vector<std::vector<VertexId>> creaseChains(const Mesh& mesh, const std::vector<uint8_t>& crease) {
  const int n = mesh.vertexCount();
  std::vector<int> degree(n, 0);
  for (EdgeId e = 0; e < mesh.directedEdgeCount(); ++e)
    if (crease[e]) ++degree[mesh.edgeSource(e)];
  std::vector<uint8_t> used(mesh.directedEdgeCount(), 0);
  std::vector<std::vector<VertexId>> chains;
  auto walk = [&](VertexId start, EdgeId first) {
    std::vector<VertexId> chain = {start};
    EdgeId e = first;
    while (true) {
      used[e] = used[mesh.reverseEdge(e)] = 1;
      const VertexId v = mesh.edgeTarget(e);
      chain.push_back(v);
      if (degree[v] != 2 || v == start) break;
      EdgeId next = -1;
      for (EdgeId f = mesh.edgeBegin(v); f < mesh.edgeEnd(v); ++f)
        if (crease[f] && !used[f]) next = f;
      if (next < 0) break;
      e = next;
    }
    chains.push_back(std::move(chain));
  };
  for (VertexId v = 0; v < n; ++v) {
    if (degree[v] == 0 || degree[v] == 2) continue;
    for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e)
      if (crease[e] && !used[e]) walk(v, e);
  }
  for (VertexId v = 0; v < n; ++v) {  // corner-free loops
    for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e)
      if (crease[e] && !used[e]) walk(v, e);
  }
  auto length = [&](const std::vector<VertexId>& c) {
    double l = 0;
    for (size_t i = 1; i < c.size(); ++i) l += (mesh.point(c[i]) - mesh.point(c[i - 1])).norm();
    return l;
  };
  std::stable_sort(chains.begin(), chains.end(),
                   [&](const auto& a, const auto& b) { return length(a) > length(b); });
  return chains;
}

double creaseShare(const Mesh& mesh, const std::vector<uint8_t>& crease,
                   std::span<const VertexId> path) {
  double total = 0.0, on = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double l = (mesh.point(path[i]) - mesh.point(path[i - 1])).norm();
    total += l;
    const EdgeId e = mesh.findEdge(path[i - 1], path[i]);
    if (e >= 0 && crease[e]) on += l;
  }
  return total > 0.0 ? on / total : 0.0;
}

}  // namespace meshwire::test
