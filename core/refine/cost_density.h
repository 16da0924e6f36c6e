// The cost density rho (cost per unit length, in units of L) whose integral refinement
// minimises off the edge graph (ALGORITHMS.md section 8; the wrapping weights of paper 3.3).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

// How a symmetric mode extends its per-edge weights over each triangle. Both work on
// g = (rho - lambda)^(-1/2), which for the default cost is the edge strength s + 0.05, so the
// interpolated field stays bounded and positive.
enum class DensityInterpolation {
  // g(x) = sum_e w_e g_e / sum_e w_e with w_e = lambda_i lambda_j for the edge (i, j):
  // exactly g_e on every edge, so an edge's integral of rho is its graph weight W exactly.
  EdgeExact,
  // Quadratic (P2) Lagrange interpolation through the three vertex values (largest g of the
  // vertex's edges) and the three edge values at the midpoints, clamped to their range: its
  // maximum may lie between nodes, so a feature between vertices is found between them.
  Quadratic,
  // g(x) = sum_k lambda_k (g_k + grad g_k . (x - p_k) / 2) over the corners, g_k the largest g of
  // the vertex's edges and grad g_k its least-squares gradient over the one-ring: the mean of
  // the linear and the gradient-extrapolated interpolants, exact for every quadratic field
  // (their errors are equal and opposite), so a ridge between vertices is found between them.
  Smooth,
};

// What a density needs of one triangle, filled once per triangle a refinement visits.
struct DensityPatch {
  int triangle = -1;
  Vec3 corner[3];
  // Symmetric modes: g at corners 0..2, then g of the edges opposite corners 0..2.
  // Paper mode: BAC at the corners in [0..2].
  double value[6] = {0, 0, 0, 0, 0, 0};
  Vec3 gradient = Vec3::Zero();  // paper mode: gradient of the linear BAC in the triangle
  Vec3 cornerGradient[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // Smooth: grad g_k
  // Smooth: g(b) = b^T Q b (b barycentric, sum 1), Q symmetric: Q00 Q11 Q22 Q12 Q20 Q01, and the
  // clamp range [gLo, gHi]. The same interpolant as the corner formula, evaluated in 12 flops.
  double quad[6] = {0, 0, 0, 0, 0, 0};
  double gLo = 0.0, gHi = 0.0;
};

// A piece's cost F(sa, sb) between ends a0 + sa da and b0 + sb db (barycentric) and its first
// and second derivatives in sa and sb: what the straightening's Newton step needs.
struct PieceDerivatives {
  double f = 0.0, fa = 0.0, fb = 0.0, faa = 0.0, fbb = 0.0, fab = 0.0;
};

// rho(x, d) > 0 at barycentric x of a triangle, for a curve moving in unit direction d.
// Only a directed density (the paper's fd) reads d.
class CostDensity {
 public:
  virtual ~CostDensity() = default;
  virtual void fill(int triangle, DensityPatch& patch) const = 0;
  // Many triangles at once (a refinement band): a density may share per-vertex work between
  // them (each vertex's g and gradient once instead of once per triangle touching it).
  virtual void fill(std::span<const int> triangles, std::span<DensityPatch> patches) const;
  virtual double rho(const DensityPatch& patch, const Eigen::Vector3d& barycentric,
                     const Vec3& direction) const = 0;
  virtual bool directed() const { return false; }
  // A value rho never falls below anywhere in the patch's triangle, for any direction (0 when
  // the density has no such bound): the Steiner search skips a piece whose cost could not
  // improve its end even at this density.
  virtual double rhoLowerBound(const DensityPatch& /*patch*/) const { return 0.0; }
  // F and its derivatives in closed form, with pieceCost's three-point Gauss-Legendre rule;
  // false where the density has no closed form or the piece is too short for it (the caller
  // then uses finite differences).
  virtual bool pieceDerivatives(const DensityPatch& /*patch*/, const Eigen::Vector3d& /*a*/,
                                const Eigen::Vector3d& /*da*/, const Eigen::Vector3d& /*b*/,
                                const Eigen::Vector3d& /*db*/, double /*inverseL*/,
                                PieceDerivatives& /*out*/) const {
    return false;
  }
  const Mesh& mesh() const { return *mesh_; }

 protected:
  explicit CostDensity(const Mesh& mesh) : mesh_(&mesh) {}
  void fillCorners(int triangle, DensityPatch& patch) const;

 private:
  const Mesh* mesh_;
};

// rho for a --cost mode on computed fields (fields.weight must be that mode's weights):
//   length:  rho = 1 (the graph weight |uv| / L is the length in L);
//   default: rho = g(x)^-2 + lambda, g interpolated from g_e = (W_e L / |e| - lambda)^-1/2,
//            i.e. g_e = s_e + 0.05 with s_e the edge strength of the default weight;
//   paper:   rho = (MAX - wz fz(x) - wd fd(x, d) - wg B(x)) / MAX + lambda with B the linear
//            BAC, fz = [B > threshold] and fd = 1 + |cos(grad B, d)| (the strongest neighbour
//            read as the gradient): the integral along an edge is W |e| / L up to that reading.
std::unique_ptr<CostDensity> makeCostDensity(
    const Mesh& mesh, const FieldSet& fields, const CostOptions& options,
    DensityInterpolation interpolation = DensityInterpolation::Smooth);

// rho = 1 everywhere (also what --cost length gives).
std::unique_ptr<CostDensity> makeUniformDensity(const Mesh& mesh);

// rho(position) from a function (tests: analytic densities such as a two-region plane).
std::unique_ptr<CostDensity> makeFunctionDensity(const Mesh& mesh,
                                                 std::function<double(const Vec3&)> rho);

// Integral of rho along the straight piece a -> b inside `patch`'s triangle (barycentric
// endpoints), in units of L times model length / L: length / L times the mean of rho by
// three-point Gauss-Legendre (exact for rho polynomial of degree 5 along the piece).
double pieceCost(const CostDensity& density, const DensityPatch& patch, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, double inverseL);
// The midpoint rule (exact for rho linear along the piece): the graph search's cheap estimate.
double pieceCostMidpoint(const CostDensity& density, const DensityPatch& patch,
                         const Eigen::Vector3d& a, const Eigen::Vector3d& b, double inverseL);

}  // namespace meshwire::core
