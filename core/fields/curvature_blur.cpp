// Gaussian blur of AC over n-rings (paper eq. 4). Rings are gathered by a stamped BFS per
// thread, so a vertex costs O(ring size) and nothing is cleared per vertex.
#include "core/fields/curvature_blur.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {

double tableSigma(int k, const SigmaTable& table) {
  if (k <= 7) return table[0];
  if (k <= 16) return table[1];
  if (k <= 36) return table[2];
  return table[3];
}

namespace {

// Collects the n-ring of v (v excluded) into `ring`, using stamp[] == v + 1 as "visited".
void gatherRing(const Mesh& mesh, VertexId v, int rings, std::vector<int>& stamp,
                std::vector<VertexId>& ring) {
  ring.clear();
  stamp[v] = v + 1;
  size_t frontierBegin = 0;
  ring.push_back(v);  // temporarily: the BFS frontier starts at v
  for (int r = 0; r < rings; ++r) {
    const size_t frontierEnd = ring.size();
    for (size_t i = frontierBegin; i < frontierEnd; ++i) {
      for (VertexId u : mesh.neighbors(ring[i])) {
        if (stamp[u] == v + 1) continue;
        stamp[u] = v + 1;
        ring.push_back(u);
      }
    }
    frontierBegin = frontierEnd;
  }
  ring.erase(ring.begin());
}

}  // namespace

std::vector<float> blurCurvature(const Mesh& mesh, const std::vector<float>& ac,
                                 const BlurOptions& options) {
  if (options.mode == BlurMode::None) return ac;
  if (options.rings < 1) throw InvalidArgument("--blur-rings must be at least 1");
  if (options.sigma && !(*options.sigma > 0.0)) throw InvalidArgument("--sigma must be positive");
  for (double s : options.sigmaTable)
    if (!(s > 0.0)) throw InvalidArgument("--sigma-table values must be positive");
  const int n = mesh.vertexCount();
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  const bool paper = options.mode == BlurMode::Paper;
  std::vector<float> bac;
  assignLarge(bac, n, 0.0f);
  parallelFor(
      n,
      [&](int begin, int end) {
        std::vector<int> stamp(options.rings > 1 ? n : 0, 0);
        std::vector<VertexId> ring;
        for (VertexId v = begin; v < end; ++v) {
          if (mesh.valence(v) == 0) {
            bac[v] = paper ? 0.0f : ac[v];
            continue;
          }
          std::span<const VertexId> neighbourhood = mesh.neighbors(v);
          if (options.rings > 1) {
            gatherRing(mesh, v, options.rings, stamp, ring);
            neighbourhood = ring;
          }
          const double sigma = options.sigma.value_or(
              tableSigma(static_cast<int>(neighbourhood.size()), options.sigmaTable));
          const Vec3& p = mesh.point(v);
          if (paper) {
            const double factor = 1.0 / (std::sqrt(2.0 * M_PI) * sigma);
            double sum = 0.0;
            for (VertexId u : neighbourhood)
              sum += ac[u] * factor *
                     std::exp(-(mesh.point(u) - p).squaredNorm() / (2 * sigma * sigma));
            bac[v] = static_cast<float>(sum);
          } else {
            const double s = sigma * L;
            const float scale = static_cast<float>(-1.0 / (2 * s * s));
            double weighted = ac[v], weights = 1.0;  // v itself: distance 0, weight 1
            for (VertexId u : neighbourhood) {
              // Single precision: BAC is stored as float anyway, and expf is much cheaper.
              const double w =
                  std::exp(scale * static_cast<float>((mesh.point(u) - p).squaredNorm()));
              weighted += w * ac[u];
              weights += w;
            }
            bac[v] = static_cast<float>(weighted / weights);
          }
        }
      },
      2048);
  if (!paper && !bac.empty()) {
    const float maxValue = *std::max_element(bac.begin(), bac.end());
    if (maxValue > 0.0f)
      for (float& x : bac) x /= maxValue;
  }
  return bac;
}

}  // namespace meshwire::core
