// TracedFeature -> ExportFeature: the feature's own seed positions and kinds (the GUI fills
// them from its document, the CLI from the trace), the curve through the shared bridge.
#include "vtkfilters/traced_feature_export.h"

#include "vtkfilters/trace_export.h"

namespace meshwire::vtk {

ExportFeature toExportFeature(const core::TracedFeature& feature) {
  ExportFeature out;
  out.path = feature.trace.vertexPath;
  out.seedPositions = feature.seedPositions;
  out.seedKinds = feature.seedKinds;
  out.closed = feature.trace.closed;
  out.method = static_cast<int>(feature.method);
  if (feature.smoothed) out.smoothed = exportCurveOf(*feature.smoothed, out);
  if (feature.refined) out.refined = exportCurveOf(*feature.refined, out);
  return out;
}

ExportParameters exportParameters(const core::FieldOptions& fields,
                                  const core::FeatureRequest& request) {
  ExportParameters parameters;
  parameters.fields = fields;
  if (request.windowRadius > 0) parameters.window = request.windowRadius;
  parameters.smooth = core::smoothModeName(request.smooth.mode);
  parameters.refine = core::toString(request.refine.mode);
  return parameters;
}

}  // namespace meshwire::vtk
