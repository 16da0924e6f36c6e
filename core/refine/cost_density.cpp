// The densities of the three --cost modes, the Gauss-Legendre integral of rho along a straight
// piece inside one triangle (Steiner graph and straightening) and its closed-form derivatives.
#include "core/refine/cost_density.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/fields/edge_costs.h"

namespace meshwire::core {
namespace {

Vec3 positionOf(const DensityPatch& patch, const Eigen::Vector3d& b) {
  return b[0] * patch.corner[0] + b[1] * patch.corner[1] + b[2] * patch.corner[2];
}

constexpr double kGaussT[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
constexpr double kShortPiece = 1e-3;  // in L, see quadraticPieceDerivatives
constexpr double kGaussW[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// F = (l / L) R with l the piece's length and R = sum_q w_q rho(b_q), b_q = (1 - t_q) a + t_q b,
// and rho(b) = r(g(b)) for g(b) = b^T Q b (Q symmetric; quad == nullptr: rho constant
// `constantRho`). Derivatives by the product rule; g clamped: its derivatives are zero there.
bool quadraticPieceDerivatives(const DensityPatch& patch, const double* quad, double lo, double hi,
                               double lambda, double constantRho, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& da, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& db, double inverseL, PieceDerivatives& out) {
  auto position = [&](const Eigen::Vector3d& w) { return positionOf(patch, w); };
  const Vec3 d = position(b) - position(a);
  const Vec3 ea = -position(da), eb = position(db);  // d's derivatives in sa and sb
  const double l = d.norm();
  out = {};
  // A piece shorter than kShortPiece L (a crossing released just beside a vertex) sits on the
  // length's kink, where the exact derivatives (gradient +-1, curvature 1 / l) pin the crossing
  // and stall the Newton step: the caller's finite differences smooth the kink instead.
  if (l < kShortPiece / inverseL) return false;
  const double la = d.dot(ea) / l, lb = d.dot(eb) / l;
  const double laa = (ea.dot(ea) - la * la) / l, lbb = (eb.dot(eb) - lb * lb) / l,
               lab = (ea.dot(eb) - la * lb) / l;
  double R = 0.0, Ra = 0.0, Rb = 0.0, Raa = 0.0, Rbb = 0.0, Rab = 0.0;
  if (!quad) {
    R = constantRho;
  } else {
    Eigen::Matrix3d Q;
    Q << quad[0], quad[5], quad[4], quad[5], quad[1], quad[3], quad[4], quad[3], quad[2];
    const double qaa = da.dot(Q * da), qbb = db.dot(Q * db), qab = da.dot(Q * db);
    for (int q = 0; q < 3; ++q) {
      const double t = kGaussT[q], w = kGaussW[q];
      const Eigen::Vector3d x = (1.0 - t) * a + t * b;
      const Eigen::Vector3d Qx = Q * x;
      const double graw = x.dot(Qx);
      const double g = std::clamp(graw, lo, hi);
      const double rho = 1.0 / (g * g) + lambda;
      R += w * rho;
      if (graw < lo || graw > hi) continue;
      const double r1 = -2.0 / (g * g * g), r2 = 6.0 / (g * g * g * g);
      const double ga = 2.0 * (1.0 - t) * Qx.dot(da), gb = 2.0 * t * Qx.dot(db);
      const double gaa = 2.0 * (1.0 - t) * (1.0 - t) * qaa, gbb = 2.0 * t * t * qbb,
                   gab = 2.0 * (1.0 - t) * t * qab;
      Ra += w * r1 * ga;
      Rb += w * r1 * gb;
      Raa += w * (r2 * ga * ga + r1 * gaa);
      Rbb += w * (r2 * gb * gb + r1 * gbb);
      Rab += w * (r2 * ga * gb + r1 * gab);
    }
  }
  out.f = inverseL * l * R;
  out.fa = inverseL * (la * R + l * Ra);
  out.fb = inverseL * (lb * R + l * Rb);
  out.faa = inverseL * (laa * R + 2.0 * la * Ra + l * Raa);
  out.fbb = inverseL * (lbb * R + 2.0 * lb * Rb + l * Rbb);
  out.fab = inverseL * (lab * R + la * Rb + lb * Ra + l * Rab);
  return true;
}

class UniformDensity final : public CostDensity {
 public:
  explicit UniformDensity(const Mesh& mesh) : CostDensity(mesh) {}
  using CostDensity::fill;
  void fill(int triangle, DensityPatch& patch) const override { fillCorners(triangle, patch); }
  double rho(const DensityPatch&, const Eigen::Vector3d&, const Vec3&) const override {
    return 1.0;
  }
  bool pieceDerivatives(const DensityPatch& patch, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& da, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& db, double inverseL,
                        PieceDerivatives& out) const override {
    return quadraticPieceDerivatives(patch, nullptr, 0, 0, 0, 1.0, a, da, b, db, inverseL, out);
  }
};

class FunctionDensity final : public CostDensity {
 public:
  FunctionDensity(const Mesh& mesh, std::function<double(const Vec3&)> f)
      : CostDensity(mesh), f_(std::move(f)) {}
  using CostDensity::fill;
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

  using CostDensity::fill;
  void fill(int triangle, DensityPatch& patch) const override {
    VertexCache none;
    fillWith(triangle, patch, none, false);
  }
  void fill(std::span<const int> triangles, std::span<DensityPatch> patches) const override {
    VertexCache cache;
    cache.reserve(triangles.size());
    for (size_t i = 0; i < triangles.size(); ++i) fillWith(triangles[i], patches[i], cache, true);
  }

  double rho(const DensityPatch& patch, const Eigen::Vector3d& b, const Vec3&) const override {
    const double* v = patch.value;
    double g;
    if (interpolation_ == DensityInterpolation::Smooth) {
      const double* q = patch.quad;
      g = b[0] * (q[0] * b[0] + 2.0 * (q[5] * b[1] + q[4] * b[2])) +
          b[1] * (q[1] * b[1] + 2.0 * q[3] * b[2]) + q[2] * b[2] * b[2];
      g = std::clamp(g, patch.gLo, patch.gHi);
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

  // Smooth clamps g to at most gHi, and 1 / g^2 + lambda falls monotonically in g (also in
  // floating point), so no rho in the triangle is below this.
  double rhoLowerBound(const DensityPatch& patch) const override {
    if (interpolation_ != DensityInterpolation::Smooth || !(patch.gHi > 0.0)) return 0.0;
    return 1.0 / (patch.gHi * patch.gHi) + lambda_;
  }

  bool pieceDerivatives(const DensityPatch& patch, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& da, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& db, double inverseL,
                        PieceDerivatives& out) const override {
    if (interpolation_ != DensityInterpolation::Smooth) return false;
    return quadraticPieceDerivatives(patch, patch.quad, patch.gLo, patch.gHi, lambda_, 0.0, a, da,
                                     b, db, inverseL, out);
  }

 private:
  // A vertex's g and least-squares gradient, shared by the triangles of one batch fill.
  struct VertexData {
    double g = 0.0;
    Vec3 gradient = Vec3::Zero();
    bool hasGradient = false;
  };
  using VertexCache = std::unordered_map<VertexId, VertexData>;

  void fillWith(int triangle, DensityPatch& patch, VertexCache& cache, bool useCache) const {
    fillCorners(triangle, patch);
    const Triangle& t = mesh().triangle(triangle);
    const bool smooth = interpolation_ == DensityInterpolation::Smooth;
    for (int k = 0; k < 3; ++k) {
      const EdgeId e = mesh().findEdge(t[(k + 1) % 3], t[(k + 2) % 3]);
      if (!useCache) {
        patch.value[k] = vertexG(t[k]);
        if (smooth) patch.cornerGradient[k] = vertexGradient(t[k], patch.value[k]);
      } else {
        patch.value[k] = cachedG(t[k], cache);
        VertexData& d = cache[t[k]];
        if (smooth && !d.hasGradient) {
          d.gradient = vertexGradient(t[k], d.g, &cache);
          d.hasGradient = true;
        }
        patch.cornerGradient[k] = d.gradient;
      }
      patch.value[3 + k] = e >= 0 ? edgeG(t[(k + 1) % 3], e) : patch.value[k];
    }
    if (!smooth) return;
    // g(b) = sum_k b_k (v_k + grad_k . (x - p_k) / 2) with x - p_k = sum_j b_j (p_j - p_k)
    // (sum b = 1): sum_kj b_k b_j ((v_k + v_j) / 2 + (G_kj + G_jk) / 4), G_kj = grad_k . (p_j -
    // p_k).
    const double* v = patch.value;
    double G[3][3];
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        G[k][j] = patch.cornerGradient[k].dot(patch.corner[j] - patch.corner[k]);
    auto q = [&](int k, int j) { return 0.5 * (v[k] + v[j]) + 0.25 * (G[k][j] + G[j][k]); };
    patch.quad[0] = v[0], patch.quad[1] = v[1], patch.quad[2] = v[2];
    patch.quad[3] = q(1, 2), patch.quad[4] = q(2, 0), patch.quad[5] = q(0, 1);
    // Extrapolated gradients may overshoot; g stays within the triangle's vertex values widened
    // by half and above the strength floor, so rho stays finite.
    const double lo = std::min({v[0], v[1], v[2]}), hi = std::max({v[0], v[1], v[2]});
    patch.gLo = std::max(lo - 0.5 * (hi - lo), 0.05);
    patch.gHi = hi + 0.5 * (hi - lo);
  }

  // g_e = (rho_e - lambda)^(-1/2) with rho_e = W_e L / |e|, the graph weight per unit length.
  // u is e's source (callers know it; Mesh::edgeSource would search for it).
  double edgeG(VertexId u, EdgeId e) const {
    const VertexId v = mesh().edgeTarget(e);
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
      best = std::max(best, edgeG(v, e));
    return best > 0.0 ? best : 1.0;
  }

  double cachedG(VertexId v, VertexCache& cache) const {
    const auto [it, inserted] = cache.try_emplace(v);
    if (inserted) it->second.g = vertexG(v);
    return it->second.g;
  }

  // grad g at v: the linear term of a least-squares quadratic fit of g over v's one-ring in
  // v's tangent plane (with g(v) held). `Smooth` is exact for a quadratic g only if the
  // gradients are; the plain linear fit is exact for a quadratic only on a ring symmetric
  // about v, and on a jittered ring it reads g's curvature as a gradient, which moved rho's
  // minimum off the crease at the block's loop corners (max 0.251 -> 0.20 L with this fit).
  // Fewer than six neighbours (a boundary, a low valence) or a near-singular fit: the linear fit.
  Vec3 vertexGradient(VertexId v, double gv, VertexCache* cache = nullptr) const {
    const Vec3 n = mesh().vertexNormal(v);
    if (n.squaredNorm() == 0.0) return Vec3::Zero();
    const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    Eigen::Matrix<double, 5, 5> a = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
    const auto ring = mesh().neighbors(v);
    for (VertexId w : ring) {
      const Vec3 d = mesh().point(w) - mesh().point(v);
      const double x = d.dot(t1), y = d.dot(t2);
      const double dg = (cache ? cachedG(w, *cache) : vertexG(w)) - gv;
      Eigen::Matrix<double, 5, 1> r;
      r << x, y, 0.5 * x * x, x * y, 0.5 * y * y;
      a.selfadjointView<Eigen::Lower>().rankUpdate(r);
      rhs += r * dg;
    }
    const Eigen::Matrix2d a1 = a.topLeftCorner<2, 2>().selfadjointView<Eigen::Lower>();
    if (ring.size() >= 6) {
      const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(a.selfadjointView<Eigen::Lower>());
      const Eigen::Matrix<double, 5, 1> c = ldlt.solve(rhs);
      const auto& diag = ldlt.vectorD();
      if (ldlt.info() == Eigen::Success && c.allFinite() &&
          diag.minCoeff() > 1e-6 * diag.maxCoeff())
        return c[0] * t1 + c[1] * t2;
    }
    if (std::abs(a1.determinant()) < 1e-12 * a1.squaredNorm()) return Vec3::Zero();
    const Eigen::Vector2d grad = a1.ldlt().solve(rhs.head<2>());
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

  using CostDensity::fill;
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

void CostDensity::fill(std::span<const int> triangles, std::span<DensityPatch> patches) const {
  for (size_t i = 0; i < triangles.size(); ++i) fill(triangles[i], patches[i]);
}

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
    default:  // every edge-weight mode: rho is read from the weights themselves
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
