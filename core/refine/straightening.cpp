// The weighted straightening (ALGORITHMS.md section 8, step 3): every crossing slides along its
// edge to minimise the integral of rho, by projected Newton steps and Brent coordinate sweeps.
#include <algorithm>
#include <cmath>

#include "core/refine/path_refiner.h"

namespace meshwire::core {
namespace {

// Brent's minimisation (golden section with parabolic steps) of f on [lo, hi], starting at x.
template <typename F>
double brentMinimise(F&& f, double lo, double hi, double x, double fx, double tol) {
  constexpr double kGold = 0.3819660112501051;
  double a = lo, b = hi, v = x, w = x, fv = fx, fw = fx, d = 0.0, e = 0.0;
  for (int iter = 0; iter < 60; ++iter) {
    const double m = 0.5 * (a + b);
    const double tol1 = tol + 1e-12 * std::abs(x), tol2 = 2.0 * tol1;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol1) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double eTemp = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * eTemp) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = x >= m ? a - x : b - x;
      d = kGold * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

}  // namespace

// x's barycentric weights in band triangle lt as b0 + s db (db = 0 unless x slides on an edge).
void PathRefiner::affineBary(const Node& x, int lt, Eigen::Vector3d& b0,
                             Eigen::Vector3d& db) const {
  if (x.kind != 1) {
    b0 = baryIn(x, lt);
    db.setZero();
    return;
  }
  b0 = baryIn({1, x.index, 0.0}, lt);
  db = baryIn({1, x.index, 1.0}, lt) - b0;
}

double PathRefiner::pathCost(const std::vector<Node>& nodes, const std::vector<int>& tris) {
  double c = 0.0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) c += piece(tris[i], nodes[i], nodes[i + 1]);
  return c;
}

// One projected Newton step on every crossing parameter at once. The cost is a sum of pieces
// each depending on at most two neighbouring parameters, so its Hessian is tridiagonal (in
// closed form where the density has one, else central differences) and the step costs O(n).
// Parameters at an edge end that the gradient pushes outward stay fixed; the Hessian is shifted
// until positive definite; a halving line search keeps every accepted step a descent.
double PathRefiner::newtonStep(std::vector<Node>& nodes, const std::vector<int>& tris,
                               double cost) {
  const int n = static_cast<int>(nodes.size());
  constexpr double h = 1e-5;
  std::vector<double> g(n, 0.0), diag(n, 0.0), off(n, 0.0);  // off[i]: coupling i, i + 1
  auto variable = [&](int i) { return i > 0 && i + 1 < n && nodes[i].kind == 1; };
  for (int i = 0; i + 1 < n; ++i) {
    const bool va = variable(i), vb = variable(i + 1);
    if (!va && !vb) continue;
    // The piece's ends as affine functions of their parameters, decoded once per piece.
    const int lt = tris[i];
    const DensityPatch& p = patch(lt);
    Eigen::Vector3d a0, da, b0, db;
    affineBary(nodes[i], lt, a0, da);
    affineBary(nodes[i + 1], lt, b0, db);
    const double sa = nodes[i].s, sb = nodes[i + 1].s;
    PieceDerivatives pd;
    if (density_.pieceDerivatives(p, a0 + sa * da, da, b0 + sb * db, db, inverseL_, pd)) {
      if (va) g[i] += pd.fa, diag[i] += pd.faa;
      if (vb) g[i + 1] += pd.fb, diag[i + 1] += pd.fbb;
      if (va && vb) off[i] = pd.fab;
      continue;
    }
    // No closed form (a density given as a function): central differences, step h.
    auto f = [&](double xa, double xb) {
      return pieceCost(density_, p, a0 + xa * da, b0 + xb * db, inverseL_);
    };
    const double f00 = f(sa, sb);
    if (va) {
      const double fp = f(sa + h, sb), fm = f(sa - h, sb);
      g[i] += (fp - fm) / (2 * h);
      diag[i] += (fp - 2 * f00 + fm) / (h * h);
    }
    if (vb) {
      const double fp = f(sa, sb + h), fm = f(sa, sb - h);
      g[i + 1] += (fp - fm) / (2 * h);
      diag[i + 1] += (fp - 2 * f00 + fm) / (h * h);
    }
    if (va && vb)
      off[i] = (f(sa + h, sb + h) - f(sa + h, sb - h) - f(sa - h, sb + h) + f(sa - h, sb - h)) /
               (4 * h * h);
  }
  std::vector<uint8_t> active(n, 0);
  double maxDiag = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!variable(i)) continue;
    const double x = nodes[i].s;
    active[i] = !((x <= 0.0 && g[i] > 0.0) || (x >= 1.0 && g[i] < 0.0));
    if (active[i]) maxDiag = std::max(maxDiag, std::abs(diag[i]));
  }
  if (maxDiag == 0.0) return cost;
  // Thomas algorithm on (H + mu I) d = -g over the active parameters. A parameter at an edge
  // end whose step points outward is fixed and the system solved again (two passes).
  std::vector<double> d(n, 0.0), c(n, 0.0), r(n, 0.0);
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(d.begin(), d.end(), 0.0);
    for (double mu = 0.0;; mu = mu == 0.0 ? 1e-10 * maxDiag : mu * 10.0) {
      if (mu > 1e6 * maxDiag) return cost;
      bool ok = true;
      double prevC = 0.0, prevR = 0.0;
      bool prevActive = false;
      for (int i = 0; i < n && ok; ++i) {
        if (!active[i]) {
          prevActive = false;
          continue;
        }
        const double lower = prevActive ? off[i - 1] : 0.0;
        const double pivot = diag[i] + mu - lower * prevC;
        if (!(pivot > 0.0)) ok = false;
        const double upper = i + 1 < n && active[i + 1] ? off[i] : 0.0;
        c[i] = upper / pivot;
        r[i] = (-g[i] - lower * prevR) / pivot;
        prevC = c[i], prevR = r[i], prevActive = true;
      }
      if (!ok) continue;
      for (int i = n - 1; i >= 0; --i)
        if (active[i]) d[i] = r[i] - (i + 1 < n && active[i + 1] ? c[i] * d[i + 1] : 0.0);
      break;
    }
    bool fixedMore = false;
    for (int i = 0; i < n; ++i) {
      if (!active[i]) continue;
      const double x = nodes[i].s;
      if ((x <= 1e-12 && d[i] < 0.0) || (x >= 1.0 - 1e-12 && d[i] > 0.0)) {
        active[i] = 0;
        fixedMore = true;
      }
    }
    if (!fixedMore) break;
  }
  std::vector<double> start(n);
  for (int i = 0; i < n; ++i) start[i] = nodes[i].s;
  for (double alpha = 1.0; alpha > 1e-6; alpha *= 0.5) {
    for (int i = 0; i < n; ++i)
      if (active[i]) nodes[i].s = std::clamp(start[i] + alpha * d[i], 0.0, 1.0);
    const double next = pathCost(nodes, tris);
    if (next < cost) return next;
  }
  for (int i = 0; i < n; ++i) nodes[i].s = start[i];
  return cost;
}

// One sweep of coordinate descent: each crossing slides to the minimum of its two pieces by
// Brent's method. Slower than Newton, but it needs no smoothness (rho may jump across edges
// and P2's clamp has kinks), so it takes over where Newton stalls.
double PathRefiner::coordinateSweep(std::vector<Node>& nodes, const std::vector<int>& tris,
                                    bool forward) {
  const int n = static_cast<int>(nodes.size());
  const double width = 1.0 / (options_.steinerPoints + 1);
  for (int step = 1; step + 1 < n; ++step) {
    const int i = forward ? step : n - 1 - step;
    if (nodes[i].kind != 1) continue;
    Node& node = nodes[i];
    auto f = [&](double s) {
      node.s = s;
      return piece(tris[i - 1], nodes[i - 1], node) + piece(tris[i], node, nodes[i + 1]);
    };
    const double s0 = node.s;
    const double f0 = f(s0);
    const double lo = std::max(0.0, s0 - width), hi = std::min(1.0, s0 + width);
    double s = brentMinimise(f, lo, hi, s0, f0, 1e-11);
    // Brent never reports its end points: try them, the minimum may sit on a vertex.
    double fs = f(s);
    for (double end : {lo, hi}) {
      const double fe = f(end);
      if (fe < fs) s = end, fs = fe;
    }
    node.s = fs <= f0 ? s : s0;
  }
  return pathCost(nodes, tris);
}

// Newton steps until one gains less than the tolerance; a coordinate sweep only where Newton
// finds no descent at all (a crossing pinned at an edge end, a kink of rho): Brent's sweep
// costs about ten Newton steps and, measured on the molar and the bench walk, gains nothing
// once Newton's gains are small. A crossing reaching an edge end stays there for this pass;
// releaseVertices() then lets the curve leave that vertex.
double PathRefiner::straighten(std::vector<Node>& nodes, const std::vector<int>& tris,
                               int& sweeps) {
  double cost = pathCost(nodes, tris);
  for (int sweep = 0; sweep < options_.maxSweeps; ++sweep) {
    ++sweeps;
    double next = newtonStep(nodes, tris, cost);
    if (!(next < cost)) next = coordinateSweep(nodes, tris, sweep % 2 == 0);
    const double gain = cost - next;
    cost = next;
    if (!(gain > options_.tolerance * std::max(cost, 1e-300))) break;
  }
  return cost;
}

}  // namespace meshwire::core
