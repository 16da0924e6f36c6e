// One feature from seeds to a smoothed curve: snapping (paper 3.4.1), wrapping (3.4.2) and
// post-processing (3.4.3) in the order the CLI, the VTK feature-path filter and the GUI share.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/fields/mesh_fields.h"
#include "core/mesh/surface_point.h"
#include "core/refine/path_refiner.h"
#include "core/retrace/profile_retrace.h"
#include "core/smooth/closest_point.h"
#include "core/smooth/feature_spline.h"
#include "core/wrap/live_path.h"
#include "core/wrap/snapping.h"

namespace meshwire::core {

struct FeatureRequest {
  WrapMethod method = WrapMethod::Livewire;
  bool closed = false;
  bool snap = false;  // snap every seed (and livelane cursor vertex) first
  SnapOptions snapOptions;
  SmoothOptions smooth;
  double windowRadius = 0.0;  // livelane wd, model units (0: 8 L)
  bool cursorMode = false;    // the vertex list is livelane's cursor walk, not seeds
  // Refinement off the edge graph (ALGORITHMS.md section 8). None keeps the edge path only;
  // `cost` must be the mode the fields were computed with (it chooses rho).
  RefineOptions refine{.mode = RefineMode::None};
  CostOptions cost;
  DensityInterpolation interpolation = DensityInterpolation::Smooth;
  // The second pass on noisy scans (core/retrace): every run between two user seeds traced
  // again along the crease its profile fit finds, before refinement and smoothing.
  RetraceOptions retrace;
};

// Whether snapping puts a seed given as a surface point (a click, --seed-points) on the
// feature's sub-vertex point (snapToDensityMinimum of the vertex the hill-climb reached),
// stored as the seed's point: snapping on, refinement on, and a method whose user seeds are
// snapped (not Livelane, whose cursor is). Otherwise a seed keeps its point where snapping left
// it at the point's corner. The GUI's seeding and FeatureTracer::trace share this rule.
bool snapsSeedPoints(bool snap, WrapMethod method, RefineMode refine);

struct TracedFeature {
  TraceResult trace;
  WrapMethod method = WrapMethod::Livewire;
  std::vector<VertexId> snappedFrom;  // the vertices as given, when --snap moved them
  // Indices into trace.vertexPath of every seed, and their kinds (1 user, 2 automatic).
  std::vector<int> seedPositions;
  std::vector<uint8_t> seedKinds;
  // The refined curve (refinement on): first seed first, exactly through every seed point;
  // smoothing, when on, smooths this curve instead of the vertex path.
  std::optional<RefinedCurve> refined;
  std::optional<SmoothedCurve> smoothed;
  double traceMs = 0.0, refineMs = 0.0, smoothMs = 0.0;
};

// Holds what is built once per mesh (the closest-point hierarchy) across features.
class FeatureTracer {
 public:
  // `surface`: a closest-point hierarchy of this mesh to reuse, else one is built when
  // smoothing first needs it.
  FeatureTracer(const Mesh& mesh, const FieldSet& fields, FeatureRequest request,
                const TriangleClosestPoint* surface = nullptr);
  // `surface` is asked for the hierarchy when smoothing first needs it (the GUI session's,
  // built on first use: half a second at 603k vertices that a feature without smoothing,
  // the default, never pays).
  using SurfaceSource = std::function<const TriangleClosestPoint&()>;
  FeatureTracer(const Mesh& mesh, const FieldSet& fields, FeatureRequest request,
                SurfaceSource surface);

  // `vertices`: seeds in order, or the livelane cursor walk when request.cursorMode.
  // trace.found is false (with the reason) when no path exists; throws InvalidArgument on
  // bad ids.
  TracedFeature trace(const std::vector<VertexId>& vertices);
  // Seeds anywhere on the surface: the graph search runs between the nearest corners of their
  // triangles (the editor keeps each point with its seed, Seed::point), and refinement (when
  // on) joins the exact points. With snapping on, the paper's hill-climb moves the corner and
  // the sub-vertex snap (snapToDensityMinimum) then moves the seed onto the feature line.
  // Not for cursor mode.
  TracedFeature trace(const std::vector<SurfacePoint>& seeds);
  // An edited feature (the GUI's: seeds placed, dragged, closed, with their points) through
  // the same refine and smooth steps as trace(): the curve the CLI's trace gives for those
  // seeds and routes.
  TracedFeature curveOf(const FeaturePath& feature);
  const FeatureRequest& request() const { return request_; }

 private:
  // Refinement and smoothing of a feature (the one step trace() and curveOf() share): the
  // refined curve joins each seed's exact point (Seed::point, else its vertex); with snapping
  // on, every user seed of a scissors or livewire feature moves on to the least-rho point of
  // its vertex's fan instead (snapping, not a walk; livelane's seeds are its cursor walk).
  void refineAndSmooth(TracedFeature& out, const FeaturePath& feature);
  const TriangleClosestPoint& surface();
  TracedFeature traceWith(const std::vector<VertexId>& vertices,
                          const std::vector<SurfacePoint>* points);

  const Mesh& mesh_;
  const FieldSet& fields_;
  FeatureRequest request_;
  std::unique_ptr<TriangleClosestPoint> ownSurface_;
  SurfaceSource surfaceSource_;
  const TriangleClosestPoint* surface_ = nullptr;  // once asked for: the source's or our own
  std::unique_ptr<CostDensity> density_;
};

// A feature as the export and the smoothing read it: its trace fields, seed positions in its
// path and seed kinds (the one conversion from FeaturePath; the GUI and the CLI both use it).
TracedFeature tracedFeatureOf(const Mesh& mesh, const FeaturePath& feature);

}  // namespace meshwire::core
