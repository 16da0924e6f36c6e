// Local-peak reading of the edge term: a per-vertex maximum of the incident edges' terms,
// dilated ring by ring, then one division per directed edge.
#include "core/fields/local_peak.h"

#include <algorithm>

#include "core/mesh/parallel_for.h"

namespace meshwire::core {

void divideByLocalPeak(const Mesh& mesh, std::vector<float>& term, float floorValue, int rings) {
  if (!(floorValue > 0.0f)) return;
  const int n = mesh.vertexCount();
  // Starting from the floor keeps every peak at least the floor (the division never grows a
  // term beyond the robust reading's) and lets the dilation skip nothing.
  std::vector<float> peak(n, floorValue), next(n);
  parallelFor(n, [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v)
      for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e)
        peak[v] = std::max(peak[v], term[e]);
  });
  // The endpoints' one ring is ring 1; each dilation adds one.
  for (int r = 1; r < rings; ++r) {
    parallelFor(n, [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) {
        float x = peak[v];
        for (VertexId u : mesh.neighbors(v)) x = std::max(x, peak[u]);
        next[v] = x;
      }
    });
    peak.swap(next);
  }
  parallelFor(n, [&](int begin, int end) {
    for (VertexId u = begin; u < end; ++u)
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
        term[e] = std::min(1.0f, term[e] / std::max(peak[u], peak[mesh.edgeTarget(e)]));
  });
}

}  // namespace meshwire::core
