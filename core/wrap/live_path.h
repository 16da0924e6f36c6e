// The interactive wrapping engine of paper 3.4.2 (scissors, livewire, livelane) with the exact
// readings of ALGORITHMS.md section 5, and traceFeature() for the headless CLI.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"
#include "core/wrap/shortest_path_tree.h"

namespace meshwire::core {

enum class WrapMethod { Scissors, Livewire, Livelane };
std::string toString(WrapMethod method);              // "scissors", "livewire", "livelane"
WrapMethod parseWrapMethod(const std::string& name);  // throws InvalidArgument

enum class SeedKind { User, Automatic };
struct Seed {
  VertexId vertex = -1;
  SeedKind kind = SeedKind::User;
};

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
};
std::string describe(NoPathReason reason);

struct LivePathOptions {
  WrapMethod method = WrapMethod::Livewire;
  // Livelane window radius wd: absolute if set, else windowEdges * mean edge length.
  std::optional<double> window;
  double windowEdges = 8.0;
  double windowRadius(const Mesh& mesh) const;
};

// Stateful: the GUI calls hover() on every mouse move. Seeds s_0..s_k; segments()[i] is the
// path s_i -> s_{i+1} (both ends included); a closed feature has one more segment s_k -> s_0.
// Every segment is the tree path of its start seed (ties by lowest id), so scissors and
// livewire give identical features. Failures leave the state unchanged and set reason()
// (except that livelane's automatic seeds placed before a failing hover stay).
class LivePath {
 public:
  // `weights` (per directed edge, CSR order, >= 0) must outlive the LivePath; after changing
  // their values call setWeights() (the live tree is grown incrementally from them).
  LivePath(const Mesh& mesh, std::span<const float> weights, LivePathOptions options = {});

  // Clears everything and puts the first (user) seed. Returns false on a bad id.
  bool start(VertexId seed);
  // The live path from the current (last) seed to `cursor`, seed first; nullopt with reason()
  // if there is none. Livelane may commit automatic seeds first (ALGORITHMS.md section 5):
  // when the cursor is outside the window (or not reachable inside it) the live path to the
  // last inside cursor is committed and that vertex becomes an automatic seed; with no inside
  // cursor since the seed, the reached window vertex nearest to the cursor (Euclidean, lowest
  // id on ties) is used; repeated until the cursor is inside. If that nearest vertex is no
  // nearer to the cursor than the seed, no progress is possible: nullopt, OutsideLane.
  std::optional<std::vector<VertexId>> hover(VertexId cursor);
  // Fixes the live path as a segment; the hovered vertex becomes the next user seed.
  bool commit();
  // Removes the last seed and the segment leading to it (reopens a closed loop first). The
  // previous seed becomes current and live tracing resumes. False when only the first is left.
  bool undoLastSeed();
  // Adds the path last seed -> first seed (livelane: the window of the last seed if the first
  // is reached inside it, else unrestricted) and ends live tracing. Needs two seeds.
  bool closeLoop();
  // Ends live tracing, committing the live path first if there is one (Enter in the GUI);
  // the end vertex is a user seed.
  void finish();
  // Edits: only the one or two segments touching the seed are re-routed (and the closing one).
  // Nothing changes if a re-route fails (e.g. different component).
  bool moveSeed(int index, VertexId vertex);
  bool deleteSeed(int index);
  // Makes an interior vertex of a segment a user seed, splitting that segment in two without
  // re-routing (a suffix of a shortest path is a shortest path). Returns the new seed index.
  std::optional<int> insertSeed(VertexId onPath);
  // New weights (another --cost): re-routes every segment between the same seeds.
  bool setWeights(std::span<const float> weights);

  const std::vector<Seed>& seeds() const { return seeds_; }
  const std::vector<std::vector<VertexId>>& segments() const { return segments_; }
  // The live (uncommitted) path of the last successful hover; empty if none.
  const std::vector<VertexId>& livePath() const { return live_; }
  // The committed feature: segments joined, first seed first, joint duplicates removed. A
  // closed feature ends with its first seed again (so its length includes the closure).
  std::vector<VertexId> featurePath() const;
  bool closed() const { return closed_; }
  bool active() const { return !seeds_.empty() && !finished_; }
  NoPathReason reason() const { return reason_; }
  std::string reasonText() const { return describe(reason_); }
  const LivePathOptions& options() const { return options_; }
  WrapMethod method() const { return options_.method; }

 private:
  // Roots the live tree at the current seed (full tree for scissors, window for livelane).
  void rootLiveTree();
  // Path a -> b with the tree of a (livelane: a's window if b is reached inside it).
  std::optional<std::vector<VertexId>> route(VertexId a, VertexId b);
  std::optional<std::vector<VertexId>> hoverLane(VertexId cursor);
  void commitLive(SeedKind kind);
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
  ShortestPathTree routeTree_;
  std::vector<Seed> seeds_;
  std::vector<std::vector<VertexId>> segments_;
  std::vector<VertexId> live_;
  VertexId hovered_ = -1;
  std::optional<VertexId> lastInside_;  // livelane: last inside cursor since the seed
  bool closed_ = false;
  bool finished_ = false;
  NoPathReason reason_ = NoPathReason::None;
};

// One-shot tracing for the CLI (`meshwire-cli trace`).
struct TraceOptions {
  WrapMethod method = WrapMethod::Livewire;
  // Scissors/livewire: the seeds in order (at least two). Livelane: `cursor` (the first id is
  // the first seed, the last ends the feature); if `cursor` is empty, `seeds` is used.
  std::vector<VertexId> seeds;
  std::vector<VertexId> cursor;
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
  NoPathReason reason = NoPathReason::None;
  std::string noPathReason;  // empty when found
};

// Traces with fields.weight. Throws InvalidArgument on ids out of range, too few seeds or a
// weight array of the wrong size; an unreachable seed is a result with found = false.
TraceResult traceFeature(const Mesh& mesh, const FieldSet& fields, const TraceOptions& options);
// The same on any weight array (tests, length-only anchors).
TraceResult traceFeature(const Mesh& mesh, std::span<const float> weights,
                         const TraceOptions& options);

// Sum of the Euclidean lengths of consecutive path edges.
double pathLength(const Mesh& mesh, std::span<const VertexId> path);

}  // namespace meshwire::core
