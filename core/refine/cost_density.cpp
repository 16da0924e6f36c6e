// The densities of the three --cost modes, and the Gauss-Legendre integral of rho along a
// straight piece inside one triangle that both the Steiner graph and the straightening use.
#include "core/refine/cost_density.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/fields/edge_costs.h"

namespace meshwire::core {
namespace {

Vec3 positionOf(const DensityPatch& patch, const Eigen::Vector3d& b) {
  return b[0] * patch.corner[0] + b[1] * patch.corner[1] + b[2] * patch.corner[2];
}

class UniformDensity final : public CostDensity {
 public:
  explicit UniformDensity(const Mesh& mesh) : CostDensity(mesh) {}
  void fill(int triangle, DensityPatch& patch) const override { fillCorners(triangle, patch); }
  double rho(const DensityPatch&, const Eigen::Vector3d&, const Vec3&) const override {
    return 1.0;
  }
};

class FunctionDensity final : public CostDensity {
 public:
  FunctionDensity(const Mesh& mesh, std::function<double(const Vec3&)> f)
      : CostDensity(mesh), f_(std::move(f)) {}
  void fill(int triangle, DensityPatch& patch) const override { fillCorners(triangle, patch); }
  double rho(const DensityPatch& patch, const Eigen::Vector3d& b, const Vec3&) const override {
    return f_(positionOf(patch, b));
  }

 private:
  std::function<double(const Vec3&)> f_;
};

// Symmetric weights W per directed edge -> g per edge and vertex -> interpolated rho.
class EdgeWeightDensity final : public CostDensity {
 public:
  EdgeWeightDensity(const Mesh& mesh, std::span<const float> weights, double lambda,
                    DensityInterpolation interpolation)
      : CostDensity(mesh), weights_(weights), lambda_(lambda), interpolation_(interpolation) {
    L_ = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  }

  void fill(int triangle, DensityPatch& patch) const override {
    fillCorners(triangle, patch);
    const Triangle& t = mesh().triangle(triangle);
    for (int k = 0; k < 3; ++k) {
      patch.value[k] = vertexG(t[k]);
      const EdgeId e = mesh().findEdge(t[(k + 1) % 3], t[(k + 2) % 3]);
      patch.value[3 + k] = e >= 0 ? edgeG(e) : patch.value[k];
      if (interpolation_ == DensityInterpolation::Smooth)
        patch.cornerGradient[k] = vertexGradient(t[k], patch.value[k]);
    }
  }

  double rho(const DensityPatch& patch, const Eigen::Vector3d& b, const Vec3&) const override {
    const double* v = patch.value;
    double g;
    if (interpolation_ == DensityInterpolation::Smooth) {
      const Vec3 x = positionOf(patch, b);
      g = 0.0;
      for (int k = 0; k < 3; ++k)
        g += b[k] * (v[k] + 0.5 * patch.cornerGradient[k].dot(x - patch.corner[k]));
      // Extrapolated gradients may overshoot; g stays within the triangle's vertex values and
      // above the strength floor, so rho stays finite.
      const double lo = std::min({v[0], v[1], v[2]}), hi = std::max({v[0], v[1], v[2]});
      g = std::clamp(g, std::max(lo - 0.5 * (hi - lo), 0.05), hi + 0.5 * (hi - lo));
    } else if (interpolation_ == DensityInterpolation::EdgeExact) {
      const double w0 = b[1] * b[2], w1 = b[2] * b[0], w2 = b[0] * b[1];
      const double sum = w0 + w1 + w2;
      if (sum > 1e-300) {
        g = (w0 * v[3] + w1 * v[4] + w2 * v[5]) / sum;
      } else {
        // At a corner the value depends on the direction of approach; a point has no length.
        const int k = b[0] >= b[1] && b[0] >= b[2] ? 0 : b[1] >= b[2] ? 1 : 2;
        g = 0.5 * (v[3 + (k + 1) % 3] + v[3 + (k + 2) % 3]);
      }
    } else {
      g = 0.0;
      for (int k = 0; k < 3; ++k)
        g += b[k] * (2.0 * b[k] - 1.0) * v[k] + 4.0 * b[(k + 1) % 3] * b[(k + 2) % 3] * v[3 + k];
      // P2 overshoots between a high and a low node; the clamp keeps rho within the range
      // its nodes allow (and positive).
      const double lo = *std::min_element(v, v + 6), hi = *std::max_element(v, v + 6);
      g = std::clamp(g, lo, hi);
    }
    return 1.0 / (g * g) + lambda_;
  }

 private:
  // g_e = (rho_e - lambda)^(-1/2) with rho_e = W_e L / |e|, the graph weight per unit length.
  double edgeG(EdgeId e) const {
    const VertexId u = mesh().edgeSource(e), v = mesh().edgeTarget(e);
    const double length = (mesh().point(v) - mesh().point(u)).norm() / L_;
    if (length <= 0.0) return 1.0;
    const double rhoE = weights_[e] / length - lambda_;
    return 1.0 / std::sqrt(std::max(rhoE, 1e-12));
  }
  double vertexG(VertexId v) const {
    // The strongest edge, not the mean: a vertex on a feature has two feature edges among
    // five or six, and the mean would rank it below a vertex beside the feature with three
    // moderate ones (measured on the molar: worst fissure 0.177 / 0.673 L against 0.208 /
    // 0.882 L with the mean).
    double best = 0.0;
    for (EdgeId e = mesh().edgeBegin(v); e < mesh().edgeEnd(v); ++e)
      best = std::max(best, edgeG(e));
    return best > 0.0 ? best : 1.0;
  }

  // Least-squares gradient of g over v's one-ring in v's tangent plane.
  Vec3 vertexGradient(VertexId v, double gv) const {
    const Vec3 n = mesh().vertexNormal(v);
    Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    if (n.squaredNorm() == 0.0) return Vec3::Zero();
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (VertexId w : mesh().neighbors(v)) {
      const Vec3 d = mesh().point(w) - mesh().point(v);
      const Eigen::Vector2d q(d.dot(t1), d.dot(t2));
      a += q * q.transpose();
      rhs += q * (vertexG(w) - gv);
    }
    if (std::abs(a.determinant()) < 1e-12 * a.squaredNorm()) return Vec3::Zero();
    const Eigen::Vector2d grad = a.ldlt().solve(rhs);
    return grad[0] * t1 + grad[1] * t2;
  }

  std::span<const float> weights_;
  double lambda_;
  DensityInterpolation interpolation_;
  double L_ = 1.0;
};

class PaperDensity final : public CostDensity {
 public:
  PaperDensity(const Mesh& mesh, const FieldSet& fields, const CostOptions& options)
      : CostDensity(mesh),
        fields_(fields),
        options_(options),
        lambda_(effectiveLengthWeight(options)) {}

  void fill(int triangle, DensityPatch& patch) const override {
    fillCorners(triangle, patch);
    const Triangle& t = mesh().triangle(triangle);
    for (int k = 0; k < 3; ++k) patch.value[k] = fields_.bac[t[k]];
    // Gradient of the linear interpolant: solve in the triangle's plane.
    const Vec3 e1 = patch.corner[1] - patch.corner[0], e2 = patch.corner[2] - patch.corner[0];
    const Vec3 n = e1.cross(e2);
    const double nn = n.squaredNorm();
    if (nn > 0.0) {
      const double d1 = patch.value[1] - patch.value[0], d2 = patch.value[2] - patch.value[0];
      patch.gradient = (d1 * e2.cross(n) + d2 * n.cross(e1)) / nn;
    }
  }

  double rho(const DensityPatch& patch, const Eigen::Vector3d& b,
             const Vec3& direction) const override {
    const double bac = b[0] * patch.value[0] + b[1] * patch.value[1] + b[2] * patch.value[2];
    const double gn = patch.gradient.norm();
    const double cosine = gn > 0.0 ? std::abs(patch.gradient.dot(direction)) / gn : 0.0;
    const double cost = options_.wz * (bac > options_.threshold ? 1.0 : 0.0) +
                        options_.wd * (1.0 + cosine) + options_.wg * bac;
    const double maxCost = fields_.maxCost;
    const double w = maxCost > 0.0 ? (maxCost - cost) / maxCost : 0.0;
    // A cost above MAX_COST (the interpolation may exceed every edge) would make rho negative.
    return std::max(w, 1e-6) + lambda_;
  }
  bool directed() const override { return true; }

 private:
  const FieldSet& fields_;
  CostOptions options_;
  double lambda_;
};

}  // namespace

void CostDensity::fillCorners(int triangle, DensityPatch& patch) const {
  patch.triangle = triangle;
  const Triangle& t = mesh_->triangle(triangle);
  for (int k = 0; k < 3; ++k) patch.corner[k] = mesh_->point(t[k]);
}

std::unique_ptr<CostDensity> makeUniformDensity(const Mesh& mesh) {
  return std::make_unique<UniformDensity>(mesh);
}

std::unique_ptr<CostDensity> makeFunctionDensity(const Mesh& mesh,
                                                 std::function<double(const Vec3&)> rho) {
  return std::make_unique<FunctionDensity>(mesh, std::move(rho));
}

std::unique_ptr<CostDensity> makeCostDensity(const Mesh& mesh, const FieldSet& fields,
                                             const CostOptions& options,
                                             DensityInterpolation interpolation) {
  switch (options.mode) {
    case CostMode::Length:
      return makeUniformDensity(mesh);
    case CostMode::Paper:
      return std::make_unique<PaperDensity>(mesh, fields, options);
    case CostMode::Default:
      break;
  }
  return std::make_unique<EdgeWeightDensity>(mesh, fields.weight, effectiveLengthWeight(options),
                                             interpolation);
}

double pieceCost(const CostDensity& density, const DensityPatch& patch, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, double inverseL) {
  const Vec3 pa = positionOf(patch, a), pb = positionOf(patch, b);
  const Vec3 d = pb - pa;
  const double length = d.norm();
  if (length <= 0.0) return 0.0;
  const Vec3 direction = d / length;
  // Three-point Gauss-Legendre on [0, 1]: nodes 1/2 -+ sqrt(3/5)/2, weights 5/18, 8/18, 5/18.
  constexpr double kOffset = 0.3872983346207417;
  const double r0 = density.rho(patch, a + (0.5 - kOffset) * (b - a), direction);
  const double r1 = density.rho(patch, 0.5 * (a + b), direction);
  const double r2 = density.rho(patch, a + (0.5 + kOffset) * (b - a), direction);
  return length * inverseL * (5.0 * r0 + 8.0 * r1 + 5.0 * r2) / 18.0;
}

double pieceCostMidpoint(const CostDensity& density, const DensityPatch& patch,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b, double inverseL) {
  const Vec3 d = positionOf(patch, b) - positionOf(patch, a);
  const double length = d.norm();
  if (length <= 0.0) return 0.0;
  return length * inverseL * density.rho(patch, 0.5 * (a + b), d / length);
}

}  // namespace meshwire::core
