// Re-tracing a segment along its fitted crease (see the header).
#include "core/retrace/profile_retrace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <unordered_map>

#include "core/fields/noise_scale.h"
#include "core/mesh/errors.h"
#include "core/retrace/mesh_edge_crease.h"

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

RetraceScope retraceScope(const Mesh& mesh, RetraceMode mode) {
  if (mode == RetraceMode::Off || mesh.triangleCount() == 0) return RetraceScope::None;
  if (mode == RetraceMode::On) return RetraceScope::EveryRun;
  return smoothingPasses(estimateNoise(mesh)) > 0 ? RetraceScope::EveryRun
                                                  : RetraceScope::RunsAcrossTriangles;
}

bool runCrossesTriangles(const Mesh& mesh, std::span<const VertexId> run,
                         const RetraceOptions& options) {
  const double L = mesh.meanEdgeLength();
  if (!(L > 0.0) || !std::isfinite(L)) return false;
  return pathLength(mesh, run) >= options.minCleanRunEdges * L &&
         bendCarryingEdgeShare(mesh, run) < options.maxCleanBendCarryingShare;
}

std::vector<VertexId> retraceSegment(const Mesh& mesh, std::span<const VertexId> segment,
                                     const RetraceOptions& options,
                                     const std::unordered_set<VertexId>& avoid) {
  std::vector<VertexId> original(segment.begin(), segment.end());
  if (segment.size() < 3 || segment.front() == segment.back()) return original;
  const CreaseProfile profile = fitCreaseProfile(mesh, segment, options.fit);
  if (profile.band.empty() || profile.medianKinkF < options.minKinkF) return original;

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

namespace {

// Splits the re-traced run `path` at the vertices nearest to the run's inner (automatic) seeds,
// in order and strictly inside; nullopt where the seeds do not fall in order on it.
std::optional<std::vector<std::vector<VertexId>>> splitAtSeeds(const Mesh& mesh,
                                                               const std::vector<VertexId>& path,
                                                               std::span<const Seed> innerSeeds) {
  std::vector<size_t> cuts;
  size_t from = 1;
  for (const Seed& seed : innerSeeds) {
    size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t i = from; i + 1 < path.size(); ++i) {
      const double d = (mesh.point(path[i]) - mesh.point(seed.vertex)).squaredNorm();
      if (d < bestDistance) bestDistance = d, best = i;
    }
    if (best == 0) return std::nullopt;
    cuts.push_back(best);
    from = best + 1;
  }
  std::vector<std::vector<VertexId>> pieces;
  size_t start = 0;
  cuts.push_back(path.size() - 1);
  for (size_t cut : cuts) {
    pieces.emplace_back(path.begin() + static_cast<std::ptrdiff_t>(start),
                        path.begin() + static_cast<std::ptrdiff_t>(cut) + 1);
    start = cut;
  }
  return pieces;
}

}  // namespace

FeaturePath retraceFeature(const Mesh& mesh, FeaturePath feature, const RetraceOptions& options,
                           std::span<const std::vector<VertexId>> traced) {
  const RetraceScope scope = retraceScope(mesh, options.mode);
  if (scope == RetraceScope::None) return feature;
  const size_t n = feature.segments.size();
  // Segment k runs from seed k to seed k + 1 (closed: the last one back to seed 0).
  if (n == 0 || feature.seeds.size() != n + (feature.closed ? 0 : 1)) return feature;
  const auto tracedBefore = [&](const std::vector<VertexId>& segment) {
    return std::any_of(traced.begin(), traced.end(), [&](const std::vector<VertexId>& t) {
      return std::search(t.begin(), t.end(), segment.begin(), segment.end()) != t.end();
    });
  };
  // A run: the segments between two user seeds (one segment for scissors and livewire; for
  // livelane the lane's automatic seeds lie inside it and are placed on the new run again).
  for (size_t first = 0; first < n;) {
    size_t last = first;
    while (last + 1 < n && feature.seeds[last + 1].kind == SeedKind::Automatic) ++last;
    const auto runBegin = feature.segments.begin() + static_cast<std::ptrdiff_t>(first);
    const auto runEnd = feature.segments.begin() + static_cast<std::ptrdiff_t>(last) + 1;
    const size_t next = last + 1;
    if (std::all_of(runBegin, runEnd, tracedBefore)) {
      first = next;
      continue;
    }
    std::vector<VertexId> run;
    for (auto it = runBegin; it != runEnd; ++it)
      run.insert(run.end(), it->begin() + (run.empty() ? 0 : 1), it->end());
    if (scope == RetraceScope::RunsAcrossTriangles && !runCrossesTriangles(mesh, run, options)) {
      first = next;
      continue;
    }
    std::unordered_set<VertexId> avoid;
    for (size_t j = 0; j < n; ++j)
      if (j < first || j > last)
        avoid.insert(feature.segments[j].begin(), feature.segments[j].end());
    const std::vector<VertexId> retraced = retraceSegment(mesh, run, options, avoid);
    if (retraced != run) {
      const std::span<const Seed> inner(feature.seeds.data() + first + 1, last - first);
      if (const auto pieces = splitAtSeeds(mesh, retraced, inner)) {
        for (size_t k = 0; k < pieces->size(); ++k) feature.segments[first + k] = (*pieces)[k];
        for (size_t k = 0; k < inner.size(); ++k)
          feature.seeds[first + 1 + k].vertex = (*pieces)[k].back();
      }
    }
    first = next;
  }
  return feature;
}

}  // namespace meshwire::core
