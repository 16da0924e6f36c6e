// Local-peak reading of the edge term: a per-vertex maximum of the incident edges' terms,
// dilated ring by ring, then one division per directed edge.
#include "core/fields/local_peak.h"

#include <algorithm>

#include "core/mesh/parallel_for.h"

namespace meshwire::core {

namespace {

// `peak` dilated `rings` times over the one-rings (a vertex's largest within `rings` edges).
void dilate(const Mesh& mesh, std::vector<float>& peak, int rings) {
  std::vector<float> next(peak.size());
  for (int r = 0; r < rings; ++r) {
    parallelFor(mesh.vertexCount(), [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) {
        float x = peak[v];
        for (VertexId u : mesh.neighbors(v)) x = std::max(x, peak[u]);
        next[v] = x;
      }
    });
    peak.swap(next);
  }
}

}  // namespace

void divideByLocalPeak(const Mesh& mesh, std::vector<float>& term, float floorValue, int rings) {
  if (!(floorValue > 0.0f)) return;
  const int n = mesh.vertexCount();
  // Starting from the floor keeps every peak at least the floor (the division never grows a
  // term beyond the robust reading's) and lets the dilation skip nothing.
  std::vector<float> peak(n, floorValue);
  parallelFor(n, [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v)
      for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e)
        peak[v] = std::max(peak[v], term[e]);
  });
  // The endpoints' one ring is ring 1; each dilation adds one.
  dilate(mesh, peak, rings - 1);
  parallelFor(n, [&](int begin, int end) {
    for (VertexId u = begin; u < end; ++u)
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
        term[e] = std::min(1.0f, term[e] / std::max(peak[u], peak[mesh.edgeTarget(e)]));
  });
}

void divideVerticesByLocalPeak(const Mesh& mesh, std::vector<float>& values, float floorValue,
                               int rings) {
  if (!(floorValue > 0.0f)) return;
  std::vector<float> peak(values.size());
  for (size_t v = 0; v < values.size(); ++v) peak[v] = std::max(floorValue, values[v]);
  dilate(mesh, peak, rings);
  parallelFor(mesh.vertexCount(), [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v) values[v] = std::min(1.0f, values[v] / peak[v]);
  });
}

}  // namespace meshwire::core
