// Eq. 5 and the wrapping weights. `paper` follows the text (W = (MAX - cost) / MAX),
// `length` is VTK's geodesic weight, `default` is MeshWire's measured design (see README).
#include "core/fields/edge_costs.h"

#include "core/mesh/errors.h"
#include "core/mesh/parallel_for.h"

#include <algorithm>
#include <cmath>

namespace meshwire::core {
namespace {

// Keeps a flat region finite and lets length decide there; 0.05 as 3D Slicer uses.
constexpr double kStrengthFloor = 0.05;

double cosine(const Vec3& a, const Vec3& b) {
  const double d = a.norm() * b.norm();
  return d > 0.0 ? a.dot(b) / d : 0.0;
}

}  // namespace

VertexId strongestNeighbour(const Mesh& mesh, const std::vector<float>& bac, VertexId u) {
  VertexId best = -1;
  for (VertexId w : mesh.neighbors(u))
    if (best < 0 || bac[w] > bac[best] || (bac[w] == bac[best] && w < best)) best = w;
  return best;
}

double directionTerm(const Mesh& mesh, const std::vector<float>& bac, VertexId o, EdgeId e) {
  const VertexId u = mesh.edgeSource(e), v = mesh.edgeTarget(e);
  const Vec3 a = mesh.point(o) - mesh.point(u);
  const Vec3 b = mesh.point(v) - mesh.point(u);
  return bac[v] > bac[u] ? 1.0 + cosine(a, b) : 1.0 + cosine(a, -b);
}

// The edge's own dihedral term carries most of the weight: on coarse CAD meshes every vertex
// of a crease region has a high AC, so vertex fields alone cannot tell the crease edge from
// the edges beside it (measured: README, "Choosing the default cost"). The blurred vertex
// field keeps a quarter so smooth fissures, whose bending is spread over several edges,
// still attract the path.
double defaultWeight(double lengthInL, double edgeStrength, double bacU, double bacV) {
  const double strength = 0.75 * edgeStrength + 0.25 * 0.5 * (bacU + bacV);
  const double s = strength + kStrengthFloor;
  return lengthInL / (s * s);
}

EdgeCosts computeEdgeCosts(const Mesh& mesh, const std::vector<float>& bac,
                           const std::vector<float>& edgeTerm, const CostOptions& options) {
  if (options.wz < 0 || options.wd < 0 || options.wg < 0)
    throw InvalidArgument("--weights must be non-negative");
  const int n = mesh.vertexCount();
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  const double lambda = effectiveLengthWeight(options);
  if (lambda < 0) throw InvalidArgument("--length-weight must be non-negative");
  EdgeCosts out;
  out.featureMask.resize(n);
  for (VertexId v = 0; v < n; ++v) out.featureMask[v] = bac[v] > options.threshold ? 1 : 0;
  out.cost.resize(mesh.directedEdgeCount());
  out.weight.resize(mesh.directedEdgeCount());

  float maxEdgeTerm = 0.0f;
  if (options.mode == CostMode::Default)
    for (float x : edgeTerm) maxEdgeTerm = std::max(maxEdgeTerm, x);
  const double inverseEdgeTerm = maxEdgeTerm > 0.0f ? 1.0 / maxEdgeTerm : 0.0;

  // One pass per vertex: eq. 5 and, except for `paper` (which needs MAX_COST first), W.
  parallelFor(n, [&](int begin, int end) {
    for (VertexId u = begin; u < end; ++u) {
      const VertexId o = strongestNeighbour(mesh, bac, u);
      const Vec3& pu = mesh.point(u);
      const Vec3 a = o >= 0 ? Vec3(mesh.point(o) - pu) : Vec3::Zero();
      const double aNorm = a.norm();
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
        const VertexId v = mesh.edgeTarget(e);
        const Vec3 b = mesh.point(v) - pu;
        const double bNorm = b.norm();
        // fd = 1 + cos(a, b) toward a stronger vertex, 1 + cos(a, -b) otherwise.
        const double cosAB = aNorm * bNorm > 0.0 ? a.dot(b) / (aNorm * bNorm) : 0.0;
        const double fd = bac[v] > bac[u] ? 1.0 + cosAB : 1.0 - cosAB;
        out.cost[e] = static_cast<float>(options.wz * out.featureMask[v] + options.wd * fd +
                                         options.wg * bac[v]);
        const double length = bNorm / L;
        if (options.mode == CostMode::Length) {
          out.weight[e] = static_cast<float>(length);
        } else if (options.mode == CostMode::Default) {
          out.weight[e] = static_cast<float>(
              defaultWeight(length, edgeTerm[e] * inverseEdgeTerm, bac[u], bac[v]) +
              lambda * length);
        }
      }
    }
  });
  out.maxCost = out.cost.empty() ? 0.0f : *std::max_element(out.cost.begin(), out.cost.end());
  if (options.mode == CostMode::Paper) {
    parallelFor(n, [&](int begin, int end) {
      for (VertexId u = begin; u < end; ++u) {
        for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
          double w = out.maxCost > 0.0f ? (out.maxCost - out.cost[e]) / out.maxCost : 0.0;
          if (lambda > 0.0) w += lambda * (mesh.point(mesh.edgeTarget(e)) - mesh.point(u)).norm() / L;
          out.weight[e] = static_cast<float>(w);
        }
      }
    });
  }
  return out;
}

}  // namespace meshwire::core
