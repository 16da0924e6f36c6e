#include "core/sample/crease_block_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

using Eigen::Vector2d;
using S = CreaseBlockShape;

// One end cap in the (y, z) plane, counter-clockwise: positions, the profile index of each
// boundary vertex (-1 inside) and triangles in local indices.
struct Cap {
  std::vector<Vector2d> points;
  std::vector<int> profileIndex;
  std::vector<Triangle> triangles;
  int add(const Vector2d& p, int k) {
    points.push_back(p);
    profileIndex.push_back(k);
    return static_cast<int>(points.size()) - 1;
  }
  void addTriangle(int a, int b, int c) {
    const Vector2d u = points[b] - points[a], v = points[c] - points[a];
    if (u.x() * v.y() - u.y() * v.x() < 0.0) std::swap(b, c);
    triangles.push_back({a, b, c});
  }
};

}  // namespace

SampleMesh generateCreaseBlock(const CreaseBlockOptions& options) {
  const int nx = options.resolution;
  if (nx < 4 || nx > 2000)
    throw InvalidArgument("crease-block resolution must be in [4, 2000], got " +
                          std::to_string(nx));
  const double h = S::length / nx;
  const double r = S::filletRadius;
  auto cells = [&](double len, int least) {
    return std::max(least, static_cast<int>(std::lround(len / h)));
  };
  const int nRad = cells(r, 1), nTop = cells(S::depth - r, 1), nLeft = cells(S::height - r, 1);
  const int nArc = cells(std::numbers::pi * r / 2.0, 2);
  const int nA = nRad + nTop, nB = nLeft + nRad;
  const int M = nA + nB + nTop + nArc + nLeft;

  // The cap is an L-shaped grid (the block's rectangle minus the fillet corner's square) plus
  // the fillet's quarter disc as concentric rings zipped together. A single Coons patch would
  // need a fourth corner on the smooth arc, where its cells degenerate.
  auto gy = [&](int i) {
    return i <= nRad ? r * i / nRad : r + (S::depth - r) * (i - nRad) / nTop;
  };
  auto gz = [&](int j) {
    return j <= nLeft ? (S::height - r) * j / nLeft : S::height - r + r * (j - nLeft) / nRad;
  };
  const Vector2d centre(r, S::height - r);
  const int kTopBack = nA + nB, kArc = nA + nB + nTop, kFront = kArc + nArc;
  // Profile index of grid vertex (i, j), or -1 inside the cap.
  auto gridProfileIndex = [&](int i, int j) {
    if (j == 0) return i;
    if (i == nA) return nA + j;
    if (j == nB) return kTopBack + (nA - i);
    if (i == 0) return (kFront + (nLeft - j)) % M;
    return -1;
  };
  Cap cap;
  std::vector<int> grid(static_cast<size_t>(nA + 1) * (nB + 1), -1);
  for (int j = 0; j <= nB; ++j)
    for (int i = (j > nLeft ? nRad : 0); i <= nA; ++i)
      grid[j * (nA + 1) + i] = cap.add({gy(i), gz(j)}, gridProfileIndex(i, j));
  auto at = [&](int i, int j) { return grid[j * (nA + 1) + i]; };
  for (int j = 0; j < nB; ++j)
    for (int i = (j >= nLeft ? nRad : 0); i < nA; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if ((i + j) % 2 == 0) {
        cap.addTriangle(a, b, c), cap.addTriangle(a, c, d);
      } else {
        cap.addTriangle(a, b, d), cap.addTriangle(b, c, d);
      }
    }
  // Ring k (radius r k / nRad) runs from angle 90 degrees (grid column nRad) to 180 (grid row
  // nLeft) in m_k segments, m_k proportional to k so the arc spacing stays about h.
  std::vector<int> inner{at(nRad, nLeft)};
  std::vector<double> innerAngle{0.0};
  for (int k = 1; k <= nRad; ++k) {
    const int m =
        k == nRad ? nArc : std::max(1, static_cast<int>(std::lround(double(nArc) * k / nRad)));
    std::vector<int> outer;
    std::vector<double> outerAngle;
    for (int s = 0; s <= m; ++s) {
      const double frac = static_cast<double>(s) / m;
      outerAngle.push_back(frac);
      if (s == 0) {
        outer.push_back(at(nRad, nLeft + k));
      } else if (s == m) {
        outer.push_back(at(nRad - k, nLeft));
      } else {
        const double a = (0.5 + 0.5 * frac) * std::numbers::pi;
        outer.push_back(cap.add(centre + (r * k / nRad) * Vector2d(std::cos(a), std::sin(a)),
                                k == nRad ? kArc + s : -1));
      }
    }
    // Zip the two rings by increasing angle; every triangle spans consecutive rings.
    size_t i = 0, o = 0;
    while (i + 1 < inner.size() || o + 1 < outer.size()) {
      if (o + 1 < outer.size() &&
          (i + 1 == inner.size() || outerAngle[o + 1] <= innerAngle[i + 1])) {
        cap.addTriangle(inner[i], outer[o], outer[o + 1]);
        ++o;
      } else {
        cap.addTriangle(inner[i], outer[o], inner[i + 1]);
        ++i;
      }
    }
    inner = std::move(outer);
    innerAngle = std::move(outerAngle);
  }

  // Profile, counter-clockwise in (y, z), read off the cap's boundary so both agree exactly.
  std::vector<Vector2d> profile(M);
  for (size_t v = 0; v < cap.points.size(); ++v)
    if (cap.profileIndex[v] >= 0) profile[cap.profileIndex[v]] = cap.points[v];

  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  SampleMesh out;
  MeshGeometry& g = out.geometry;
  // Side strip: vertex (k, i) = profile[k] at x_i. Interior rings slide along x only, which
  // keeps them on their plane or cylinder and the creases (lines along x) on the creases.
  std::vector<double> rowOffset(M, 0.0);
  if (options.irregular) {
    std::mt19937 rowRng(options.seed * 2654435761u + 17u);
    std::uniform_real_distribution<double> shift(-0.45, 0.45);
    for (double& o : rowOffset) o = shift(rowRng);
  }
  for (int i = 0; i <= nx; ++i) {
    const double x = i == 0 ? 0.0 : i == nx ? S::length : h * (i + jitter(rng));
    for (int k = 0; k < M; ++k) {
      // |offset| + |jitter| < 0.55 cells: x stays increasing along every row.
      const double xk = i == 0 || i == nx ? x : x + h * rowOffset[k];
      g.points.emplace_back(xk, profile[k].x(), profile[k].y());
    }
  }
  auto side = [&](int k, int i) { return i * M + (k % M); };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < M; ++k) {
      // Outward: (profile tangent) x (+x) points out of a counter-clockwise profile.
      const int a = side(k, i), b = side(k + 1, i), c = side(k + 1, i + 1), d = side(k, i + 1);
      if ((i + k) % 2 == 0) {
        g.triangles.push_back({a, b, c});
        g.triangles.push_back({a, c, d});
      } else {
        g.triangles.push_back({a, b, d});
        g.triangles.push_back({b, c, d});
      }
    }
  for (int end = 0; end < 2; ++end) {
    std::vector<int> global(cap.points.size());
    const double x = end == 0 ? 0.0 : S::length;
    for (size_t v = 0; v < cap.points.size(); ++v) {
      if (cap.profileIndex[v] >= 0) {
        global[v] = side(cap.profileIndex[v], end == 0 ? 0 : nx);
      } else {
        // In-plane jitter: small against the cap's cells (spacing about h, angles >= 30 deg).
        const Vector2d p = cap.points[v] + h * Vector2d(jitter(rng), jitter(rng));
        global[v] = static_cast<int>(g.points.size());
        g.points.emplace_back(x, p.x(), p.y());
      }
    }
    // Counter-clockwise in (y, z) faces +x: right for the x = length cap, flipped at x = 0.
    for (const Triangle& t : cap.triangles)
      g.triangles.push_back(end == 1 ? Triangle{global[t[0]], global[t[1]], global[t[2]]}
                                     : Triangle{global[t[0]], global[t[2]], global[t[1]]});
  }

  auto addFeature = [&](std::string name, bool closed, std::vector<int> vertices) {
    Polyline line;
    for (int v : vertices) line.push_back(g.points[v]);
    out.featureNames.push_back(std::move(name));
    out.features.push_back(std::move(line));
    out.featureClosed.push_back(closed);
  };
  auto alongX = [&](int k) {
    std::vector<int> v;
    for (int i = 0; i <= nx; ++i) v.push_back(side(k, i));
    return v;
  };
  auto ring = [&](int i) {
    std::vector<int> v;
    for (int k = 0; k < M; ++k) v.push_back(side(k, i));
    return v;
  };
  addFeature("sharp-bottom-front", false, alongX(0));
  addFeature("sharp-bottom-back", false, alongX(nA));
  addFeature("sharp-top-back", false, alongX(kTopBack));
  addFeature("sharp-end-x0", true, ring(0));
  addFeature("sharp-end-x1", true, ring(nx));
  addFeature("fillet-tangent-top", false, alongX(kArc));
  addFeature("fillet-tangent-front", false, alongX(kFront));
  return out;
}

}  // namespace meshwire::core
