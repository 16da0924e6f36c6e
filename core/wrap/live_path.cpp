// Scissors, livewire and livelane over one reusable Dijkstra engine (paper 3.4.2).
#include "core/wrap/live_path.h"

#include <algorithm>
#include <limits>

#include "core/mesh/errors.h"

namespace meshwire::core {

std::string toString(WrapMethod method) {
  switch (method) {
    case WrapMethod::Scissors:
      return "scissors";
    case WrapMethod::Livewire:
      return "livewire";
    case WrapMethod::Livelane:
      return "livelane";
  }
  return "livewire";
}

WrapMethod parseWrapMethod(const std::string& name) {
  if (name == "scissors") return WrapMethod::Scissors;
  if (name == "livewire") return WrapMethod::Livewire;
  if (name == "livelane") return WrapMethod::Livelane;
  throw InvalidArgument("unknown method '" + name + "' (scissors, livewire, livelane)");
}

std::string describe(NoPathReason reason) {
  switch (reason) {
    case NoPathReason::None:
      return "";
    case NoPathReason::NoSeed:
      return "no seed has been placed";
    case NoPathReason::Finished:
      return "the feature is finished";
    case NoPathReason::InvalidVertex:
      return "vertex id out of range";
    case NoPathReason::DifferentComponent:
      return "no path: the vertices lie in different connected components";
    case NoPathReason::OutsideLane:
      return "no path: the cursor cannot be reached through the livelane window";
    case NoPathReason::NothingToCommit:
      return "no live path to commit";
    case NoPathReason::TooFewSeeds:
      return "closing a loop needs at least two seeds";
    case NoPathReason::NotOnPath:
      return "the vertex is not inside a committed segment";
    case NoPathReason::BadIndex:
      return "seed index out of range";
  }
  return "";
}

double LivePathOptions::windowRadius(const Mesh& mesh) const {
  return window ? *window : windowEdges * mesh.meanEdgeLength();
}

double pathLength(const Mesh& mesh, std::span<const VertexId> path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
    length += (mesh.point(path[i]) - mesh.point(path[i - 1])).norm();
  return length;
}

LivePath::LivePath(const Mesh& mesh, std::span<const float> weights, LivePathOptions options)
    : mesh_(mesh),
      weights_(weights),
      options_(std::move(options)),
      liveTree_(mesh),
      routeTree_(mesh) {
  if (static_cast<int>(weights.size()) != mesh.directedEdgeCount())
    throw InvalidArgument("live path: " + std::to_string(weights.size()) + " weights for " +
                          std::to_string(mesh.directedEdgeCount()) + " directed edges");
}

bool LivePath::fail(NoPathReason reason) {
  reason_ = reason;
  return false;
}

void LivePath::rootLiveTree() {
  live_.clear();
  hovered_ = -1;
  lastInside_.reset();
  if (seeds_.empty()) return;
  const VertexId s = seeds_.back().vertex;
  switch (options_.method) {
    case WrapMethod::Scissors:
      // Grown whole at the first hover: the last seed of a trace is never hovered from, and
      // its tree (a full shortest-path tree) would be wasted.
      liveTree_.reset(weights_, s);
      break;
    case WrapMethod::Livewire:
      liveTree_.reset(weights_, s);  // grown on demand by hover()
      break;
    case WrapMethod::Livelane:
      liveTree_.reset(weights_, s, SphereWindow{mesh_.point(s), options_.windowRadius(mesh_)});
      liveTree_.growAll();  // the window is small: its whole tree is one update's work
      break;
  }
}

bool LivePath::start(VertexId seed) {
  if (!validVertex(seed)) return fail(NoPathReason::InvalidVertex);
  seeds_.assign(1, Seed{seed, SeedKind::User});
  segments_.clear();
  closed_ = false;
  finished_ = false;
  reason_ = NoPathReason::None;
  rootLiveTree();
  return true;
}

std::optional<std::vector<VertexId>> LivePath::route(VertexId a, VertexId b) {
  if (mesh_.componentOf(a) != mesh_.componentOf(b)) {
    reason_ = NoPathReason::DifferentComponent;
    return std::nullopt;
  }
  if (a == b) return std::vector<VertexId>{a};
  // Edits are rare: a fresh tree per route keeps them independent of the live tree's state.
  if (options_.method == WrapMethod::Livelane) {
    routeTree_.reset(weights_, a, SphereWindow{mesh_.point(a), options_.windowRadius(mesh_)});
    if (routeTree_.growUntilSettled(b)) return routeTree_.pathTo(b);
    // Not reachable inside a's window (a moved seed, or the closing segment): unrestricted.
  }
  routeTree_.reset(weights_, a);
  if (routeTree_.growUntilSettled(b)) return routeTree_.pathTo(b);
  reason_ = NoPathReason::DifferentComponent;
  return std::nullopt;
}

std::optional<std::vector<VertexId>> LivePath::hover(VertexId cursor) {
  live_.clear();
  hovered_ = -1;
  if (seeds_.empty()) return noPath(NoPathReason::NoSeed);
  if (finished_) return noPath(NoPathReason::Finished);
  if (!validVertex(cursor)) return noPath(NoPathReason::InvalidVertex);
  const VertexId s = seeds_.back().vertex;
  if (mesh_.componentOf(s) != mesh_.componentOf(cursor))
    return noPath(NoPathReason::DifferentComponent);
  if (options_.method == WrapMethod::Livelane) return hoverLane(cursor);
  if (options_.method == WrapMethod::Scissors && !liveTree_.exhausted()) liveTree_.growAll();
  if (!liveTree_.growUntilSettled(cursor)) return noPath(NoPathReason::DifferentComponent);
  live_ = liveTree_.pathTo(cursor);
  hovered_ = cursor;
  reason_ = NoPathReason::None;
  return live_;
}

std::optional<std::vector<VertexId>> LivePath::hoverLane(VertexId cursor) {
  const Vec3& c = mesh_.point(cursor);
  // Each round either commits the last inside cursor (at most once after a new seed) or
  // moves the seed strictly nearer to the cursor, so the loop ends; the bound guards bugs.
  for (int round = 0; round <= 2 * mesh_.vertexCount() + 2; ++round) {
    const VertexId s = seeds_.back().vertex;
    if (liveTree_.isSettled(cursor)) {
      live_ = liveTree_.pathTo(cursor);
      hovered_ = cursor;
      if (cursor != s) lastInside_ = cursor;
      reason_ = NoPathReason::None;
      return live_;
    }
    VertexId target = -1;
    if (lastInside_ && *lastInside_ != s) {
      target = *lastInside_;
    } else {
      // The reached window vertex nearest to the cursor, lowest id on ties. It must be
      // strictly nearer than the seed, or the lane cannot make progress.
      double best = std::numeric_limits<double>::infinity();
      for (VertexId v : liveTree_.settledVertices()) {
        if (v == s) continue;
        const double d = (mesh_.point(v) - c).squaredNorm();
        if (d < best || (d == best && v < target)) {
          best = d;
          target = v;
        }
      }
      if (target >= 0 && best >= (mesh_.point(s) - c).squaredNorm()) target = -1;
      if (target < 0) return noPath(NoPathReason::OutsideLane);
    }
    segments_.push_back(liveTree_.pathTo(target));
    seeds_.push_back(Seed{target, SeedKind::Automatic});
    rootLiveTree();
  }
  return noPath(NoPathReason::OutsideLane);
}

void LivePath::commitLive(SeedKind kind) {
  segments_.push_back(live_);
  seeds_.push_back(Seed{hovered_, kind});
  rootLiveTree();
}

bool LivePath::commit() {
  if (!active()) return fail(seeds_.empty() ? NoPathReason::NoSeed : NoPathReason::Finished);
  if (hovered_ < 0 || live_.size() < 2) return fail(NoPathReason::NothingToCommit);
  commitLive(SeedKind::User);
  reason_ = NoPathReason::None;
  return true;
}

bool LivePath::undoLastSeed() {
  if (seeds_.empty()) return fail(NoPathReason::NoSeed);
  if (closed_) {
    segments_.pop_back();
    closed_ = false;
  } else {
    if (seeds_.size() < 2) return fail(NoPathReason::TooFewSeeds);
    seeds_.pop_back();
    segments_.pop_back();
  }
  finished_ = false;
  reason_ = NoPathReason::None;
  rootLiveTree();
  return true;
}

bool LivePath::closeLoop() {
  if (seeds_.empty()) return fail(NoPathReason::NoSeed);
  if (closed_) return fail(NoPathReason::Finished);
  if (seeds_.size() < 2) return fail(NoPathReason::TooFewSeeds);
  // The closing segment avoids the feature's own vertices, so a loop does not run back along
  // itself (with two seeds it would otherwise be the first segment reversed). Where no such
  // route exists, the plain shortest path closes the loop.
  std::vector<uint8_t> blocked(mesh_.vertexCount(), 0);
  for (const auto& segment : segments_)
    for (VertexId v : segment) blocked[v] = 1;
  blocked[seeds_.back().vertex] = blocked[seeds_.front().vertex] = 0;
  routeTree_.setBlocked(blocked);
  auto path = route(seeds_.back().vertex, seeds_.front().vertex);
  routeTree_.setBlocked({});
  if (!path) path = route(seeds_.back().vertex, seeds_.front().vertex);
  if (!path) return false;
  segments_.push_back(std::move(*path));
  closed_ = true;
  finished_ = true;
  live_.clear();
  hovered_ = -1;
  reason_ = NoPathReason::None;
  return true;
}

void LivePath::finish() {
  if (!active()) return;
  if (hovered_ >= 0 && live_.size() >= 2) {
    commitLive(SeedKind::User);
  } else if (hovered_ >= 0 && hovered_ == seeds_.back().vertex) {
    // The end cursor sits on the current seed (e.g. an automatic one): it ends the feature.
    seeds_.back().kind = SeedKind::User;
  }
  finished_ = true;
  live_.clear();
  hovered_ = -1;
  reason_ = NoPathReason::None;
}

bool LivePath::moveSeed(int index, VertexId vertex) {
  const int n = static_cast<int>(seeds_.size());
  if (index < 0 || index >= n) return fail(NoPathReason::BadIndex);
  if (!validVertex(vertex)) return fail(NoPathReason::InvalidVertex);
  std::vector<Seed> seeds = seeds_;
  seeds[index] = Seed{vertex, SeedKind::User};
  // Segment i runs from seed i to seed (i + 1) mod n; only those touching `index` change.
  std::vector<std::pair<int, std::vector<VertexId>>> rerouted;
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    const int a = i, b = (i + 1) % n;
    if (a != index && b != index) continue;
    auto path = route(seeds[a].vertex, seeds[b].vertex);
    if (!path) return false;
    rerouted.emplace_back(i, std::move(*path));
  }
  seeds_ = std::move(seeds);
  for (auto& [i, path] : rerouted) segments_[i] = std::move(path);
  reason_ = NoPathReason::None;
  if (index == n - 1 && active()) rootLiveTree();
  return true;
}

bool LivePath::deleteSeed(int index) {
  const int n = static_cast<int>(seeds_.size());
  if (index < 0 || index >= n) return fail(NoPathReason::BadIndex);
  if (n == 1) {
    seeds_.clear();
    segments_.clear();
    closed_ = finished_ = false;
    rootLiveTree();
    reason_ = NoPathReason::None;
    return true;
  }
  if (closed_ && n == 2) {
    // One seed left: no loop any more.
    seeds_.erase(seeds_.begin() + index);
    segments_.clear();
    closed_ = false;
    reason_ = NoPathReason::None;
    return true;
  }
  const bool lastOpen = !closed_ && index == n - 1;
  if (!closed_ && (index == 0 || index == n - 1)) {
    segments_.erase(index == 0 ? segments_.begin() : segments_.end() - 1);
  } else {
    const int prev = (index - 1 + n) % n, next = (index + 1) % n;
    auto path = route(seeds_[prev].vertex, seeds_[next].vertex);
    if (!path) return false;
    // Segments prev -> index and index -> next become one.
    if (index == 0) {
      segments_.erase(segments_.begin());
      segments_.back() = std::move(*path);
    } else {
      segments_.erase(segments_.begin() + index);
      segments_[index - 1] = std::move(*path);
    }
  }
  seeds_.erase(seeds_.begin() + index);
  reason_ = NoPathReason::None;
  if (lastOpen && active()) rootLiveTree();
  return true;
}

std::optional<int> LivePath::insertSeed(VertexId onPath) {
  const int n = static_cast<int>(seeds_.size());
  for (const Seed& s : seeds_)
    if (s.vertex == onPath) return noPath(NoPathReason::NotOnPath);
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    const std::vector<VertexId>& seg = segments_[i];
    for (size_t k = 1; k + 1 < seg.size(); ++k) {
      if (seg[k] != onPath) continue;
      std::vector<VertexId> head(seg.begin(), seg.begin() + k + 1);
      std::vector<VertexId> tail(seg.begin() + k, seg.end());
      segments_[i] = std::move(head);
      segments_.insert(segments_.begin() + i + 1, std::move(tail));
      // Segment i ends at seed i + 1 (the closing one at seed 0): the new seed goes there.
      seeds_.insert(seeds_.begin() + std::min(i + 1, n), Seed{onPath, SeedKind::User});
      reason_ = NoPathReason::None;
      return i + 1;
    }
  }
  return noPath(NoPathReason::NotOnPath);
}

bool LivePath::setWeights(std::span<const float> weights) {
  if (static_cast<int>(weights.size()) != mesh_.directedEdgeCount())
    throw InvalidArgument("live path: weights of the wrong size");
  const std::span<const float> old = weights_;
  weights_ = weights;
  if (seeds_.empty()) return true;
  const int n = static_cast<int>(seeds_.size());
  std::vector<std::vector<VertexId>> segments;
  for (int i = 0; i < static_cast<int>(segments_.size()); ++i) {
    auto path = route(seeds_[i].vertex, seeds_[(i + 1) % n].vertex);
    if (!path) {
      weights_ = old;
      rootLiveTree();
      return false;
    }
    segments.push_back(std::move(*path));
  }
  segments_ = std::move(segments);
  rootLiveTree();
  reason_ = NoPathReason::None;
  return true;
}

std::vector<VertexId> LivePath::featurePath() const {
  std::vector<VertexId> path;
  if (seeds_.empty()) return path;
  path.push_back(seeds_.front().vertex);
  for (const auto& seg : segments_)
    for (VertexId v : seg)
      if (path.back() != v) path.push_back(v);
  return path;
}

TraceResult traceFeature(const Mesh& mesh, const FieldSet& fields, const TraceOptions& options) {
  return traceFeature(mesh, std::span<const float>(fields.weight), options);
}

TraceResult traceFeature(const Mesh& mesh, std::span<const float> weights,
                         const TraceOptions& options) {
  const bool lane = options.method == WrapMethod::Livelane;
  const std::vector<VertexId>& ids =
      lane && !options.cursor.empty() ? options.cursor : options.seeds;
  if (ids.size() < 2)
    throw InvalidArgument(std::string("trace needs at least two ") +
                          (lane ? "cursor vertices" : "seeds"));
  for (VertexId v : ids)
    if (v < 0 || v >= mesh.vertexCount())
      throw InvalidArgument("vertex id " + std::to_string(v) + " out of range [0, " +
                            std::to_string(mesh.vertexCount()) + ")");
  LivePathOptions lpOptions;
  lpOptions.method = options.method;
  lpOptions.window = options.window;
  lpOptions.windowEdges = options.windowEdges;
  LivePath live(mesh, weights, lpOptions);

  TraceResult result;
  auto failWith = [&](NoPathReason reason) {
    result.found = false;
    result.reason = reason;
    result.noPathReason = describe(reason);
    return result;
  };
  live.start(ids.front());
  for (size_t i = 1; i < ids.size(); ++i) {
    if (!live.hover(ids[i])) return failWith(live.reason());
    // Livewire/scissors: every seed is committed (a repeated seed adds nothing).
    if (!lane && live.livePath().size() >= 2) live.commit();
  }
  live.finish();
  if (options.closed && !live.closeLoop()) return failWith(live.reason());

  result.found = true;
  result.vertexPath = live.featurePath();
  for (const Seed& s : live.seeds())
    (s.kind == SeedKind::User ? result.seeds : result.autoSeeds).push_back(s.vertex);
  result.segments = live.segments();
  result.closed = live.closed();
  result.length = pathLength(mesh, result.vertexPath);
  return result;
}

}  // namespace meshwire::core
