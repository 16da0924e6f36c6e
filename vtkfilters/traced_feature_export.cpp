// TracedFeature -> ExportFeature: raw path, seed kinds, and the smoothed samples whose pinned
// seeds take their user/automatic kind from the seed list.
#include "vtkfilters/traced_feature_export.h"

#include <map>

namespace meshwire::vtk {

ExportFeature toExportFeature(const core::TracedFeature& feature) {
  ExportFeature out;
  out.path = feature.trace.vertexPath;
  out.seedPositions = feature.seedPositions;
  out.seedKinds = feature.seedKinds;
  out.closed = feature.trace.closed;
  out.method = static_cast<int>(feature.method);
  if (feature.smoothed) {
    const core::SmoothedCurve& curve = *feature.smoothed;
    std::map<int, uint8_t> kindAtPosition;
    for (size_t i = 0; i < feature.seedPositions.size(); ++i)
      kindAtPosition[feature.seedPositions[i]] = feature.seedKinds[i];
    ExportCurve exported;
    exported.points = curve.points;
    exported.meshVertex = curve.meshVertex;
    exported.triangle = curve.triangle;
    exported.barycentric = curve.barycentric;
    exported.isSeed.resize(curve.points.size(), 0);
    for (size_t s = 0; s < curve.points.size(); ++s) {
      if (!curve.isSeed[s]) continue;
      const auto it = kindAtPosition.find(curve.pathIndex[s]);
      exported.isSeed[s] = it != kindAtPosition.end() ? it->second : 1;
    }
    out.smoothed = std::move(exported);
  }
  return out;
}

ExportParameters exportParameters(const core::FieldOptions& fields,
                                  const core::FeatureRequest& request) {
  ExportParameters parameters;
  parameters.fields = fields;
  if (request.windowRadius > 0) parameters.window = request.windowRadius;
  parameters.smooth = core::smoothModeName(request.smooth.mode);
  return parameters;
}

}  // namespace meshwire::vtk
