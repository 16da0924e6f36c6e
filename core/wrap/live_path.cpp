// Scissors, livewire and livelane over one reusable Dijkstra engine (paper 3.4.2).
#include "core/wrap/live_path.h"

#include <algorithm>
#include <limits>

#include "core/mesh/errors.h"

namespace meshwire::core {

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
    case NoPathReason::PointOffSeed:
      return "the seed point's triangle does not touch the seed vertex";
  }
  return "";
}

double LivePathOptions::windowRadius(const Mesh& mesh) const {
  return window ? *window : windowEdges * mesh.meanEdgeLength();
}

LivePath::LivePath(const Mesh& mesh, std::span<const float> weights, LivePathOptions options)
    : mesh_(mesh), weights_(weights), options_(std::move(options)), liveTree_(mesh) {
  if (static_cast<int>(weights.size()) != mesh.directedEdgeCount())
    throw InvalidArgument("live path: " + std::to_string(weights.size()) + " weights for " +
                          std::to_string(mesh.directedEdgeCount()) + " directed edges");
}

bool LivePath::fail(NoPathReason reason) {
  reason_ = reason;
  return false;
}

std::optional<SphereWindow> LivePath::laneWindow(VertexId seed) const {
  if (options_.method != WrapMethod::Livelane) return std::nullopt;
  return SphereWindow{mesh_.point(seed), options_.windowRadius(mesh_), std::nullopt};
}

void LivePath::rootLiveTree() {
  live_.clear();
  hovered_ = -1;
  lastInside_.reset();
  if (feature_.seeds.empty() || feature_.finished) return;
  const VertexId s = feature_.seeds.back().vertex;
  // Scissors grows its whole tree at the first hover (the last seed of a trace is never
  // hovered from, and its full tree would be wasted); livewire grows on demand; a livelane
  // window is small, so its whole tree is one update's work.
  liveTree_.reset(weights_, s, laneWindow(s));
  if (options_.method == WrapMethod::Livelane) liveTree_.growAll();
}

bool LivePath::pointFits(VertexId vertex, const std::optional<SurfacePoint>& point) {
  if (point && !seedPointFits(mesh_, vertex, *point)) return fail(NoPathReason::PointOffSeed);
  return true;
}

bool LivePath::start(VertexId seed, std::optional<SurfacePoint> point) {
  if (!validVertex(seed)) return fail(NoPathReason::InvalidVertex);
  if (!pointFits(seed, point)) return false;
  FeaturePath feature;
  feature.method = options_.method;
  feature.seeds.assign(1, Seed{seed, SeedKind::User, std::move(point)});
  load(std::move(feature));
  return true;
}

void LivePath::load(FeaturePath feature) {
  feature_ = std::move(feature);
  options_.method = feature_.method;
  reason_ = NoPathReason::None;
  rootLiveTree();
}

void LivePath::clear() {
  FeaturePath empty;
  empty.method = options_.method;
  load(std::move(empty));
}

void LivePath::setWindow(std::optional<double> window, double windowEdges) {
  options_.window = window;
  options_.windowEdges = windowEdges;
  rootLiveTree();
}

std::optional<LivePath::Path> LivePath::route(VertexId a, VertexId b,
                                              const std::optional<SphereWindow>& window) {
  if (mesh_.componentOf(a) != mesh_.componentOf(b)) {
    reason_ = NoPathReason::DifferentComponent;
    return std::nullopt;
  }
  if (a == b) return Path{a};
  if (window) {
    ShortestPathTree& tree = routeTree();
    tree.reset(weights_, a, window);
    if (tree.growUntilSettled(b)) return tree.pathTo(b);
    // Not reachable inside the window (a moved seed, or the closing segment): unrestricted.
  }
  if (routeBlocked_) {
    ShortestPathTree& tree = routeTree();
    tree.reset(weights_, a);
    if (tree.growUntilSettled(b)) return tree.pathTo(b);
  } else if (a == routeFromEnd_) {
    if (ShortestPathTree& tree = treeFrom(b); tree.growUntilSettled(a)) {
      Path path = tree.pathTo(a);
      std::reverse(path.begin(), path.end());
      return path;
    }
  } else if (ShortestPathTree& tree = treeFrom(a); tree.growUntilSettled(b)) {
    return tree.pathTo(b);
  }
  reason_ = NoPathReason::DifferentComponent;
  return std::nullopt;
}

ShortestPathTree& LivePath::treeFrom(VertexId a) {
  for (int k = 0; k < 2; ++k)
    if (keptTrees_[k] && keptRoots_[k] == a) {
      lastKept_ = k;
      return *keptTrees_[k];
    }
  // The slot not used last: the other one is likely the drag's fixed neighbour.
  const int k = keptTrees_[0] ? 1 - lastKept_ : 0;
  if (!keptTrees_[k]) keptTrees_[k] = std::make_unique<ShortestPathTree>(mesh_);
  keptTrees_[k]->reset(weights_, a);
  keptRoots_[k] = a;
  lastKept_ = k;
  return *keptTrees_[k];
}

ShortestPathTree& LivePath::routeTree() {
  if (!routeTree_) routeTree_ = std::make_unique<ShortestPathTree>(mesh_);
  return *routeTree_;
}

void LivePath::forgetKeptTrees() { keptRoots_[0] = keptRoots_[1] = -1; }

std::vector<VertexId> LivePath::markSegments(const std::function<bool(int)>& keep) {
  if (blocked_.empty()) blocked_.assign(static_cast<size_t>(mesh_.vertexCount()), 0);
  std::vector<VertexId> marked;
  for (int j = 0; j < static_cast<int>(feature_.segments.size()); ++j) {
    if (!keep(j)) continue;
    for (VertexId v : feature_.segments[static_cast<size_t>(j)])
      if (!blocked_[v]) {
        blocked_[v] = 1;
        marked.push_back(v);
      }
  }
  return marked;
}

void LivePath::unmark(const std::vector<VertexId>& marked) {
  for (VertexId v : marked) blocked_[v] = 0;
}

LivePath::Path LivePath::avoidMarked(Path plain, VertexId a, VertexId b,
                                     const std::optional<SphereWindow>& window) {
  if (plain.size() < 3 ||
      std::none_of(plain.begin() + 1, plain.end() - 1, [&](VertexId v) { return blocked_[v]; }))
    return plain;
  const uint8_t blockedA = blocked_[a], blockedB = blocked_[b];
  blocked_[a] = blocked_[b] = 0;
  routeTree().setBlocked(blocked_);
  routeBlocked_ = true;
  auto around = route(a, b, window);
  routeBlocked_ = false;
  routeTree().setBlocked({});
  blocked_[a] = blockedA;
  blocked_[b] = blockedB;
  reason_ = NoPathReason::None;
  return around ? std::move(*around) : std::move(plain);
}

std::optional<LivePath::Path> LivePath::routeSimple(VertexId a, VertexId b,
                                                    const std::optional<SphereWindow>& window,
                                                    const std::function<bool(int)>& keep) {
  auto plain = route(a, b, window);
  if (!plain) return plain;
  const std::vector<VertexId> marked = markSegments(keep);
  Path result = avoidMarked(std::move(*plain), a, b, window);
  unmark(marked);
  return result;
}

void LivePath::removeSpikesBefore(int index) {
  auto& seeds = feature_.seeds;
  auto& segments = feature_.segments;
  // Seed `index` joins segments index - 1 and index; a spike there is u -> a -> u.
  while (index >= 1 && index < static_cast<int>(segments.size()) &&
         seeds[static_cast<size_t>(index)].kind == SeedKind::Automatic) {
    const Path& in = segments[static_cast<size_t>(index - 1)];
    const Path& out = segments[static_cast<size_t>(index)];
    if (in.size() < 2 || out.size() < 2 || in[in.size() - 2] != out[1]) return;
    const size_t next = static_cast<size_t>(index + 1) % seeds.size();
    const VertexId from = seeds[static_cast<size_t>(index - 1)].vertex;
    const VertexId spike = seeds[static_cast<size_t>(index)].vertex;
    const VertexId to = seeds[next].vertex;
    if (from == to && next != 0) {
      // Out and straight back to the same vertex: both segments go, and the two seeds there
      // become one (the user's, if either is).
      if (seeds[next].kind == SeedKind::User) {
        Seed& kept = seeds[static_cast<size_t>(index - 1)];
        kept.kind = SeedKind::User;
        if (!kept.point) kept.point = seeds[next].point;
      }
      segments.erase(segments.begin() + index - 1, segments.begin() + index + 1);
      seeds.erase(seeds.begin() + index, seeds.begin() + index + 2);
      // The seed where the spike started may now make one with the segment before it.
      --index;
      continue;
    }
    std::optional<SphereWindow> window = laneWindow(from);
    if (window) window->alsoCentre = mesh_.point(spike);
    auto merged =
        routeSimple(from, to, window, [&](int j) { return j != index - 1 && j != index; });
    if (!merged) return;
    segments[static_cast<size_t>(index - 1)] = std::move(*merged);
    segments.erase(segments.begin() + index);
    seeds.erase(seeds.begin() + index);
    --index;  // the merged segment may make a spike at its own start seed
  }
}

void LivePath::routeAroundSeed(VertexId seed, int except) {
  auto& segments = feature_.segments;
  for (int j = 0; j < static_cast<int>(segments.size()); ++j) {
    if (j == except) continue;
    const Path& seg = segments[static_cast<size_t>(j)];
    if (seg.size() < 3 || std::find(seg.begin() + 1, seg.end() - 1, seed) == seg.end() - 1)
      continue;
    // A new seed on an earlier segment's interior: that segment goes around it if it can.
    std::vector<VertexId> marked = markSegments([&](int k) { return k != j; });
    const VertexId a = seg.front(), b = seg.back();
    Path around = avoidMarked(seg, a, b, laneWindow(a));
    unmark(marked);
    segments[static_cast<size_t>(j)] = std::move(around);
  }
}

void LivePath::commitSegment(VertexId to, SeedKind kind, std::optional<SurfacePoint> point) {
  const VertexId from = feature_.seeds.back().vertex;
  const int index = static_cast<int>(feature_.segments.size());
  feature_.segments.push_back(hovered_ == to ? live_ : liveTree_.pathTo(to));
  feature_.seeds.push_back(Seed{to, kind, std::move(point)});
  const size_t before = feature_.seeds.size();
  // A spike at the automatic seed it leaves removes that seed (the two segments become one);
  // otherwise the new segment keeps the tree path unless it runs over the feature itself.
  removeSpikesBefore(index);
  if (feature_.seeds.size() == before && index > 0) {
    const std::vector<VertexId> marked = markSegments([&](int j) { return j != index; });
    Path& added = feature_.segments.back();
    added = avoidMarked(std::move(added), from, to, laneWindow(from));
    unmark(marked);
  }
  routeAroundSeed(to, static_cast<int>(feature_.segments.size()) - 1);
  ++commits_;
  rootLiveTree();
}

std::optional<std::vector<VertexId>> LivePath::hover(VertexId cursor) {
  live_.clear();
  hovered_ = -1;
  if (feature_.seeds.empty()) return noPath(NoPathReason::NoSeed);
  if (feature_.finished) return noPath(NoPathReason::Finished);
  if (!validVertex(cursor)) return noPath(NoPathReason::InvalidVertex);
  const VertexId s = feature_.seeds.back().vertex;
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
    const VertexId s = feature_.seeds.back().vertex;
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
    commitSegment(target, SeedKind::Automatic);
  }
  return noPath(NoPathReason::OutsideLane);
}

bool LivePath::commit(std::optional<SurfacePoint> point) {
  if (!active())
    return fail(feature_.seeds.empty() ? NoPathReason::NoSeed : NoPathReason::Finished);
  if (hovered_ < 0 || live_.size() < 2) return fail(NoPathReason::NothingToCommit);
  if (!pointFits(hovered_, point)) return false;
  commitSegment(hovered_, SeedKind::User, std::move(point));
  reason_ = NoPathReason::None;
  return true;
}

bool LivePath::undoLastSeed() {
  if (feature_.seeds.empty()) return fail(NoPathReason::NoSeed);
  if (feature_.closed) {
    feature_.segments.pop_back();
    feature_.closed = false;
  } else {
    if (feature_.seeds.size() < 2) return fail(NoPathReason::TooFewSeeds);
    feature_.seeds.pop_back();
    feature_.segments.pop_back();
  }
  feature_.finished = false;
  reason_ = NoPathReason::None;
  rootLiveTree();
  return true;
}

bool LivePath::closeLoop() {
  if (feature_.seeds.empty()) return fail(NoPathReason::NoSeed);
  if (feature_.closed) return fail(NoPathReason::Finished);
  if (feature_.seeds.size() < 2) return fail(NoPathReason::TooFewSeeds);
  const VertexId last = feature_.seeds.back().vertex, first = feature_.seeds.front().vertex;
  // The closing segment avoids the feature's own vertices, so a loop does not run back along
  // itself (with two seeds it would otherwise be the first segment reversed). Where no such
  // route exists, the plain shortest path closes the loop.
  auto path = routeSimple(last, first, laneWindow(last), [](int) { return true; });
  if (!path) return false;
  feature_.segments.push_back(std::move(*path));
  feature_.closed = true;
  feature_.finished = true;
  removeSpikesBefore(static_cast<int>(feature_.segments.size()) - 1);
  live_.clear();
  hovered_ = -1;
  reason_ = NoPathReason::None;
  return true;
}

void LivePath::finish(std::optional<SurfacePoint> point) {
  if (!active()) return;
  if (hovered_ >= 0 && live_.size() >= 2) {
    commitSegment(hovered_, SeedKind::User,
                  point && seedPointFits(mesh_, hovered_, *point) ? point : std::nullopt);
  } else if (Seed& last = feature_.seeds.back();
             point && !last.point && seedPointFits(mesh_, last.vertex, *point)) {
    last.point = std::move(point);  // the cursor sits on the current seed
  }
  // The end (the cursor, or the current seed it sits on) is the user's.
  feature_.seeds.back().kind = SeedKind::User;
  feature_.finished = true;
  live_.clear();
  hovered_ = -1;
  reason_ = NoPathReason::None;
}

bool LivePath::moveSeed(int index, VertexId vertex, std::optional<SurfacePoint> point) {
  return moveSeedRouting(index, vertex, point, false);
}

bool LivePath::dragSeed(int index, VertexId vertex, std::optional<SurfacePoint> point) {
  return moveSeedRouting(index, vertex, point, true);
}

bool LivePath::moveSeedRouting(int index, VertexId vertex, const std::optional<SurfacePoint>& point,
                               bool fromFixedEnds) {
  const int n = static_cast<int>(feature_.seeds.size());
  if (index < 0 || index >= n) return fail(NoPathReason::BadIndex);
  if (!validVertex(vertex)) return fail(NoPathReason::InvalidVertex);
  if (!pointFits(vertex, point)) return false;
  const FeaturePath before = feature_;
  feature_.seeds[static_cast<size_t>(index)] = Seed{vertex, SeedKind::User, point};
  // Segment i runs from seed i to seed (i + 1) mod n; only those touching `index` change.
  auto touching = [&](int i) { return i == index || (i + 1) % n == index; };
  std::vector<int> pending;
  for (int i = 0; i < static_cast<int>(feature_.segments.size()); ++i)
    if (touching(i)) pending.push_back(i);
  for (size_t k = 0; k < pending.size(); ++k) {
    const int i = pending[k];
    // Avoid every other segment, except the touching ones not routed again yet.
    const auto notPending = [&](int j) {
      return std::find(pending.begin() + static_cast<long>(k), pending.end(), j) == pending.end();
    };
    const VertexId from = feature_.seeds[static_cast<size_t>(i)].vertex;
    const VertexId to = feature_.seeds[static_cast<size_t>((i + 1) % n)].vertex;
    std::optional<Path> path;
    if (fromFixedEnds) {
      // A drag's move shows the plain routes: the simple-path rule's blocked route is a
      // fresh search per move (routed from the moved seed), so it waits for the release.
      if (i == index) routeFromEnd_ = vertex;
      path = route(from, to, laneWindow(from));
      routeFromEnd_ = -1;
    } else {
      path = routeSimple(from, to, laneWindow(from), notPending);
    }
    if (!path) {
      const NoPathReason why = reason_;
      feature_ = before;
      return fail(why);
    }
    feature_.segments[static_cast<size_t>(i)] = std::move(*path);
  }
  reason_ = NoPathReason::None;
  if (index == n - 1 && active()) rootLiveTree();
  return true;
}

bool LivePath::deleteSeed(int index) {
  auto& seeds = feature_.seeds;
  auto& segments = feature_.segments;
  const int n = static_cast<int>(seeds.size());
  if (index < 0 || index >= n) return fail(NoPathReason::BadIndex);
  if (n == 1) {
    seeds.clear();
    segments.clear();
    feature_.closed = feature_.finished = false;
    rootLiveTree();
    reason_ = NoPathReason::None;
    return true;
  }
  if (feature_.closed && n == 2) {
    // One seed left: no loop any more.
    seeds.erase(seeds.begin() + index);
    segments.clear();
    feature_.closed = false;
    reason_ = NoPathReason::None;
    return true;
  }
  const bool lastOpen = !feature_.closed && index == n - 1;
  if (!feature_.closed && (index == 0 || index == n - 1)) {
    segments.erase(index == 0 ? segments.begin() : segments.end() - 1);
  } else {
    const int prev = (index - 1 + n) % n, next = (index + 1) % n;
    // Segments prev -> index and index -> next become one.
    const int in = prev, out = index;
    auto path = routeSimple(seeds[static_cast<size_t>(prev)].vertex,
                            seeds[static_cast<size_t>(next)].vertex,
                            laneWindow(seeds[static_cast<size_t>(prev)].vertex),
                            [&](int j) { return j != in && j != out; });
    if (!path) return false;
    if (index == 0) {
      segments.erase(segments.begin());
      segments.back() = std::move(*path);
    } else {
      segments.erase(segments.begin() + index);
      segments[static_cast<size_t>(index - 1)] = std::move(*path);
    }
  }
  seeds.erase(seeds.begin() + index);
  reason_ = NoPathReason::None;
  if (lastOpen && active()) rootLiveTree();
  return true;
}

std::optional<int> LivePath::insertSeed(VertexId onPath, std::optional<SurfacePoint> point) {
  auto& seeds = feature_.seeds;
  auto& segments = feature_.segments;
  const int n = static_cast<int>(seeds.size());
  if (point && !seedPointFits(mesh_, onPath, *point)) return noPath(NoPathReason::PointOffSeed);
  for (const Seed& s : seeds)
    if (s.vertex == onPath) return noPath(NoPathReason::NotOnPath);
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    const Path& seg = segments[static_cast<size_t>(i)];
    for (size_t k = 1; k + 1 < seg.size(); ++k) {
      if (seg[k] != onPath) continue;
      Path head(seg.begin(), seg.begin() + static_cast<long>(k) + 1);
      Path tail(seg.begin() + static_cast<long>(k), seg.end());
      segments[static_cast<size_t>(i)] = std::move(head);
      segments.insert(segments.begin() + i + 1, std::move(tail));
      // Segment i ends at seed i + 1 (the closing one at seed 0): the new seed goes there.
      seeds.insert(seeds.begin() + std::min(i + 1, n), Seed{onPath, SeedKind::User, point});
      reason_ = NoPathReason::None;
      return i + 1;
    }
  }
  return noPath(NoPathReason::NotOnPath);
}

bool LivePath::reroute() {
  if (feature_.seeds.empty()) return true;
  const FeaturePath before = feature_;
  const int count = static_cast<int>(before.segments.size());
  // In the order the segments were traced, each avoiding the ones before it: the same
  // feature as tracing it again through the same seeds.
  feature_.segments.clear();
  feature_.seeds.resize(1);
  for (int i = 0; i < count; ++i) {
    const bool closing = before.closed && i == count - 1;
    const VertexId a = feature_.seeds.back().vertex;
    const Seed next = closing ? before.seeds.front() : before.seeds[static_cast<size_t>(i) + 1];
    auto path = routeSimple(a, next.vertex, laneWindow(a), [](int) { return true; });
    if (!path) {
      const NoPathReason why = reason_;
      feature_ = before;
      rootLiveTree();
      return fail(why);
    }
    feature_.segments.push_back(std::move(*path));
    if (!closing) feature_.seeds.push_back(next);
    removeSpikesBefore(static_cast<int>(feature_.segments.size()) - 1);
  }
  rootLiveTree();
  reason_ = NoPathReason::None;
  return true;
}

bool LivePath::setWeights(std::span<const float> weights) {
  if (static_cast<int>(weights.size()) != mesh_.directedEdgeCount())
    throw InvalidArgument("live path: weights of the wrong size");
  const std::span<const float> old = weights_;
  weights_ = weights;
  forgetKeptTrees();
  if (!reroute()) {
    weights_ = old;
    forgetKeptTrees();
    rootLiveTree();
    return false;
  }
  return true;
}

void LivePath::rebindWeights(std::span<const float> weights) {
  if (static_cast<int>(weights.size()) != mesh_.directedEdgeCount())
    throw InvalidArgument("live path: weights of the wrong size");
  weights_ = weights;  // the same array may hold new values: kept trees are stale
  for (ShortestPathTree* tree :
       {&liveTree_, routeTree_.get(), keptTrees_[0].get(), keptTrees_[1].get()})
    if (tree) tree->forgetWeights();
  forgetKeptTrees();
  rootLiveTree();
}

const ShortestPathTree& LivePath::fullTree(VertexId root) {
  if (!validVertex(root)) throw InvalidArgument("live path: tree root out of range");
  ShortestPathTree& tree = routeTree();
  tree.reset(weights_, root);
  tree.growAll();
  return tree;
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
  if (!options.points.empty() && options.points.size() != ids.size())
    throw InvalidArgument("trace: " + std::to_string(options.points.size()) + " seed points for " +
                          std::to_string(ids.size()) + " seeds");
  auto pointOf = [&](size_t i) -> std::optional<SurfacePoint> {
    if (options.points.empty() || !options.points[i]) return std::nullopt;
    if (!seedPointFits(mesh, ids[i], *options.points[i]))
      throw InvalidArgument("seed point " + std::to_string(i) + ": triangle " +
                            std::to_string(options.points[i]->triangle) +
                            " does not touch vertex " + std::to_string(ids[i]));
    return options.points[i];
  };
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
  live.start(ids.front(), pointOf(0));
  for (size_t i = 1; i < ids.size(); ++i) {
    if (!live.hover(ids[i])) return failWith(live.reason());
    // Livewire/scissors: every seed is committed (a repeated seed adds nothing).
    if (!lane && live.livePath().size() >= 2) live.commit(pointOf(i));
  }
  live.finish(lane ? pointOf(ids.size() - 1) : std::nullopt);
  if (options.closed && !live.closeLoop()) return failWith(live.reason());

  return traceResultOf(mesh, live.feature());
}

TraceResult traceResultOf(const Mesh& mesh, const FeaturePath& feature) {
  TraceResult result;
  result.found = true;
  result.vertexPath = feature.path();
  for (const Seed& s : feature.seeds)
    (s.kind == SeedKind::User ? result.seeds : result.autoSeeds).push_back(s.vertex);
  result.segments = feature.segments;
  result.closed = feature.closed;
  result.length = pathLength(mesh, result.vertexPath);
  result.repeatedVertices = feature.repeatedVertices();
  result.feature = feature;
  return result;
}

}  // namespace meshwire::core
