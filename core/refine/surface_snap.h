// Sub-vertex snapping (paper 3.4.1 refined off the vertices): after the paper's hill-climb
// has reached a vertex, the seed moves to the point of least cost density rho in its fan.
#pragma once

#include "core/mesh/surface_point.h"
#include "core/refine/cost_density.h"

namespace meshwire::core {

// The point of the triangles around `vertex` where rho (direction-free) is least: a grid of
// barycentric samples per triangle, then a shrinking pattern search inside the best one.
// Among points of equal rho (a crease edge has one value along it) the nearest to the vertex
// wins. Where that least point lies on the fan's rim (weight 0 on the vertex: rho still falls
// beyond the fan, along the feature), the search keeps to the points with weight at least
// 0.75 on the vertex instead. An isolated vertex gives SurfacePoint::atVertex.
SurfacePoint snapToDensityMinimum(const Mesh& mesh, const CostDensity& density, VertexId vertex);

}  // namespace meshwire::core
