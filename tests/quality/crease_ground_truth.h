// Ground truth for crease tracing on real meshes: edges whose dihedral angle exceeds a
// threshold, split into chains between corners (the fandisk protocol, paper 4.3).
#pragma once

#include "core/mesh/mesh.h"

#include <span>
#include <vector>

namespace meshwire::test {

// Per directed edge: 1 if the undirected edge is a crease (two faces, dihedral > degrees).
std::vector<uint8_t> creaseEdges(const core::Mesh& mesh, double degrees);

// Crease chains: maximal paths of crease edges through vertices with exactly two crease
// edges; they end at corners (crease degree != 2). Closed loops without a corner are split
// at their lowest vertex. Sorted by decreasing Euclidean length.
std::vector<std::vector<core::VertexId>> creaseChains(const core::Mesh& mesh,
                                                      const std::vector<uint8_t>& crease);

// Share of the path's length that runs along crease edges.
double creaseShare(const core::Mesh& mesh, const std::vector<uint8_t>& crease,
                   std::span<const core::VertexId> path);

}  // namespace meshwire::test
