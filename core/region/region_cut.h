// Region of a closed feature (paper 3.4, the "cut the mesh along a boundary" use): the triangles
// on one side of a closed vertex loop, flood-filled across every edge that is not a loop edge.
#pragma once

#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

struct RegionResult {
  std::vector<int> triangles;  // ascending triangle ids on the side holding `inside`
  std::string error;           // empty on success; then `triangles` is the region
  bool ok() const { return error.empty(); }
};

// closedLoop: consecutive vertices adjacent, the last adjacent to the first (repeating the first
// vertex at the end is accepted). Starts from the triangles around `inside` and never crosses a
// loop edge. Expected misses come back in `error` with no triangles: `inside` on the loop or
// without triangles, a loop that does not separate the mesh (the flood reaches both sides of a
// loop edge: a loop around a torus handle, a slit, a gap through an open boundary).
// Throws InvalidArgument on ids out of range or consecutive loop vertices that are not adjacent.
RegionResult regionInside(const Mesh& mesh, const std::vector<VertexId>& closedLoop,
                          VertexId inside);

}  // namespace meshwire::core
