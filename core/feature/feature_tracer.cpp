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

FeatureTracer::FeatureTracer(const Mesh& mesh, const FieldSet& fields, FeatureRequest request)
    : mesh_(mesh), fields_(fields), request_(std::move(request)) {}

const TriangleClosestPoint& FeatureTracer::surface() {
  if (!surface_) surface_ = std::make_unique<TriangleClosestPoint>(mesh_);
  return *surface_;
}

std::vector<int> seedPositionsOf(const TraceResult& trace) {
  std::vector<int> positions;
  if (trace.vertexPath.empty()) return positions;
  positions.push_back(0);
  int at = 0;
  for (const auto& segment : trace.segments) {
    if (segment.empty()) continue;
    at += static_cast<int>(segment.size()) - 1;
    positions.push_back(at);
  }
  // A closed feature's last position is the first seed again.
  if (trace.closed && positions.size() > 1) positions.pop_back();
  return positions;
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
  out.trace = traceFeature(mesh_, fields_, options);
  out.traceMs = msSince(start);
  if (!out.trace.found) return out;

  out.seedPositions = seedPositionsOf(out.trace);
  // Seed kinds in path order: the automatic seeds are exactly the trace's auto_seeds.
  size_t nextAuto = 0;
  for (int position : out.seedPositions) {
    const VertexId v = out.trace.vertexPath[position];
    const bool automatic = nextAuto < out.trace.autoSeeds.size() &&
                           out.trace.autoSeeds[nextAuto] == v && position != 0 &&
                           position + 1 != static_cast<int>(out.trace.vertexPath.size());
    if (automatic) ++nextAuto;
    out.seedKinds.push_back(automatic ? 2 : 1);
  }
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
    for (const auto& segment : segments) seeds.push_back(SurfacePoint::atVertex(mesh_, segment.front()));
    if (!out.trace.closed && !segments.empty())
      seeds.push_back(SurfacePoint::atVertex(mesh_, segments.back().back()));
    if (points && seeds.size() == points->size()) {
      for (size_t i = 0; i < seeds.size(); ++i)
        if (input[i] == vertices[i]) seeds[i] = (*points)[i];
    }
    // Snapping moves each user seed on from the vertex the hill-climb reached to the least-rho
    // point of that vertex's fan: onto the feature line between the vertices.
    if (request_.snap && !request_.cursorMode && seeds.size() == input.size())
      for (size_t i = 0; i < seeds.size(); ++i)
        seeds[i] = snapToDensityMinimum(mesh_, *density_, input[i]);
    if (!segments.empty())
      out.refined = refineFeature(mesh_, *density_, segments, seeds, out.trace.closed,
                                  request_.refine);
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
  return out;
}

}  // namespace meshwire::core
