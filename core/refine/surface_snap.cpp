// Least-density point in a vertex's fan: coarse grid, then pattern search, ties to the vertex.
#include "core/refine/surface_snap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshwire::core {

SurfacePoint snapToDensityMinimum(const Mesh& mesh, const CostDensity& density, VertexId vertex) {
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
  for (int t : fan) {
    density.fill(t, patch);
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; i + j <= kGrid; ++j) {
        const Eigen::Vector3d b(double(kGrid - i - j) / kGrid, double(i) / kGrid,
                                double(j) / kGrid);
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
        const double s = score(bestPatch, b);
        if (s < best) best = s, bestBary = b, moved = true;
      }
    }
  }
  return SurfacePoint::inTriangle(mesh, bestTriangle, bestBary);
}

}  // namespace meshwire::core
