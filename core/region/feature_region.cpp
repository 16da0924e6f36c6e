// Region of a traced feature: picks the cut's start triangle on `inside`'s side of the refined
// curve, cuts, and falls back to the edge loop (regionInside) when the cut cannot be made.
#include "core/region/feature_region.h"

#include <algorithm>
#include <limits>
#include <unordered_set>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

constexpr double kZero = 1e-12;  // as curve_cut.cpp: a smaller weight is off that corner

// Every triangle a curve point lies on: its triangle, or the fan of its vertex, or both
// triangles of its edge. The curve's straight pieces lie in triangles of their two ends.
std::unordered_set<int> touchedTriangles(const Mesh& mesh, const std::vector<SurfacePoint>& curve) {
  std::unordered_set<int> touched;
  for (const SurfacePoint& p : curve) {
    if (p.triangle < 0 || p.triangle >= mesh.triangleCount()) continue;  // cutAlongCurve throws
    touched.insert(p.triangle);
    const Triangle& t = mesh.triangle(p.triangle);
    std::vector<VertexId> support;
    for (int k = 0; k < 3; ++k)
      if (p.barycentric[k] > kZero) support.push_back(t[k]);
    if (support.size() == 3) continue;
    for (VertexId v : support)
      for (int f : mesh.ringFaces(v)) {
        const Triangle& g = mesh.triangle(f);
        if (std::all_of(support.begin(), support.end(),
                        [&](VertexId s) { return g[0] == s || g[1] == s || g[2] == s; }))
          touched.insert(f);
      }
  }
  return touched;
}

// A triangle the cut can flood from: one around `inside` untouched by the curve (so `inside`
// is on its side), else the untouched edge-loop triangle whose centroid is nearest `inside`.
int startTriangle(const Mesh& mesh, const std::unordered_set<int>& touched, VertexId inside,
                  const RegionResult& edgeRegion) {
  for (int f : mesh.ringFaces(inside))
    if (!touched.count(f)) return f;
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int f : edgeRegion.triangles) {
    if (touched.count(f)) continue;
    const Triangle& t = mesh.triangle(f);
    const Vec3 centroid = (mesh.point(t[0]) + mesh.point(t[1]) + mesh.point(t[2])) / 3.0;
    const double d = (centroid - mesh.point(inside)).squaredNorm();
    if (d < bestDistance) bestDistance = d, best = f;
  }
  return best;
}

}  // namespace

FeatureRegion featureRegion(const Mesh& mesh, const std::vector<VertexId>& closedLoop,
                            const std::vector<SurfacePoint>* refinedCurve, VertexId inside) {
  RegionResult edgeRegion = regionInside(mesh, closedLoop, inside);
  FeatureRegion region;
  if (refinedCurve) {
    const int start =
        startTriangle(mesh, touchedTriangles(mesh, *refinedCurve), inside, edgeRegion);
    if (start < 0) {
      region.fallback = "no triangle on the inside vertex's side is free of the refined curve";
    } else {
      try {
        CurveCutResult cut = cutAlongCurve(mesh, *refinedCurve, start);
        if (cut.ok() && !cut.geometry.triangles.empty()) {
          region.cut = std::move(cut);
          return region;
        }
        region.fallback = cut.ok() ? "the cut along the refined curve is empty" : cut.error;
      } catch (const InvalidArgument& e) {
        region.fallback = e.what();
      }
    }
  }
  if (!edgeRegion.ok()) {
    region.error = edgeRegion.error;
    return region;
  }
  region.triangles = std::move(edgeRegion.triangles);
  return region;
}

}  // namespace meshwire::core
