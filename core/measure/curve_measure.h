// Measurements along one feature curve: arc length, turning angle at each point and a vertex
// field (AC, BAC of paper 3.2) read on the surface where the point lies.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

// Where a curve point lies on the mesh: a vertex, or a triangle with the weights of its corners
// (mesh.triangle(t)[0..2], as exports write FaceId and Barycentric).
struct SurfaceSample {
  VertexId vertex = -1;
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
};

// Cumulative length from the first point (0 there), model units.
std::vector<double> arcLengths(const Polyline& points);

// Turning angle in radians at each point: the angle between the direction arriving and the
// direction leaving, skipping repeated points (0 on a straight run, pi on a reversal). The ends
// of an open curve turn 0. A closed curve (last point == first) turns at its joint; both of its
// copies carry that angle, and totalTurning() counts it once.
std::vector<double> turningAngles(const Polyline& points, bool closed);
double totalTurning(const std::vector<double>& angles, bool closed);

// The field at the sample: the vertex value, else the barycentric blend of the triangle's
// corners. Throws core::InvalidArgument for a sample off the mesh or a field of the wrong size.
double fieldAt(const Mesh& mesh, const std::vector<float>& field, const SurfaceSample& sample);

}  // namespace meshwire::core
