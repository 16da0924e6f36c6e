// Re-tracing a segment along its fitted crease (see the header).
#include "core/retrace/profile_retrace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "core/fields/noise_scale.h"
#include "core/mesh/errors.h"

namespace meshwire::core {

std::string toString(RetraceMode mode) {
  switch (mode) {
    case RetraceMode::Auto:
      return "auto";
    case RetraceMode::On:
      return "on";
    case RetraceMode::Off:
      return "off";
  }
  return "auto";
}

RetraceMode parseRetraceMode(const std::string& name) {
  if (name == "auto") return RetraceMode::Auto;
  if (name == "on") return RetraceMode::On;
  if (name == "off") return RetraceMode::Off;
  throw InvalidArgument("unknown retrace mode '" + name + "' (auto, on, off)");
}

bool retraceApplies(const Mesh& mesh, RetraceMode mode) {
  if (mode != RetraceMode::Auto) return mode == RetraceMode::On;
  return mesh.triangleCount() > 0 && smoothingPasses(estimateNoise(mesh)) > 0;
}

std::vector<VertexId> retraceSegment(const Mesh& mesh, std::span<const VertexId> segment,
                                     const RetraceOptions& options,
                                     const std::unordered_set<VertexId>& avoid) {
  std::vector<VertexId> original(segment.begin(), segment.end());
  if (segment.size() < 3 || segment.front() == segment.back()) return original;
  const CreaseProfile profile = fitCreaseProfile(mesh, segment, options.fit);
  if (profile.medianKinkF < options.minKinkF) return original;

  const double L = mesh.meanEdgeLength();
  std::unordered_map<VertexId, int> local;
  local.reserve(profile.band.size());
  for (size_t b = 0; b < profile.band.size(); ++b)
    local.emplace(profile.band[b], static_cast<int>(b));
  std::vector<double> offTrack(profile.band.size());  // in L
  for (size_t b = 0; b < profile.band.size(); ++b) offTrack[b] = profile.distance[b] / L;

  // Dijkstra inside the band from the segment's first vertex to its last.
  const int source = local.at(segment.front()), target = local.at(segment.back());
  std::vector<double> distance(profile.band.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(profile.band.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[source] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > distance[u]) continue;
    if (u == target) break;
    const VertexId vu = profile.band[u];
    for (VertexId vv : mesh.neighbors(vu)) {
      const auto it = local.find(vv);
      if (it == local.end()) continue;
      const int v = it->second;
      if (v != target && avoid.count(vv)) continue;
      const double length = (mesh.point(vv) - mesh.point(vu)).norm() / L;
      const double mean = 0.5 * (offTrack[u] + offTrack[v]);
      const double step = length * (mean * mean + 0.01);
      if (d + step < distance[v]) {
        distance[v] = d + step;
        parent[v] = u;
        queue.emplace(distance[v], v);
      }
    }
  }
  if (parent[target] < 0) return original;
  std::vector<VertexId> path;
  for (int b = target; b >= 0; b = parent[b]) path.push_back(profile.band[b]);
  std::reverse(path.begin(), path.end());
  return path;
}

FeaturePath retraceFeature(const Mesh& mesh, FeaturePath feature, const RetraceOptions& options,
                           std::span<const std::vector<VertexId>> traced) {
  if (feature.method == WrapMethod::Livelane || !retraceApplies(mesh, options.mode)) return feature;
  const auto tracedBefore = [&](const std::vector<VertexId>& segment) {
    return std::any_of(traced.begin(), traced.end(), [&](const std::vector<VertexId>& t) {
      return std::search(t.begin(), t.end(), segment.begin(), segment.end()) != t.end();
    });
  };
  for (size_t i = 0; i < feature.segments.size(); ++i) {
    std::vector<VertexId>& segment = feature.segments[i];
    if (tracedBefore(segment)) continue;
    std::unordered_set<VertexId> avoid;
    for (size_t j = 0; j < feature.segments.size(); ++j)
      if (j != i) avoid.insert(feature.segments[j].begin(), feature.segments[j].end());
    segment = retraceSegment(mesh, segment, options, avoid);
  }
  return feature;
}

}  // namespace meshwire::core
