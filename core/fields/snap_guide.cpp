// Repeated one-ring averaging of AC (Jacobi sweeps, double-buffered so threads never race).
#include "core/fields/snap_guide.h"

#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {

std::vector<float> snapGuideField(const Mesh& mesh, const std::vector<float>& ac, int passes) {
  std::vector<float> current, next;
  assignLarge(current, ac.size(), 0.0f);
  std::copy(ac.begin(), ac.end(), current.begin());
  assignLarge(next, ac.size(), 0.0f);
  for (int p = 0; p < passes; ++p) {
    parallelFor(mesh.vertexCount(), [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) {
        double sum = current[v];
        for (VertexId w : mesh.neighbors(v)) sum += current[w];
        next[v] = static_cast<float>(sum / (1 + mesh.valence(v)));
      }
    });
    current.swap(next);
  }
  return current;
}

}  // namespace meshwire::core
