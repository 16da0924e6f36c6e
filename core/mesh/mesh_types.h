// Plain geometric types shared by every core unit: points, triangles, bounding boxes.
// Kept tiny so generators and readers can produce meshes without the topology code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace meshwire::core {

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;
using VertexId = int;
using EdgeId = int;  // index of a directed edge in CSR order (see Mesh)

struct BoundingBox {
  Vec3 min = Vec3::Constant(0.0);
  Vec3 max = Vec3::Constant(0.0);
  double diagonal() const { return (max - min).norm(); }
};

// Raw, unvalidated geometry as a reader or generator produces it.
struct MeshGeometry {
  std::vector<Vec3> points;
  std::vector<Triangle> triangles;
};

// A polyline in model space (ground-truth feature lines, smoothed curves).
using Polyline = std::vector<Vec3>;

}  // namespace meshwire::core
