// Eq. 5 and the wrapping weights. `paper` follows the text (W = (MAX - cost) / MAX),
// `length` is VTK's geodesic weight, `default` is MeshWire's measured design (see README).
#include "core/fields/edge_costs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include "core/fields/approximate_curvature.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {
namespace {

// Keeps a flat region finite and lets length decide there; 0.05 as 3D Slicer uses.
constexpr double kStrengthFloor = 0.05;

double cosine(const Vec3& a, const Vec3& b) {
  const double d = a.norm() * b.norm();
  return d > 0.0 ? a.dot(b) / d : 0.0;
}

// The one formula of eq. 5 every reader shares, so stored and on-demand costs agree bit for
// bit. fd = 1 + cos(a, b) toward a stronger vertex, 1 + cos(a, -b) otherwise.
inline float eq5(double wz, double wd, double wg, const std::vector<float>& bac,
                 const std::vector<uint8_t>& featureMask, VertexId u, VertexId v, const Vec3& a,
                 double aNorm, const Vec3& b, double bNorm) {
  const double cosAB = aNorm * bNorm > 0.0 ? a.dot(b) / (aNorm * bNorm) : 0.0;
  const double fd = bac[v] > bac[u] ? 1.0 + cosAB : 1.0 - cosAB;
  return static_cast<float>(wz * featureMask[v] + wd * fd + wg * bac[v]);
}

Vec3 strongestDirection(const Mesh& mesh, const std::vector<float>& bac, VertexId u) {
  const VertexId o = strongestNeighbour(mesh, bac, u);
  return o >= 0 ? Vec3(mesh.point(o) - mesh.point(u)) : Vec3::Zero();
}

// Largest value of per-chunk maxima (parallelFor chunks report once each).
class SharedMax {
 public:
  void offer(float x) {
    std::lock_guard lock(mutex_);
    value_ = std::max(value_, x);
  }
  float value() const { return value_; }

 private:
  std::mutex mutex_;
  float value_ = -std::numeric_limits<float>::infinity();
};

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

void storeCosts(FieldSet& fields, EdgeCosts costs, const CostOptions& options) {
  fields.featureMask = std::move(costs.featureMask);
  fields.weight = std::move(costs.weight);
  fields.maxCost = costs.maxCost;
  fields.wz = options.wz;
  fields.wd = options.wd;
  fields.wg = options.wg;
}

float edgeCost(const Mesh& mesh, const FieldSet& fields, VertexId u, const Vec3& a, EdgeId e) {
  const VertexId v = mesh.edgeTarget(e);
  const Vec3 b = mesh.point(v) - mesh.point(u);
  return eq5(fields.wz, fields.wd, fields.wg, fields.bac, fields.featureMask, u, v, a, a.norm(), b,
             b.norm());
}

std::vector<float> edgeCostArray(const Mesh& mesh, const FieldSet& fields) {
  std::vector<float> cost;
  assignLarge(cost, mesh.directedEdgeCount(), 0.0f);
  parallelFor(mesh.vertexCount(), [&](int begin, int end) {
    for (VertexId u = begin; u < end; ++u) {
      const Vec3 a = strongestDirection(mesh, fields.bac, u);
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
        cost[e] = edgeCost(mesh, fields, u, a, e);
    }
  });
  return cost;
}

EdgeCosts computeEdgeCosts(const Mesh& mesh, const std::vector<float>& bac,
                           const CostOptions& options, std::span<const Vec3> faceNormals) {
  if (options.wz < 0 || options.wd < 0 || options.wg < 0)
    throw InvalidArgument("--weights must be non-negative");
  const int n = mesh.vertexCount();
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  const double lambda = effectiveLengthWeight(options);
  if (lambda < 0) throw InvalidArgument("--length-weight must be non-negative");
  EdgeCosts out;
  out.featureMask.resize(n);
  for (VertexId v = 0; v < n; ++v) out.featureMask[v] = bac[v] > options.threshold ? 1 : 0;
  // The weight array doubles as scratch: the default mode first holds the dihedral term
  // there, `paper` holds eq. 5 until MAX_COST is known. No second per-edge array.
  std::vector<float>& weight = out.weight;
  double inverseEdgeTerm = 0.0;
  if (options.mode == CostMode::Default) {
    weight = edgeDihedralTerm(mesh, faceNormals);
    float maxEdgeTerm = 0.0f;
    for (float x : weight) maxEdgeTerm = std::max(maxEdgeTerm, x);
    inverseEdgeTerm = maxEdgeTerm > 0.0f ? 1.0 / maxEdgeTerm : 0.0;
  } else {
    assignLarge(weight, mesh.directedEdgeCount(), 0.0f);
  }

  // One pass per vertex: eq. 5 (for MAX_COST) and, except for `paper`, W.
  SharedMax maxCost;
  parallelFor(n, [&](int begin, int end) {
    float chunkMax = -std::numeric_limits<float>::infinity();
    for (VertexId u = begin; u < end; ++u) {
      const Vec3& pu = mesh.point(u);
      const Vec3 a = strongestDirection(mesh, bac, u);
      const double aNorm = a.norm();
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
        const VertexId v = mesh.edgeTarget(e);
        const Vec3 b = mesh.point(v) - pu;
        const double bNorm = b.norm();
        const float cost =
            eq5(options.wz, options.wd, options.wg, bac, out.featureMask, u, v, a, aNorm, b, bNorm);
        chunkMax = std::max(chunkMax, cost);
        const double length = bNorm / L;
        if (options.mode == CostMode::Length) {
          weight[e] = static_cast<float>(length);
        } else if (options.mode == CostMode::Default) {
          weight[e] = static_cast<float>(
              defaultWeight(length, weight[e] * inverseEdgeTerm, bac[u], bac[v]) + lambda * length);
        } else {
          weight[e] = cost;
        }
      }
    }
    maxCost.offer(chunkMax);
  });
  out.maxCost = mesh.directedEdgeCount() > 0 ? maxCost.value() : 0.0f;
  if (options.mode == CostMode::Paper) {
    const float maxValue = out.maxCost;
    parallelFor(n, [&](int begin, int end) {
      for (VertexId u = begin; u < end; ++u) {
        for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
          const float cost = weight[e];
          double w = maxValue > 0.0f ? (maxValue - cost) / maxValue : 0.0;
          if (lambda > 0.0)
            w += lambda * (mesh.point(mesh.edgeTarget(e)) - mesh.point(u)).norm() / L;
          weight[e] = static_cast<float>(w);
        }
      }
    });
  }
  return out;
}

}  // namespace meshwire::core
