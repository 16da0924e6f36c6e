// Geometric snapping (paper 3.4.1): hill-climbing on the vertex potential F = wz fz + wg fg,
// the eq. 5 cost choosing the direction, as fixed in ALGORITHMS.md section 4.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

enum class SnapStrategy { Adjacent, Euclidean, Hops };
std::string toString(SnapStrategy strategy);              // "adjacent", "euclidean", "hops"
SnapStrategy parseSnapStrategy(const std::string& name);  // throws InvalidArgument

struct SnapOptions {
  SnapStrategy strategy = SnapStrategy::Adjacent;
  // Euclidean radius d: absolute, else in units of L, else (paper) the distance from the
  // current vertex to its farthest one-ring neighbour, re-evaluated at every move.
  std::optional<double> radius;
  std::optional<double> radiusEdges;
  int hops = 3;          // candidates within at most this many edges
  int maxMoves = 10000;  // guards against bugs only: F strictly increases
  // Coarse-to-fine (MeshWire's addition; false = the paper's rule alone): first climb the
  // wide guide field FieldSet::snapGuide over one-rings, then the paper's climb on F. The
  // 1-ring BAC is exactly 0 a few rings off a crease on flat faces, and weak curvature
  // elsewhere then pulls the climb away; the guide field reaches those starts.
  bool coarseToFine = true;
  // Sign-consistent seeds (MeshWire's addition, off = the paper's rule): every seed after a
  // feature's first climbs with the first snapped seed's curvatureSign (snapVertex's
  // featureSign). Per feature, so FeatureTracer applies it; a lone snap has no feature.
  bool keepFeatureSign = false;
  // Candidates that are not neighbours of u are scored with eq. 5's weights as the fields
  // hold them (FieldSet derives from Eq5Weights: one place for wz, wd, wg); neighbours use
  // eq. 5 of their edge (FieldSet::cost if stored, else edgeCost()).
  bool operator==(const SnapOptions&) const = default;
};

struct SnapResult {
  VertexId start = -1;
  VertexId end = -1;
  std::vector<VertexId> trajectory;  // every vertex visited, start first, end last
  int moves = 0;                     // trajectory.size() - 1
};

// The sign of v's mean curvature read from its one-ring alone (the fields' BAC is unsigned):
// +1 where the ring's centroid lies above v along its normal (concave: a groove, a valley),
// -1 below (convex: a crest, a ridge), 0 within 1e-3 L of flat or for an isolated vertex.
int curvatureSign(const Mesh& mesh, VertexId v);

// Throws InvalidArgument on a start out of range, fields of the wrong size, hops < 1 or a
// non-positive radius. Work is local: a candidate search touches only the vertices it visits.
//
// cost(u, v) for a candidate v: eq. 5 of the directed edge u -> v when v is a neighbour of u
// (FieldSet::cost when the caller stored one, else edgeCost() with the fields' weights);
// otherwise eq. 5 evaluated on the pair, cost = wz fz(v) + wd fd(u, v) +
// wg fg(v) = F(v) + wd fd(u, v), with fd's b = v - u and o = u's neighbour of largest BAC
// (lowest id on ties), exactly as for an edge.
//
// featureSign (MeshWire's addition, 0 = the paper's rule): a feature keeps its kind along its
// length. Where the paper's climb ends on a vertex whose curvatureSign is -featureSign (a
// convex crest between two grooves, which |curvature| ranks like a groove), the climb runs
// again never entering such vertices; otherwise (and if that second climb cannot leave the
// start) the paper's result stands.
SnapResult snapVertex(const Mesh& mesh, const FieldSet& fields, VertexId start,
                      const SnapOptions& options = {}, int featureSign = 0);

}  // namespace meshwire::core
