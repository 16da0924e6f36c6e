// The bench's painted stroke: a plane's section of the mesh widened to 2 L, coloured, plus
// per-vertex texture jitter.
#include "core/sample/painted_stroke.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace meshwire::core {

std::vector<std::array<uint8_t, 3>> paintPlaneStroke(const Mesh& mesh, uint32_t seed, int jitter) {
  const int n = mesh.vertexCount();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (VertexId v = 0; v < n; ++v) {
    lo = std::min(lo, mesh.point(v).x());
    hi = std::max(hi, mesh.point(v).x());
  }
  const double centre = 0.5 * (lo + hi), L = mesh.meanEdgeLength();
  const std::array<int, 3> background{230, 220, 200}, paint{40, 70, 200};
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-jitter, jitter);
  std::vector<std::array<uint8_t, 3>> colors(n);
  for (VertexId v = 0; v < n; ++v) {
    const auto& base = std::abs(mesh.point(v).x() - centre) <= L ? paint : background;
    for (int c = 0; c < 3; ++c)
      colors[v][c] = static_cast<uint8_t>(std::clamp(base[c] + noise(rng), 0, 255));
  }
  return colors;
}

}  // namespace meshwire::core
