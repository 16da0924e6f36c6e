// Cache-friendly vertex numbering: vertices sorted along a Morton (Z-order) curve of their
// positions, so graph neighbours sit near each other in memory (wrapping, paper 3.4.2, is
// bound by memory latency on scan-sized meshes).
#pragma once

#include "core/mesh/mesh_types.h"

#include <vector>

namespace meshwire::core {

// newOfOld[old] = new id. Deterministic: ties by old id.
std::vector<int> mortonOrder(const std::vector<Vec3>& points);

// Renumbers the geometry's vertices by newOfOld and sorts its triangles by their first new
// vertex, keeping each triangle's orientation.
void applyVertexOrder(MeshGeometry& geometry, const std::vector<int>& newOfOld);

}  // namespace meshwire::core
