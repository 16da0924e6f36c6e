// Directed edge costs of paper section 3.3 (eq. 5: fz, fd, fg) and the wrapping weight W
// each --cost mode derives from them (ALGORITHMS.md section 3).
#pragma once

#include "core/fields/field_options.h"
#include "core/mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace meshwire::core {

struct EdgeCosts {
  std::vector<uint8_t> featureMask;  // fz per vertex
  std::vector<float> cost;           // eq. 5 per directed edge
  std::vector<float> weight;         // W per directed edge, for the chosen mode
  float maxCost = 0.0f;
};

// fd(u, v) for the directed edge e = u -> v (o = u's neighbour of largest BAC, lowest id).
double directionTerm(const Mesh& mesh, const std::vector<float>& bac, VertexId o, EdgeId e);

// The neighbour of u with the largest BAC, lowest id on ties; -1 for an isolated vertex.
VertexId strongestNeighbour(const Mesh& mesh, const std::vector<float>& bac, VertexId u);

// `edgeTerm` is edgeDihedralTerm(mesh) (only read by the default mode; may be empty otherwise).
EdgeCosts computeEdgeCosts(const Mesh& mesh, const std::vector<float>& bac,
                           const std::vector<float>& edgeTerm, const CostOptions& options);

// MeshWire's default weight of one edge: length (in L) over (strength + 0.05)^2, where the
// strength is 3/4 the edge's normalised dihedral term plus 1/4 its endpoints' mean BAC.
double defaultWeight(double lengthInL, double edgeStrength, double bacU, double bacV);

}  // namespace meshwire::core
