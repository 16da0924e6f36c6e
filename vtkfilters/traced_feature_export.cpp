// TracedFeature -> ExportFeature: the feature itself through exportFeatureOf (the GUI and the
// CLI both hold a core::FeaturePath), the smoothed curve through the shared bridge.
#include "vtkfilters/traced_feature_export.h"

#include "vtkfilters/trace_export.h"

namespace meshwire::vtk {

ExportFeature toExportFeature(const core::TracedFeature& feature) {
  ExportFeature out = exportFeatureOf(feature.trace.feature);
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
  parameters.retrace = core::toString(request.retrace.mode);
  return parameters;
}

}  // namespace meshwire::vtk
