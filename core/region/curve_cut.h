// Region cut along a closed surface curve (ARCHITECTURE.md, region cut-out): the triangles the
// curve crosses are split at its points, so the region's boundary is the curve itself, not an edge
// loop.
#pragma once

#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/surface_point.h"

namespace meshwire::core {

struct CurveCutResult {
  // The region as its own mesh: the mesh's vertices it uses and one new vertex per curve point
  // off the mesh's vertices (in order of first use); triangles oriented as their sources.
  MeshGeometry geometry;
  std::vector<int> sourceTriangle;  // per region triangle, the mesh triangle it lies in
  std::vector<int> sourceVertex;    // per region point, its mesh vertex; -1 for a new point
  std::string error;                // empty on success
  bool ok() const { return error.empty(); }
};

// closedCurve: surface points, consecutive ones sharing a triangle (a RefinedCurve's points;
// repeating the first point at the end is accepted). Every triangle the curve passes through
// is split along the curve's straight pieces (new vertices where it crosses edges and at points
// inside triangles); the region is flood-filled from the triangle `inside`, which the curve
// must not touch, never crossing a piece of the curve. Expected misses come back in `error`:
// a curve through `inside`, a curve that does not separate the mesh, a curve that enters one
// triangle twice. Throws InvalidArgument on ids out of range or consecutive points that share
// no triangle.
CurveCutResult cutAlongCurve(const Mesh& mesh, const std::vector<SurfacePoint>& closedCurve,
                             int inside);

}  // namespace meshwire::core
