// Eq. 5 and the wrapping weights. `paper` follows the text (W = (MAX - cost) / MAX),
// `length` is VTK's geodesic weight, `default` is MeshWire's measured design (see README).
#include "core/fields/edge_costs.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <utility>

#include "core/fields/approximate_curvature.h"
#include "core/fields/curvature_blur.h"
#include "core/fields/local_peak.h"
#include "core/fields/noise_scale.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/phase_timer.h"

namespace meshwire::core {
namespace {

// Keeps a flat region finite and lets length decide there; 0.05 as 3D Slicer uses. 0.1 was
// measured (docs/scan-accuracy.md): as accurate on scan-part and CAD, but the refined loop of
// the molar's lips no longer cuts a region (tests/ui livelaneLoopExportsAndRegion).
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
namespace {
// The colour term's attraction of an edge: C times the square of its endpoints' mean colour
// field. Squared so the stroke's flanks (the two-ring spread) cost more than its centre line:
// on scan-part's painted stroke at 10% noise 0.284 L mean with C = 1 against 0.309 L for the
// plain mean (docs/scan-accuracy.md); symmetric like the mean.
inline double paintTerm(double colorWeight, float colorU, float colorV) {
  const double mean = 0.5 * (static_cast<double>(colorU) + colorV);
  return colorWeight * mean * mean;
}

// defaultWeight's body, inlined into the weights pass (a call per directed edge otherwise).
inline double defaultWeightInline(double lengthInL, double edgeStrength, double bacU, double bacV,
                                  double paint) {
  const double strength = 0.75 * edgeStrength + 0.25 * 0.5 * (bacU + bacV) + paint;
  const double s = strength + kStrengthFloor;
  return lengthInL / (s * s);
}
}  // namespace

double defaultWeight(double lengthInL, double edgeStrength, double bacU, double bacV,
                     double paint) {
  return defaultWeightInline(lengthInL, edgeStrength, bacU, bacV, paint);
}

void storeCosts(FieldSet& fields, EdgeCosts costs, const CostOptions& options) {
  fields.featureMask = std::move(costs.featureMask);
  fields.weight = std::move(costs.weight);
  fields.maxCost = costs.maxCost;
  static_cast<Eq5Weights&>(fields) = options;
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

namespace {

bool isEdgeFamily(CostMode m) {
  return m == CostMode::EdgeBac || m == CostMode::Robust || m == CostMode::Scaled ||
         m == CostMode::ScaledRobust || m == CostMode::Aniso || m == CostMode::MultiScale ||
         m == CostMode::Peak;
}

// The 99th percentile of the positive edge terms (a strided sample of at most 65536): noise
// spikes and the strongest crease no longer set the scale every other edge is read on.
// The value is the sample's order statistic at 0.99 (m - 1), as nth_element gives it, found
// as the smallest of the sample's top 1% kept in a min-heap: one comparison for nearly every
// element instead of nth_element's partitioning (a serial 0.3 ms at 38k vertices).
float robustScale(const std::vector<float>& term) {
  const size_t stride = std::max<size_t>(1, term.size() / 65536);
  size_t count = 0;
  for (size_t e = 0; e < term.size(); e += stride) count += term[e] > 0.0f;
  if (count == 0) return 0.0f;
  const size_t rank = static_cast<size_t>(0.99 * static_cast<double>(count - 1));
  const size_t top = count - rank;  // sorted ascending, the answer is the smallest of the top
  std::vector<float> heap;
  heap.reserve(top);
  const auto greater = std::greater<float>();
  for (size_t e = 0; e < term.size(); e += stride) {
    const float x = term[e];
    if (!(x > 0.0f)) continue;
    if (heap.size() < top) {
      heap.push_back(x);
      std::push_heap(heap.begin(), heap.end(), greater);
    } else if (x > heap.front()) {
      std::pop_heap(heap.begin(), heap.end(), greater);
      heap.back() = x;
      std::push_heap(heap.begin(), heap.end(), greater);
    }
  }
  return heap.front();
}

// Per vertex, the direction across the feature: the principal axis of the spread of the
// ring's face normals (a crease turns the normal across itself, not along); zero where the
// spread has no main axis. The vertex term weighs it where it is used.
std::vector<Eigen::Vector3f> acrossDirections(const Mesh& mesh, std::span<const Vec3> normals) {
  std::vector<Eigen::Vector3f> across(mesh.vertexCount(), Eigen::Vector3f::Zero());
  parallelFor(mesh.vertexCount(), [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v) {
      const auto faces = mesh.ringFaces(v);
      if (faces.size() < 2) continue;
      Vec3 mean = Vec3::Zero();
      for (int f : faces) mean += normals[f];
      mean /= static_cast<double>(faces.size());
      Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
      for (int f : faces) spread += (normals[f] - mean) * (normals[f] - mean).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread);
      const double lambda = std::max(0.0, solver.eigenvalues()[2] - solver.eigenvalues()[1]);
      if (lambda > 0.0) across[v] = solver.eigenvectors().col(2).cast<float>();
    }
  });
  return across;
}

// Penalty weight of an edge crossing the feature (Aniso): 1 + kCrossing * cos^2 of the edge
// with the across direction, times the direction's strength.
constexpr double kCrossing = 4.0;

}  // namespace

EdgeCosts computeEdgeCosts(const Mesh& mesh, const std::vector<float>& bac,
                           const CostOptions& options, std::span<const Vec3> faceNormals,
                           std::span<const float> colorField) {
  if (options.wz < 0 || options.wd < 0 || options.wg < 0)
    throw InvalidArgument("--weights must be non-negative");
  if (!(options.colorWeight >= 0)) throw InvalidArgument("--color-weight must be non-negative");
  const CostMode mode = resolveCostMode(options.mode);
  const int n = mesh.vertexCount();
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  const double lambda = effectiveLengthWeight(options);
  if (lambda < 0) throw InvalidArgument("--length-weight must be non-negative");
  const bool color = options.colorWeight > 0.0 && colorField.size() == static_cast<size_t>(n);
  EdgeCosts out;
  out.featureMask.resize(n);
  for (VertexId v = 0; v < n; ++v) out.featureMask[v] = bac[v] > options.threshold ? 1 : 0;
  // The weight array doubles as scratch: the edge modes first hold the dihedral term there,
  // `paper` holds eq. 5 until MAX_COST is known. No second per-edge array.
  std::vector<float>& weight = out.weight;
  double inverseEdgeTerm = 0.0;
  // The scaled modes read both the edge term and the vertex term at the noise's scale; on a
  // mesh without noise they are the unscaled modes exactly.
  std::vector<float> scaledBac;
  std::vector<Eigen::Vector3f> across;
  const bool scaled = mode == CostMode::Scaled || mode == CostMode::ScaledRobust ||
                      mode == CostMode::Aniso || mode == CostMode::MultiScale ||
                      mode == CostMode::Peak;
  PhaseTimer phases;
  if (isEdgeFamily(mode)) {
    const int passes =
        scaled ? smoothingPasses(estimateNoise(mesh, faceNormals),
                                 mode == CostMode::Peak ? kPeakNoisePerPass : kNoisePerPass)
               : 0;
    phases.mark("costs: noise estimate");
    HugePageVector<Vec3> own, raw;
    std::span<const Vec3> normals = faceNormals;
    if (passes > 0 || mode == CostMode::Aniso) {
      if (normals.empty()) raw = faceNormalArray(mesh);
      const std::span<const Vec3> base = raw.empty() ? normals : std::span<const Vec3>(raw);
      own = smoothFaceNormals(mesh, base, passes);
      normals = own;
      if (mode == CostMode::MultiScale) {
        // One pass finer localises the crease (the coarse term is flat across a band as wide
        // as its scale), the coarse scale keeps noise out: an edge must be strong at both.
        // Each is read over its own percentile; the mean is read over its own again below.
        weight = edgeDihedralTerm(
            mesh,
            passes > 1 ? std::span<const Vec3>(smoothFaceNormals(mesh, base, passes - 1)) : base);
        const float fineScale = robustScale(weight);
        const std::vector<float> coarse = edgeDihedralTerm(mesh, normals);
        const float coarseScale = robustScale(coarse);
        if (fineScale > 0.0f && coarseScale > 0.0f)
          for (size_t e = 0; e < weight.size(); ++e)
            weight[e] = std::sqrt(std::min(1.0f, weight[e] / fineScale) *
                                  std::min(1.0f, coarse[e] / coarseScale));
      }
      HugePageVector<Vec3>().swap(raw);
    }
    if (mode != CostMode::MultiScale || passes == 0) weight = edgeDihedralTerm(mesh, normals);
    phases.mark("costs: dihedral term");
    if (passes > 0)
      scaledBac =
          blurCurvature(mesh, approximateCurvature(mesh, CurvatureKind::Normal, normals), {});
    if (mode == CostMode::Aniso) across = acrossDirections(mesh, normals);
    float scale = 0.0f;
    if (mode == CostMode::Robust || mode == CostMode::ScaledRobust || mode == CostMode::Aniso ||
        mode == CostMode::MultiScale || mode == CostMode::Peak)
      scale = robustScale(weight);
    if (scale <= 0.0f)
      for (float x : weight) scale = std::max(scale, x);
    inverseEdgeTerm = scale > 0.0f ? 1.0 / scale : 0.0;
    // Smoothing at the noise's scale spreads a crease over a band whose top 1% the percentile
    // clamps flat, and inside a flat band length decides (the path cuts the inside of an arc).
    // Over its local peak the band keeps its crest; a clean mesh has no band to restore.
    if (mode == CostMode::Peak && passes > 0 && scale > 0.0f) {
      divideByLocalPeak(mesh, weight, scale, kPeakRings);
      inverseEdgeTerm = 1.0;
      // The vertex term likewise (over its own 99th percentile where nothing near is larger):
      // the weak wall at 15% noise 0.45 L instead of 0.49 (docs/scan-accuracy.md).
      divideVerticesByLocalPeak(mesh, scaledBac, robustScale(scaledBac), kPeakRings);
    }
    phases.mark("costs: scale");
  } else {
    assignLarge(weight, mesh.directedEdgeCount(), 0.0f);
  }
  const std::vector<float>& vertexTerm = scaledBac.empty() ? bac : scaledBac;

  // One pass per vertex: W, and for `paper` eq. 5 with MAX_COST. Only `paper` reads eq. 5
  // here: skipping it elsewhere (the strongest neighbour's search and a cosine per edge) took
  // a third of the weights pass of the default mode.
  const bool paper = mode == CostMode::Paper;
  SharedMax maxCost;
  parallelFor(n, [&](int begin, int end) {
    float chunkMax = -std::numeric_limits<float>::infinity();
    for (VertexId u = begin; u < end; ++u) {
      const Vec3& pu = mesh.point(u);
      if (paper) {
        const Vec3 a = strongestDirection(mesh, bac, u);
        const double aNorm = a.norm();
        for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
          const VertexId v = mesh.edgeTarget(e);
          const Vec3 b = mesh.point(v) - pu;
          const float cost = eq5(options.wz, options.wd, options.wg, bac, out.featureMask, u, v, a,
                                 aNorm, b, b.norm());
          chunkMax = std::max(chunkMax, cost);
          weight[e] = cost;
        }
        continue;
      }
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
        const VertexId v = mesh.edgeTarget(e);
        const Vec3 b = mesh.point(v) - pu;
        const double bNorm = b.norm();
        const double length = bNorm / L;
        const double paint =
            color ? paintTerm(options.colorWeight, colorField[u], colorField[v]) : 0.0;
        if (mode == CostMode::Length) {
          weight[e] = static_cast<float>(length / ((1.0 + paint) * (1.0 + paint)));
        } else if (isEdgeFamily(mode)) {
          const double edgeTerm = std::min(1.0, weight[e] * inverseEdgeTerm);
          double w = defaultWeightInline(length, edgeTerm, vertexTerm[u], vertexTerm[v], paint);
          if (!across.empty() && bNorm > 0.0) {  // Aniso: symmetric, cos^2 at both ends
            const Eigen::Vector3f unit = (b / bNorm).cast<float>();
            const double cu = unit.dot(across[u]), cv = unit.dot(across[v]);
            w *= 1.0 + kCrossing * 0.5 * (vertexTerm[u] * cu * cu + vertexTerm[v] * cv * cv);
          }
          weight[e] = static_cast<float>(w + lambda * length);
        }
      }
    }
    if (paper) maxCost.offer(chunkMax);
  });
  out.maxCost = paper && mesh.directedEdgeCount() > 0 ? maxCost.value() : 0.0f;
  phases.mark("costs: weights");
  if (mode == CostMode::Paper) {
    const float maxValue = out.maxCost;
    parallelFor(n, [&](int begin, int end) {
      for (VertexId u = begin; u < end; ++u) {
        for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
          const float cost = weight[e];
          const VertexId v = mesh.edgeTarget(e);
          double w = maxValue > 0.0f ? (maxValue - cost) / maxValue : 0.0;
          if (lambda > 0.0) w += lambda * (mesh.point(v) - mesh.point(u)).norm() / L;
          if (color) {
            const double paint = paintTerm(options.colorWeight, colorField[u], colorField[v]);
            w /= (1.0 + paint) * (1.0 + paint);
          }
          weight[e] = static_cast<float>(w);
        }
      }
    });
  }
  return out;
}

}  // namespace meshwire::core
