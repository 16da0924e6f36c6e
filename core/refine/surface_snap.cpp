// Least-density point in a vertex's fan: coarse grid, then pattern search, ties to the vertex.
#include "core/refine/surface_snap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshwire::core {

namespace {

// Where the fan's least rho is on its rim, the search keeps to the points with at least this
// weight on the vertex (measured on the molar's snapped seeds: 0.6-0.75 alike, 0.5 and 0.9
// worse; docs/refinement.md).
constexpr double kInnerWeight = 0.75;

// The least-rho point of the fan among points whose weight on `vertex` is at least `inner`;
// `centreWeight` receives that point's weight on `vertex`.
SurfacePoint fanMinimum(const Mesh& mesh, const CostDensity& density, VertexId vertex, double inner,
                        double* centreWeight) {
  const auto fan = mesh.ringFaces(vertex);
  if (fan.empty()) return SurfacePoint::atVertex(mesh, vertex);
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  const Vec3 origin = mesh.point(vertex);
  // rho plus a tie-breaker far below any real difference: equal rho goes to the nearer point.
  auto score = [&](const DensityPatch& patch, const Eigen::Vector3d& b) {
    const Vec3 x = b[0] * patch.corner[0] + b[1] * patch.corner[1] + b[2] * patch.corner[2];
    return density.rho(patch, b, Vec3::Zero()) * (1.0 + 1e-9 * (x - origin).norm() / L);
  };
  constexpr int kGrid = 8;
  double best = std::numeric_limits<double>::infinity();
  int bestTriangle = -1;
  Eigen::Vector3d bestBary = Eigen::Vector3d::Zero();
  DensityPatch patch, bestPatch;
  auto centreOf = [&](int t) {
    int k = 0;
    while (mesh.triangle(t)[k] != vertex) ++k;
    return k;
  };
  for (int t : fan) {
    density.fill(t, patch);
    const int k = centreOf(t);
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; i + j <= kGrid; ++j) {
        const Eigen::Vector3d b(double(kGrid - i - j) / kGrid, double(i) / kGrid,
                                double(j) / kGrid);
        if (b[k] < inner - 1e-12) continue;
        const double s = score(patch, b);
        if (s < best || (s == best && t < bestTriangle)) {
          best = s, bestTriangle = t, bestBary = b, bestPatch = patch;
        }
      }
  }
  // Pattern search in (b1, b2), staying inside the triangle.
  for (double step = 1.0 / kGrid; step > 1e-9; step *= 0.5) {
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& d :
           {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),
            Eigen::Vector2d(0, -1), Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, 1)}) {
        const double b1 = bestBary[1] + step * d[0], b2 = bestBary[2] + step * d[1];
        if (b1 < 0.0 || b2 < 0.0 || b1 + b2 > 1.0) continue;
        const Eigen::Vector3d b(1.0 - b1 - b2, b1, b2);
        if (b[centreOf(bestTriangle)] < inner - 1e-12) continue;
        const double s = score(bestPatch, b);
        if (s < best) best = s, bestBary = b, moved = true;
      }
    }
  }
  if (centreWeight) *centreWeight = bestBary[centreOf(bestTriangle)];
  return SurfacePoint::inTriangle(mesh, bestTriangle, bestBary);
}

}  // namespace

SurfacePoint snapToDensityMinimum(const Mesh& mesh, const CostDensity& density, VertexId vertex) {
  double weight = 1.0;
  const SurfacePoint least = fanMinimum(mesh, density, vertex, 0.0, &weight);
  if (weight > 1e-9) return least;
  // The least rho lies on the fan's rim: not a minimum around the seed but rho still falling
  // beyond the fan, where the feature runs on (stronger) along itself, e.g. towards a
  // fissure's deeper part. Following it moves the seed along the feature by most of an edge,
  // off the line where the feature bends; the seed stays near its vertex instead.
  return fanMinimum(mesh, density, vertex, kInnerWeight, nullptr);
}

}  // namespace meshwire::core
