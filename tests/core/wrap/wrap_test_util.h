// Helpers for the wrapping tests: weights from a rule, and an independent reference
// (Bellman-Ford distances + the documented tie rule) to check the Dijkstra engine against.
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"

namespace meshwire::test {

// Weight of every directed edge u -> v from a rule.
inline std::vector<float> edgeWeights(const core::Mesh& mesh,
                                      const std::function<float(int, int)>& rule) {
  std::vector<float> w(mesh.directedEdgeCount());
  for (int e = 0; e < mesh.directedEdgeCount(); ++e)
    w[e] = rule(mesh.edgeSource(e), mesh.edgeTarget(e));
  return w;
}

struct ReferenceTree {
  std::vector<double> dist;
  std::vector<int> parent;
};

// Bellman-Ford from `source`; the parent of v is, among the u with dist(u) + w(u, v) ==
// dist(v), the one with the smallest (dist(u), u): the vertex Dijkstra settles first.
// Exact with small integer weights.
inline ReferenceTree referenceTree(const core::Mesh& mesh, const std::vector<float>& w,
                                   int source) {
  const int n = mesh.vertexCount();
  ReferenceTree t{std::vector<double>(n, std::numeric_limits<double>::infinity()),
                  std::vector<int>(n, -1)};
  t.dist[source] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int e = 0; e < mesh.directedEdgeCount(); ++e) {
      const int u = mesh.edgeSource(e), v = mesh.edgeTarget(e);
      if (t.dist[u] + w[e] < t.dist[v]) {
        t.dist[v] = t.dist[u] + w[e];
        changed = true;
      }
    }
  }
  for (int e = 0; e < mesh.directedEdgeCount(); ++e) {
    const int u = mesh.edgeSource(e), v = mesh.edgeTarget(e);
    if (v == source || t.dist[u] + w[e] != t.dist[v]) continue;
    const int p = t.parent[v];
    if (p < 0 || t.dist[u] < t.dist[p] || (t.dist[u] == t.dist[p] && u < p)) t.parent[v] = u;
  }
  return t;
}

inline std::vector<int> referencePath(const ReferenceTree& t, int target) {
  std::vector<int> path;
  if (t.dist[target] == std::numeric_limits<double>::infinity()) return path;
  for (int x = target; x >= 0; x = t.parent[x]) path.insert(path.begin(), x);
  return path;
}

}  // namespace meshwire::test
