// Bridges core's tracing and smoothing results (paper 3.4.2-3.4.3) to the export layout of
// ALGORITHMS.md section 7, so the CLI, the GUI and the feature-path filter fill it one way.
#pragma once

#include "core/refine/path_refiner.h"
#include "core/smooth/feature_spline.h"
#include "core/wrap/feature_path.h"
#include "vtkfilters/feature_export.h"

namespace meshwire::vtk {

// Seeds at the segment joints (first seed first) with their kinds, user (1) or automatic (2).
// A closed path's final vertex (the first seed again) is not listed twice.
ExportFeature exportFeatureOf(const core::FeaturePath& feature);

// Samples of a smoothed curve; IsSeed is the seed kind of a pinned sample's path vertex
// (user 1 / automatic 2 from `feature`), 0 for projected samples.
ExportCurve exportCurveOf(const core::SmoothedCurve& curve, const ExportFeature& feature);
// Points of a refined curve; IsSeed from the curve's seed positions, in the order (and with the
// kinds) of feature.seedKinds.
ExportCurve exportCurveOf(const core::RefinedCurve& curve, const ExportFeature& feature);

}  // namespace meshwire::vtk
