// Snap -> trace -> smooth for one feature. The closest-point hierarchy is built lazily, only
// when a smoothing mode needs it, and reused for every later feature on the same mesh.
#include "core/feature/feature_tracer.h"

#include <chrono>

#include "core/mesh/errors.h"
#include "core/refine/surface_snap.h"

namespace meshwire::core {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

FeatureTracer::FeatureTracer(const Mesh& mesh, const FieldSet& fields, FeatureRequest request,
                             const TriangleClosestPoint* surface)
    : FeatureTracer(
          mesh, fields, std::move(request),
          surface ? SurfaceSource([surface]() -> const TriangleClosestPoint& { return *surface; })
                  : SurfaceSource()) {}

FeatureTracer::FeatureTracer(const Mesh& mesh, const FieldSet& fields, FeatureRequest request,
                             SurfaceSource surface)
    : mesh_(mesh),
      fields_(fields),
      request_(std::move(request)),
      surfaceSource_(std::move(surface)) {}

const TriangleClosestPoint& FeatureTracer::surface() {
  if (surface_) return *surface_;
  if (surfaceSource_) {
    surface_ = &surfaceSource_();
  } else {
    ownSurface_ = std::make_unique<TriangleClosestPoint>(mesh_);
    surface_ = ownSurface_.get();
  }
  return *surface_;
}

bool snapsSeedPoints(bool snap, WrapMethod method, RefineMode refine) {
  return snap && method != WrapMethod::Livelane && refine == RefineMode::Feature;
}

TracedFeature tracedFeatureOf(const Mesh& mesh, const FeaturePath& feature) {
  TracedFeature out;
  out.method = feature.method;
  out.trace = traceResultOf(mesh, feature);
  out.seedPositions = feature.seedPositions();
  for (size_t s = 0; s < out.seedPositions.size() && s < feature.seeds.size(); ++s)
    out.seedKinds.push_back(feature.seeds[s].kind == SeedKind::Automatic ? 2 : 1);
  return out;
}

TracedFeature FeatureTracer::trace(const std::vector<VertexId>& vertices) {
  return traceWith(vertices, nullptr);
}

TracedFeature FeatureTracer::trace(const std::vector<SurfacePoint>& seeds) {
  if (request_.cursorMode) throw InvalidArgument("surface-point seeds are not a cursor walk");
  std::vector<VertexId> vertices;
  for (const SurfacePoint& p : seeds) {
    if (p.triangle < 0 || p.triangle >= mesh_.triangleCount())
      throw InvalidArgument("a seed point's triangle is not in the mesh");
    vertices.push_back(p.nearestCorner(mesh_));
  }
  return traceWith(vertices, &seeds);
}

TracedFeature FeatureTracer::traceWith(const std::vector<VertexId>& vertices,
                                       const std::vector<SurfacePoint>* points) {
  TracedFeature out;
  out.method = request_.method;
  const auto start = std::chrono::steady_clock::now();
  std::vector<VertexId> input = vertices;
  if (request_.snap) {
    bool moved = false;
    int sign = 0;  // the feature's kind, from its first snapped seed (keepFeatureSign)
    for (size_t i = 0; i < input.size(); ++i) {
      VertexId& v = input[i];
      const VertexId snapped = snapVertex(mesh_, fields_, v, request_.snapOptions, sign).end;
      if (i == 0 && request_.snapOptions.keepFeatureSign && !request_.cursorMode)
        sign = curvatureSign(mesh_, snapped);
      moved = moved || snapped != v;
      v = snapped;
    }
    if (moved) out.snappedFrom = vertices;
  }
  TraceOptions options;
  options.method = request_.method;
  // A seed point goes with its seed where snapping left the seed at the point's corner; a
  // seed the hill-climb moved is at a vertex. With refinement, a snapped seed point is the
  // feature's point beside the vertex the climb reached instead (snapsSeedPoints), so the
  // stored seed is where the curve starts, not the click it was snapped from.
  if (points) {
    const bool toFeature = snapsSeedPoints(request_.snap, request_.method, request_.refine.mode);
    if (toFeature && !density_)
      density_ = makeCostDensity(mesh_, fields_, request_.cost, request_.interpolation);
    for (size_t i = 0; i < input.size(); ++i)
      options.points.push_back(toFeature
                                   ? std::optional(snapToDensityMinimum(mesh_, *density_, input[i]))
                               : input[i] == vertices[i] ? std::optional((*points)[i])
                                                         : std::nullopt);
  }
  options.closed = request_.closed;
  if (request_.windowRadius > 0) options.window = request_.windowRadius;
  if (request_.cursorMode)
    options.cursor = input;
  else
    options.seeds = input;
  TraceResult traced = traceFeature(mesh_, fields_, options);
  if (traced.found) {
    std::vector<VertexId> snappedFrom = std::move(out.snappedFrom);
    out = tracedFeatureOf(mesh_, retraceFeature(mesh_, traced.feature, request_.retrace));
    out.snappedFrom = std::move(snappedFrom);
  } else {
    out.trace = std::move(traced);
  }
  out.traceMs = msSince(start);
  if (!out.trace.found) return out;
  refineAndSmooth(out, out.trace.feature);
  return out;
}

TracedFeature FeatureTracer::curveOf(const FeaturePath& feature) {
  TracedFeature out = tracedFeatureOf(mesh_, feature);
  if (!out.trace.found || feature.seeds.size() < 2) return out;
  refineAndSmooth(out, feature);
  return out;
}

void FeatureTracer::refineAndSmooth(TracedFeature& out, const FeaturePath& feature) {
  if (request_.refine.mode == RefineMode::Feature) {
    const auto refineStart = std::chrono::steady_clock::now();
    if (!density_)
      density_ = makeCostDensity(mesh_, fields_, request_.cost, request_.interpolation);
    // segments[i] runs from seed i to seed i + 1 (closed: the last one back to seed 0), so
    // each seed is a segment joint; its exact point is joined there.
    std::vector<std::vector<VertexId>> segments;
    for (const auto& segment : feature.segments)
      if (!segment.empty()) segments.push_back(segment);
    const size_t joints = segments.size() + (feature.closed ? 0 : 1);
    const bool seedsAreJoints =
        segments.size() == feature.segments.size() && feature.seeds.size() == joints;
    const bool snapSeeds = request_.snap && feature.method != WrapMethod::Livelane;
    std::vector<SurfacePoint> seeds;
    for (size_t i = 0; i < joints && !segments.empty(); ++i) {
      if (!seedsAreJoints) {
        // Not a well-formed feature (never from the editor): its segment ends, at vertices.
        seeds.push_back(SurfacePoint::atVertex(
            mesh_, i < segments.size() ? segments[i].front() : segments.back().back()));
        continue;
      }
      const Seed& seed = feature.seeds[i];
      // Snapping moves each user seed on from the vertex the hill-climb reached to the
      // least-rho point of that vertex's fan: onto the feature line between the vertices. A
      // seed that holds its point already has it (snapsSeedPoints) and keeps it.
      seeds.push_back(snapSeeds && seed.kind == SeedKind::User && !seed.point
                          ? snapToDensityMinimum(mesh_, *density_, seed.vertex)
                          : seedPoint(mesh_, seed));
    }
    if (!segments.empty())
      out.refined =
          refineFeature(mesh_, *density_, segments, seeds, out.trace.closed, request_.refine);
    out.refineMs = msSince(refineStart);
  }
  if (request_.smooth.mode != SmoothMode::None) {
    const auto smoothStart = std::chrono::steady_clock::now();
    if (out.refined) {
      std::vector<SurfacePoint> curve = out.refined->points;
      std::vector<int> meshVertex = out.refined->meshVertex;
      out.smoothed = smoothCurve(mesh_, surface(), curve, meshVertex, out.refined->seedPositions,
                                 out.trace.closed, request_.smooth);
    } else {
      out.smoothed = smoothFeature(mesh_, surface(), out.trace.vertexPath, out.seedPositions,
                                   out.trace.closed, request_.smooth);
    }
    out.smoothMs = msSince(smoothStart);
  }
}

}  // namespace meshwire::core
