// The interactive wrapping engine of paper 3.4.2 (scissors, livewire, livelane) with the exact
// readings of ALGORITHMS.md section 5, and traceFeature() for the headless CLI.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"
#include "core/wrap/feature_path.h"
#include "core/wrap/shortest_path_tree.h"

namespace meshwire::core {

// Why a hover or an edit produced no path.
enum class NoPathReason {
  None,
  NoSeed,              // start() not called (or every seed undone)
  Finished,            // closeLoop() or finish() ended the live tracing
  InvalidVertex,       // id out of range
  DifferentComponent,  // seed and target are not connected
  OutsideLane,         // livelane could not bring the cursor into a window (see hover)
  NothingToCommit,     // commit without a live path, or a live path of one vertex
  TooFewSeeds,         // closeLoop with a single seed
  NotOnPath,           // insertSeed on a vertex of no segment, or on a seed
  BadIndex,            // seed index out of range
  PointOffSeed,        // a seed point whose triangle does not have the seed vertex as a corner
};
std::string describe(NoPathReason reason);

struct LivePathOptions {
  WrapMethod method = WrapMethod::Livewire;
  // Livelane window radius wd: absolute if set, else windowEdges * mean edge length.
  std::optional<double> window;
  double windowEdges = 8.0;
  double windowRadius(const Mesh& mesh) const;
};

// The one feature editor (the GUI, the CLI and the filters all edit through it). Stateful: the
// GUI calls hover() on every mouse move. It holds one feature (FeaturePath) at a time: the one
// being traced, or a committed one load()ed for an edit. Its two shortest-path trees are
// allocated once per mesh and reused by every hover and edit. Every segment is the tree path of
// its start seed (ties by lowest id), so scissors and livewire give identical features.
// Simple paths (ALGORITHMS.md section 5): a segment that would revisit a vertex of another
// segment is routed again with those vertices blocked, and a livelane automatic seed where the
// path arrives and leaves along the same vertex (a spike) is removed, its two segments routed
// again as one inside the union of their windows; user seeds never move. Where no route avoids
// a repeat, the plain route stays and feature().repeatedVertices() reports it.
// Failures leave the state unchanged and set reason() (except that livelane's automatic seeds
// placed before a failing hover stay).
class LivePath {
 public:
  // `weights` (per directed edge, CSR order, >= 0) must outlive the LivePath; after changing
  // their values call setWeights() or rebindWeights() (the live tree grows from them).
  LivePath(const Mesh& mesh, std::span<const float> weights, LivePathOptions options = {});

  // Every call that places a user seed (start, commit, finish, moveSeed, dragSeed, insertSeed)
  // takes its exact surface point too, optionally (Seed::point): a triangle with the seed
  // vertex as a corner (seedPointFits), else the call fails with PointOffSeed. Routing uses
  // the vertex only; the point is kept with the seed through every later edit.
  // Clears everything and puts the first (user) seed. Returns false on a bad id.
  bool start(VertexId seed, std::optional<SurfacePoint> point = std::nullopt);
  // Makes `feature` the edited one (its method becomes the editor's). An unfinished feature
  // resumes live tracing from its last seed. Costs a copy, not a tree: the trees are reused.
  void load(FeaturePath feature);
  // No feature at all (hover() then fails with NoSeed).
  void clear();
  // Another livelane window (the loaded feature keeps its method); the live tree is rooted
  // again, committed segments stay.
  void setWindow(std::optional<double> window, double windowEdges);
  // The live path from the current (last) seed to `cursor`, seed first; nullopt with reason()
  // if there is none. Livelane may commit automatic seeds first (ALGORITHMS.md section 5):
  // when the cursor is outside the window (or not reachable inside it) the live path to the
  // last inside cursor is committed and that vertex becomes an automatic seed; with no inside
  // cursor since the seed, the reached window vertex nearest to the cursor (Euclidean, lowest
  // id on ties) is used; repeated until the cursor is inside. If that nearest vertex is no
  // nearer to the cursor than the seed, no progress is possible: nullopt, OutsideLane.
  std::optional<std::vector<VertexId>> hover(VertexId cursor);
  // Fixes the live path as a segment; the hovered vertex becomes the next user seed. The
  // committed segment avoids the feature's own vertices where it can (see above), so it may
  // differ from the live path where that touched the feature.
  bool commit(std::optional<SurfacePoint> point = std::nullopt);
  // Removes the last seed and the segment leading to it (reopens a closed loop first). The
  // previous seed becomes current and live tracing resumes. False when only the first is left.
  bool undoLastSeed();
  // Adds the path last seed -> first seed (livelane: the window of the last seed if the first
  // is reached inside it, else unrestricted), off the feature's own vertices where possible,
  // and ends live tracing. Needs two seeds.
  bool closeLoop();
  // Ends live tracing, committing the live path first if there is one (Enter in the GUI);
  // the end vertex is a user seed (an automatic seed there becomes one). `point` is the end's
  // exact point: the committed seed's, or the current seed's when it has none and it fits.
  void finish(std::optional<SurfacePoint> point = std::nullopt);
  // Edits: only the one or two segments touching the seed are re-routed (and the closing one).
  // Nothing changes if a re-route fails (e.g. different component).
  bool moveSeed(int index, VertexId vertex, std::optional<SurfacePoint> point = std::nullopt);
  // moveSeed for every mouse move of a drag: the segment leaving the moved seed is routed
  // from its fixed far end and reversed (the weights are symmetric), so both segments grow
  // the two fixed neighbours' kept trees instead of a fresh tree per move, and the routes are
  // the plain shortest ones (no simple-path re-route: that is a fresh search). Where shortest
  // paths tie, or the two segments meet before the seed, the result differs from moveSeed's:
  // the drag's release calls moveSeed.
  bool dragSeed(int index, VertexId vertex, std::optional<SurfacePoint> point = std::nullopt);
  bool deleteSeed(int index);
  // Makes an interior vertex of a segment a user seed, splitting that segment in two without
  // re-routing (a suffix of a shortest path is a shortest path). Returns the new seed index.
  std::optional<int> insertSeed(VertexId onPath, std::optional<SurfacePoint> point = std::nullopt);
  // Routes every segment again between the same seeds on the current weights (Re-route);
  // false (feature unchanged) when a segment has no path.
  bool reroute();
  // New weights (another --cost) and reroute(); on failure the old weights stay.
  bool setWeights(std::span<const float> weights);
  // New weights without re-routing the committed segments (the GUI keeps them until asked):
  // only the live tree is rooted again.
  void rebindWeights(std::span<const float> weights);
  // The whole shortest-path tree from `root` on the current weights, for display (paper
  // Fig. 4a); valid until the next edit.
  const ShortestPathTree& fullTree(VertexId root);

  const FeaturePath& feature() const { return feature_; }
  const std::vector<Seed>& seeds() const { return feature_.seeds; }
  const std::vector<std::vector<VertexId>>& segments() const { return feature_.segments; }
  // The live (uncommitted) path of the last successful hover; empty if none.
  const std::vector<VertexId>& livePath() const { return live_; }
  // The committed feature: segments joined, first seed first, joint duplicates removed. A
  // closed feature ends with its first seed again (so its length includes the closure).
  std::vector<VertexId> featurePath() const { return feature_.path(); }
  bool closed() const { return feature_.closed; }
  bool active() const { return !feature_.seeds.empty() && !feature_.finished; }
  // Bumped by every segment committed (hover() commits livelane's automatic seeds), so a
  // caller sees at once whether a hover changed the feature.
  uint64_t commitCount() const { return commits_; }
  NoPathReason reason() const { return reason_; }
  std::string reasonText() const { return describe(reason_); }
  const LivePathOptions& options() const { return options_; }
  WrapMethod method() const { return options_.method; }

 private:
  using Path = std::vector<VertexId>;
  // Roots the live tree at the current seed (full tree for scissors, window for livelane).
  void rootLiveTree();
  // The livelane window of a seed vertex (nullopt for the other methods).
  std::optional<SphereWindow> laneWindow(VertexId seed) const;
  // A routing tree rooted at `a` on the current weights, from two kept trees: a seed drag
  // re-routes from the same fixed neighbour seed on every move, and a kept tree only grows
  // further (its settled prefix is final), so that segment costs a path walk. The second tree
  // is allocated at first need (one-shot traces rarely route twice).
  ShortestPathTree& treeFrom(VertexId a);
  ShortestPathTree& routeTree();
  bool moveSeedRouting(int index, VertexId vertex, const std::optional<SurfacePoint>& point,
                       bool fromFixedEnds);
  // False (reason PointOffSeed) when `point` is set and does not fit `vertex`.
  bool pointFits(VertexId vertex, const std::optional<SurfacePoint>& point);
  void forgetKeptTrees();
  // Path a -> b with the tree of a: inside `window` if b is reached there, else unrestricted.
  std::optional<Path> route(VertexId a, VertexId b, const std::optional<SphereWindow>& window);
  // Marks the vertices of every segment j with keep(j) in blocked_; returns them to unmark.
  std::vector<VertexId> markSegments(const std::function<bool(int)>& keep);
  void unmark(const std::vector<VertexId>& marked);
  // `plain` if no interior vertex of it is marked, else the route a -> b around the marked
  // vertices (a and b stay open), or `plain` where there is none.
  Path avoidMarked(Path plain, VertexId a, VertexId b, const std::optional<SphereWindow>& window);
  // route(), then, if the path revisits a vertex of a segment j with keep(j), again with
  // those vertices blocked (a and b stay open); the plain route where no other exists.
  std::optional<Path> routeSimple(VertexId a, VertexId b, const std::optional<SphereWindow>& window,
                                  const std::function<bool(int)>& keep);
  // After segment `index` (from seed `index`) was routed: removes the spikes at automatic
  // seeds it made, merging segments (a failed merge leaves the spike).
  void removeSpikesBefore(int index);
  // Earlier segments (all but `except`) whose interior holds the new seed `seed` are routed
  // again around the rest of the feature, where they can.
  void routeAroundSeed(VertexId seed, int except);
  // Appends the live tree's path to `to` (off the feature's own vertices where possible) as a
  // segment ending in a seed of `kind`, then removes a spike it made.
  void commitSegment(VertexId to, SeedKind kind, std::optional<SurfacePoint> point = std::nullopt);
  std::optional<Path> hoverLane(VertexId cursor);
  bool fail(NoPathReason reason);
  std::nullopt_t noPath(NoPathReason reason) {
    reason_ = reason;
    return std::nullopt;
  }
  bool validVertex(VertexId v) const { return v >= 0 && v < mesh_.vertexCount(); }

  const Mesh& mesh_;
  std::span<const float> weights_;
  LivePathOptions options_;
  ShortestPathTree liveTree_;
  // Windowed and blocked routes, and fullTree(): allocated at first need (routeTree()), as a
  // first hover or a two-seed trace never routes so (12 bytes a vertex, 29 MB on a scan).
  std::unique_ptr<ShortestPathTree> routeTree_;
  std::unique_ptr<ShortestPathTree> keptTrees_[2];
  VertexId keptRoots_[2] = {-1, -1};
  int lastKept_ = 0;
  VertexId routeFromEnd_ = -1;  // route(a, b) with a == this: grow the tree from b (dragSeed)
  bool routeBlocked_ = false;   // avoidMarked's route: routeTree_ carries the blocked marks
  FeaturePath feature_;
  std::vector<uint8_t> blocked_;  // routeSimple's marks, 1 byte a vertex, allocated at first use
  std::vector<VertexId> live_;
  VertexId hovered_ = -1;
  std::optional<VertexId> lastInside_;  // livelane: last inside cursor since the seed
  uint64_t commits_ = 0;
  NoPathReason reason_ = NoPathReason::None;
};

// One-shot tracing for the CLI (`meshwire-cli trace`).
struct TraceOptions {
  WrapMethod method = WrapMethod::Livewire;
  // Scissors/livewire: the seeds in order (at least two). Livelane: `cursor` (the first id is
  // the first seed, the last ends the feature); if `cursor` is empty, `seeds` is used.
  std::vector<VertexId> seeds;
  std::vector<VertexId> cursor;
  // The exact surface points of the ids above (empty, or one per id, nullopt for a vertex
  // seed): each one goes with the user seed placed at its id (livelane: the first and the
  // last cursor only). A repeated seed, which adds nothing, drops its point.
  std::vector<std::optional<SurfacePoint>> points;
  bool closed = false;
  std::optional<double> window;  // livelane wd, absolute
  double windowEdges = 8.0;      // livelane wd in L when `window` is unset
};

struct TraceResult {
  bool found = false;
  std::vector<VertexId> vertexPath;  // first seed first (closed: ends with it again)
  std::vector<VertexId> seeds;       // user seeds (livelane: first and last cursor)
  std::vector<VertexId> autoSeeds;   // livelane's automatic seeds, in order
  std::vector<std::vector<VertexId>> segments;
  bool closed = false;
  double length = 0.0;  // model units, of vertexPath
  // Vertices the path visits twice where no simple route existed (ascending; empty normally).
  std::vector<VertexId> repeatedVertices;
  FeaturePath feature;  // the editor's feature, the one value every layer converts from
  NoPathReason reason = NoPathReason::None;
  std::string noPathReason;  // empty when found
};

// Traces with fields.weight. Throws InvalidArgument on ids out of range, too few seeds or a
// weight array of the wrong size; an unreachable seed is a result with found = false.
TraceResult traceFeature(const Mesh& mesh, const FieldSet& fields, const TraceOptions& options);
// The same on any weight array (tests, length-only anchors).
TraceResult traceFeature(const Mesh& mesh, std::span<const float> weights,
                         const TraceOptions& options);
// The result fields of a found feature (the one place they are derived from a FeaturePath).
TraceResult traceResultOf(const Mesh& mesh, const FeaturePath& feature);

}  // namespace meshwire::core
