// Snap -> trace -> smooth for one feature. The closest-point hierarchy is built lazily, only
// when a smoothing mode needs it, and reused for every later feature on the same mesh.
#include "core/feature/feature_tracer.h"

#include <chrono>

namespace meshwire::core {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

FeatureTracer::FeatureTracer(const Mesh& mesh, const FieldSet& fields, FeatureRequest request)
    : mesh_(mesh), fields_(fields), request_(std::move(request)) {}

const TriangleClosestPoint& FeatureTracer::surface() {
  if (!surface_) surface_ = std::make_unique<TriangleClosestPoint>(mesh_);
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
  if (request_.smooth.mode != SmoothMode::None) {
    const auto smoothStart = std::chrono::steady_clock::now();
    out.smoothed = smoothFeature(mesh_, surface(), out.trace.vertexPath, out.seedPositions,
                                 out.trace.closed, request_.smooth);
    out.smoothMs = msSince(smoothStart);
  }
  return out;
}

}  // namespace meshwire::core
