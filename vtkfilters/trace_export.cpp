// FeaturePath / SmoothedCurve -> ExportFeature: the one conversion to the export layout.
#include "vtkfilters/trace_export.h"

#include <algorithm>

namespace meshwire::vtk {
ExportFeature exportFeatureOf(const core::FeaturePath& path) {
  ExportFeature feature;
  feature.path = path.path();
  feature.closed = path.closed;
  feature.method = static_cast<int>(path.method);
  feature.seedPositions = path.seedPositions();
  for (size_t s = 0; s < feature.seedPositions.size() && s < path.seeds.size(); ++s)
    feature.seedKinds.push_back(path.seeds[s].kind == core::SeedKind::Automatic ? 2 : 1);
  return feature;
}

ExportCurve exportCurveOf(const core::SmoothedCurve& curve, const ExportFeature& feature) {
  ExportCurve out;
  out.points = curve.points;
  out.meshVertex = curve.meshVertex;
  out.triangle = curve.triangle;
  out.barycentric = curve.barycentric;
  std::vector<uint8_t> kindAt(feature.path.size(), 0);
  for (size_t s = 0; s < feature.seedPositions.size(); ++s)
    kindAt[static_cast<size_t>(feature.seedPositions[s])] = feature.seedKinds[s];
  out.isSeed.resize(curve.points.size(), 0);
  for (size_t i = 0; i < curve.points.size(); ++i) {
    if (!curve.isSeed[i]) continue;
    const int at = i < curve.pathIndex.size() ? curve.pathIndex[i] : -1;
    // A pinned open end that is not a seed position still counts as a user seed (core pins it).
    out.isSeed[i] = at >= 0 && at < static_cast<int>(kindAt.size()) && kindAt[at] ? kindAt[at] : 1;
  }
  return out;
}

ExportCurve exportCurveOf(const core::RefinedCurve& curve, const ExportFeature& feature) {
  ExportCurve out;
  for (const core::SurfacePoint& p : curve.points) {
    out.points.push_back(p.position);
    out.triangle.push_back(p.triangle);
    out.barycentric.push_back(p.barycentric);
  }
  out.meshVertex = curve.meshVertex;
  out.isSeed.assign(curve.points.size(), 0);
  for (size_t s = 0; s < curve.seedPositions.size(); ++s) {
    const int at = curve.seedPositions[s];
    if (at < 0 || at >= static_cast<int>(out.isSeed.size())) continue;
    out.isSeed[static_cast<size_t>(at)] = s < feature.seedKinds.size() ? feature.seedKinds[s] : 1;
  }
  return out;
}

}  // namespace meshwire::vtk
