// Closest point on a triangle mesh: exact point-triangle distance (Ericson, Real-Time Collision
// Detection 5.1.5) under a bounding volume hierarchy. Projects smoothed samples (paper 3.4.3).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

struct ClosestPointResult {
  Vec3 point = Vec3::Zero();
  int triangle = -1;  // -1 only when the mesh has no triangles
  // Weights of the triangle's corners (mesh.triangle(t)[0..2]); they sum to 1.
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  double squaredDistance = 0.0;
};

// Closest point of triangle (a, b, c) to p with its barycentric coordinates. Degenerate
// (zero-area) triangles fall back to the closest point on their edges.
struct TrianglePoint {
  Vec3 point;
  Eigen::Vector3d barycentric;
};
TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Built once per mesh (O(T log T)); each query visits the nodes whose box can still beat the
// best distance, nearest child first. Ties between triangles go to the lowest triangle id, so a
// query answers the same as a brute-force scan with that rule.
class TriangleClosestPoint {
 public:
  TriangleClosestPoint() = default;
  explicit TriangleClosestPoint(const Mesh& mesh);
  TriangleClosestPoint(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles);

  bool empty() const { return triangleIds_.empty(); }
  int triangleCount() const { return static_cast<int>(triangleIds_.size()); }
  ClosestPointResult query(const Vec3& p) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int left = -1;  // child index, or -1 for a leaf
    int right = -1;
    int first = 0;  // leaf: range [first, first + count) of the leaf-ordered triangles
    int count = 0;
  };
  struct BuildItem {
    Vec3 centroid;
    int id;
  };
  int build(std::vector<BuildItem>& items, int first, int count, int depth);

  std::vector<Node> nodes_;
  // Leaf-ordered triangle corners (3 per triangle) and their original ids: the query reads
  // them sequentially instead of chasing indices into the mesh.
  std::vector<Vec3> corners_;
  std::vector<int> triangleIds_;
};

}  // namespace meshwire::core
