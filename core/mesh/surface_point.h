// A point anywhere on the surface: a triangle, barycentric weights on its corners and the 3D
// position they give. Seeds, cursors and refined curves use it (paper 3.4 lifted off vertices).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

// barycentric[i] weighs mesh.triangle(triangle)[i]; the weights are >= 0 and sum to 1, and
// position is their combination of the corners (kept so readers need not recompute it).
struct SurfacePoint {
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  Vec3 position = Vec3::Zero();

  // The vertex itself, on its lowest-id triangle with weight 1 on that corner (the export's
  // rule, ALGORITHMS.md section 7). An isolated vertex has triangle -1.
  static SurfacePoint atVertex(const Mesh& mesh, VertexId v);
  // Weights (1 - b1 - b2, b1, b2) on triangle t, as `--seed-points F:B1:B2` spells them.
  // Throws InvalidArgument on a triangle out of range or weights outside [0, 1].
  static SurfacePoint inTriangle(const Mesh& mesh, int t, const Eigen::Vector3d& barycentric);
  // The point at parameter s of the mesh edge a -> b (s = 0 at a), on the lowest-id triangle
  // holding that edge; throws InvalidArgument if a and b share no triangle.
  static SurfacePoint onEdge(const Mesh& mesh, VertexId a, VertexId b, double s);

  // The mesh vertex the point sits on (a weight within `tolerance` of 1), else nullopt.
  std::optional<VertexId> vertex(const Mesh& mesh, double tolerance = 0.0) const;
  // The corner of the triangle nearest to the point (where the graph search starts or ends).
  VertexId nearestCorner(const Mesh& mesh) const;
};

// "F:B1:B2,F:B1:B2,..." (the CLI's --seed-points, the GUI's --trace-seed-points): triangle F
// with weights (1 - B1 - B2, B1, B2) on its corners. Throws InvalidArgument naming the token
// that is not of that form or not on the mesh.
std::vector<SurfacePoint> parseSurfacePoints(const Mesh& mesh, const std::string& text);

// Lowest-id triangle holding both a and b (an edge), or -1.
int lowestTriangleOfEdge(const Mesh& mesh, VertexId a, VertexId b);
// Lowest-id triangle around v, or -1 for an isolated vertex.
int lowestTriangleOfVertex(const Mesh& mesh, VertexId v);

}  // namespace meshwire::core
