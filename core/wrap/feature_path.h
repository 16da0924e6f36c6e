// The one feature value type of core (paper 3.4.2): seeds with their kinds, the segment paths
// between them, closed or open, and the wrapping method. The GUI, the CLI and the filters convert
// to and from it only at their edges; name, colour and visibility are the GUI's own.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/surface_point.h"

namespace meshwire::core {

enum class WrapMethod { Scissors, Livewire, Livelane };
std::string toString(WrapMethod method);              // "scissors", "livewire", "livelane"
WrapMethod parseWrapMethod(const std::string& name);  // throws InvalidArgument

enum class SeedKind { User, Automatic };
// `vertex` is where the graph search starts and ends (the nearest corner of a picked
// triangle); `point`, when set, is the exact surface point the user put the seed on (a click,
// `--seed-points`), on a triangle with `vertex` as a corner, and the refined curve passes
// through it exactly (ARCHITECTURE.md, Picking). Automatic (livelane) seeds have no point.
struct Seed {
  VertexId vertex = -1;
  SeedKind kind = SeedKind::User;
  std::optional<SurfacePoint> point;
  bool operator==(const Seed& other) const;
};

// True when `point` lies on a triangle of the mesh that has `vertex` as a corner: the seed
// point the refinement can join to a graph path ending at `vertex`.
bool seedPointFits(const Mesh& mesh, VertexId vertex, const SurfacePoint& point);
// The seed's exact point, or the vertex itself (SurfacePoint::atVertex) without one.
SurfacePoint seedPoint(const Mesh& mesh, const Seed& seed);

// Seeds s_0..s_k; segments[i] is the path s_i -> s_{i+1} (both ends included); a closed feature
// has one more segment s_k -> s_0. `finished` is false while the feature is being traced.
struct FeaturePath {
  WrapMethod method = WrapMethod::Livewire;
  std::vector<Seed> seeds;
  std::vector<std::vector<VertexId>> segments;
  bool closed = false;
  bool finished = false;

  // Segments joined, first seed first, joint duplicates removed. A closed feature ends with its
  // first seed again (so its length includes the closure).
  std::vector<VertexId> path() const;
  // Indices into path() of every seed (closed: without the repeated first).
  std::vector<int> seedPositions() const;
  // Vertices path() visits more than once (a closed feature's start counts once), ascending.
  // Empty for a simple feature.
  std::vector<VertexId> repeatedVertices() const;
  bool operator==(const FeaturePath&) const = default;
};

// Sum of the Euclidean lengths of consecutive path edges.
double pathLength(const Mesh& mesh, std::span<const VertexId> path);

}  // namespace meshwire::core
