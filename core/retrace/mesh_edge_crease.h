// Whether a traced path lies on a crease made of mesh edges (a CAD part's sharp edges) or on one
// that cuts across the triangles (a scan's): the second pass's gate on noise-free meshes.
#pragma once

#include <span>

#include "core/mesh/mesh.h"

namespace meshwire::core {

// The share of the path's interior edges (two faces) that carry their two triangles' bend: a
// dihedral angle at least four times that of every other edge of the two triangles (80% of
// the pair's). About 1 along a crease that is a chain of mesh edges, where the first path is
// exact; 0.04-0.30 along scan-part's creases at noise 0, whose bend the strip of triangles
// they cross shares between two rows of edges. 0 for a path without interior edges.
double bendCarryingEdgeShare(const Mesh& mesh, std::span<const VertexId> path);

}  // namespace meshwire::core
