// Directed edge costs of paper section 3.3 (eq. 5: fz, fd, fg) and the wrapping weight W
// each --cost mode derives from them (ALGORITHMS.md section 3).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

struct EdgeCosts {
  std::vector<uint8_t> featureMask;  // fz per vertex
  std::vector<float> weight;         // W per directed edge, for the chosen mode
  // MAX_COST, the largest eq. 5 cost over all edges, in `paper` mode (its weights and its
  // refinement density read it); 0 in the other modes, which never evaluate eq. 5 per edge.
  float maxCost = 0.0f;
};

// fd(u, v) for the directed edge e = u -> v (o = u's neighbour of largest BAC, lowest id).
double directionTerm(const Mesh& mesh, const std::vector<float>& bac, VertexId o, EdgeId e);

// The neighbour of u with the largest BAC, lowest id on ties; -1 for an isolated vertex.
VertexId strongestNeighbour(const Mesh& mesh, const std::vector<float>& bac, VertexId u);

// The weights, the feature mask and (`paper` only) MAX_COST. Eq. 5 itself is not stored (24 bytes a
// vertex on a scan): edgeCost() and edgeCostArray() evaluate it where it is read. The default
// mode's dihedral term (edgeDihedralTerm) is recomputed here too, so a weight change costs one
// pass. `faceNormals` is faceNormalArray(mesh) if the caller has it (the edge modes read it;
// without it they compute each ring's normals as they go, the same bits, and build the array
// only where a noisy scan's normals are smoothed). `colorField` is the per-vertex colour edge field
// (colorEdgeField) when options.colorWeight is on; it adds colorWeight times the square of its
// endpoints' mean to an edge's strength (symmetric).
EdgeCosts computeEdgeCosts(const Mesh& mesh, const std::vector<float>& bac,
                           const CostOptions& options, std::span<const Vec3> faceNormals = {},
                           std::span<const float> colorField = {});

// Moves a cost pass's results into `fields`, with the eq. 5 weights edgeCost() reads there.
// MeshFields and the VTK filters' MeshState stage costs the same way through it.
void storeCosts(FieldSet& fields, EdgeCosts costs, const CostOptions& options);

// Eq. 5 of the directed edge e leaving u, bit for bit the value the cost pass uses:
// wz fz(v) + wd fd(u, v) + wg fg(v) with the weights FieldSet carries. `a` is o - u for
// o = strongestNeighbour(mesh, fields.bac, u), zero when u has none.
float edgeCost(const Mesh& mesh, const FieldSet& fields, VertexId u, const Vec3& a, EdgeId e);

// Eq. 5 of every directed edge (for exports and views that show the raw cost).
std::vector<float> edgeCostArray(const Mesh& mesh, const FieldSet& fields);

// MeshWire's default weight of one edge: length (in L) over (strength + 0.05)^2, where the
// strength is 3/4 the edge's normalised dihedral term plus 1/4 its endpoints' mean BAC, plus
// the colour term's attraction `paint` (0 without colours).
double defaultWeight(double lengthInL, double edgeStrength, double bacU, double bacV,
                     double paint = 0.0);

}  // namespace meshwire::core
