// TraceResult / LivePath / SmoothedCurve -> ExportFeature.
#include "vtkfilters/trace_export.h"

#include <algorithm>

namespace meshwire::vtk {
namespace {

// Joint positions of segments joined into one path with joint duplicates removed.
std::vector<int> jointPositions(const std::vector<std::vector<core::VertexId>>& segments) {
  std::vector<int> joints{0};
  for (const auto& segment : segments)
    joints.push_back(joints.back() + std::max<int>(0, static_cast<int>(segment.size()) - 1));
  return joints;
}

}  // namespace

ExportFeature exportFeatureOf(const core::TraceResult& trace, core::WrapMethod method) {
  ExportFeature feature;
  feature.path = trace.vertexPath;
  feature.closed = trace.closed;
  feature.method = static_cast<int>(method);
  std::vector<int> joints = jointPositions(trace.segments);
  if (trace.closed && joints.size() > 1) joints.pop_back();
  size_t nextAuto = 0;
  for (int at : joints) {
    if (at >= static_cast<int>(feature.path.size())) break;
    const core::VertexId v = feature.path[static_cast<size_t>(at)];
    // autoSeeds are in path order, so they are matched one after the other.
    const bool automatic = nextAuto < trace.autoSeeds.size() && trace.autoSeeds[nextAuto] == v;
    if (automatic) ++nextAuto;
    feature.seedPositions.push_back(at);
    feature.seedKinds.push_back(automatic ? 2 : 1);
  }
  return feature;
}

ExportFeature exportFeatureOf(const core::LivePath& live) {
  ExportFeature feature;
  feature.path = live.featurePath();
  feature.closed = live.closed();
  feature.method = static_cast<int>(live.method());
  const std::vector<int> joints = jointPositions(live.segments());
  const auto& seeds = live.seeds();
  for (size_t i = 0; i < seeds.size() && i < joints.size(); ++i) {
    if (joints[i] >= static_cast<int>(feature.path.size())) break;
    feature.seedPositions.push_back(joints[i]);
    feature.seedKinds.push_back(seeds[i].kind == core::SeedKind::Automatic ? 2 : 1);
  }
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
