// Bridges a traced feature (core/feature: snap, wrap, smooth) to the VTP export layout of
// ALGORITHMS.md section 7, so the CLI and the GUI export features the same way.
#pragma once

#include "core/feature/feature_tracer.h"
#include "vtkfilters/feature_export.h"

namespace meshwire::vtk {

ExportFeature toExportFeature(const core::TracedFeature& feature);

// The export's param.* values for a traced request (window in model units).
ExportParameters exportParameters(const core::FieldOptions& fields,
                                  const core::FeatureRequest& request);

}  // namespace meshwire::vtk
