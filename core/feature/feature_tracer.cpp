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
    : mesh_(mesh), fields_(fields), request_(std::move(request)), surface_(surface) {}

const TriangleClosestPoint& FeatureTracer::surface() {
  if (!surface_) {
    ownSurface_ = std::make_unique<TriangleClosestPoint>(mesh_);
    surface_ = ownSurface_.get();
  }
  return *surface_;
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
    for (VertexId& v : input) {
      const VertexId snapped = snapVertex(mesh_, fields_, v, request_.snapOptions).end;
      moved = moved || snapped != v;
      v = snapped;
    }
    if (moved) out.snappedFrom = vertices;
  }
  TraceOptions options;
  options.method = request_.method;
  options.closed = request_.closed;
  if (request_.windowRadius > 0) options.window = request_.windowRadius;
  if (request_.cursorMode)
    options.cursor = input;
  else
    options.seeds = input;
  TraceResult traced = traceFeature(mesh_, fields_, options);
  if (traced.found) {
    std::vector<VertexId> snappedFrom = std::move(out.snappedFrom);
    out = tracedFeatureOf(mesh_, traced.feature);
    out.snappedFrom = std::move(snappedFrom);
  } else {
    out.trace = std::move(traced);
  }
  out.traceMs = msSince(start);
  if (!out.trace.found) return out;
  refineAndSmooth(out, input, vertices, points, request_.snap && !request_.cursorMode);
  return out;
}

TracedFeature FeatureTracer::curveOf(const FeaturePath& feature) {
  TracedFeature out = tracedFeatureOf(mesh_, feature);
  if (!out.trace.found || feature.seeds.size() < 2) return out;
  // The seeds as the CLI's trace would have been given them: with snapping on they were
  // snapped when placed, and refinement moves them on to the feature line as trace does.
  std::vector<VertexId> seeds;
  for (const Seed& seed : feature.seeds) seeds.push_back(seed.vertex);
  refineAndSmooth(out, seeds, seeds, nullptr,
                  request_.snap && feature.method != WrapMethod::Livelane);
  return out;
}

void FeatureTracer::refineAndSmooth(TracedFeature& out, const std::vector<VertexId>& input,
                                    const std::vector<VertexId>& vertices,
                                    const std::vector<SurfacePoint>* points, bool snapSeeds) {
  if (request_.refine.mode == RefineMode::Feature) {
    const auto refineStart = std::chrono::steady_clock::now();
    if (!density_)
      density_ = makeCostDensity(mesh_, fields_, request_.cost, request_.interpolation);
    // Seeds at the segment joints; a seed given as a surface point (and not moved by
    // snapping) is joined exactly.
    std::vector<std::vector<VertexId>> segments;
    for (const auto& segment : out.trace.segments)
      if (!segment.empty()) segments.push_back(segment);
    std::vector<SurfacePoint> seeds;
    for (const auto& segment : segments)
      seeds.push_back(SurfacePoint::atVertex(mesh_, segment.front()));
    if (!out.trace.closed && !segments.empty())
      seeds.push_back(SurfacePoint::atVertex(mesh_, segments.back().back()));
    if (points && seeds.size() == points->size()) {
      for (size_t i = 0; i < seeds.size(); ++i)
        if (input[i] == vertices[i]) seeds[i] = (*points)[i];
    }
    // Snapping moves each user seed on from the vertex the hill-climb reached to the least-rho
    // point of that vertex's fan: onto the feature line between the vertices.
    if (snapSeeds && seeds.size() == input.size())
      for (size_t i = 0; i < seeds.size(); ++i)
        seeds[i] = snapToDensityMinimum(mesh_, *density_, input[i]);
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
