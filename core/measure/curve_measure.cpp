// Arc length, turning and surface interpolation for measured features; the turning angle is the
// discrete curvature a polyline has (its integral over a closed planar loop is 2 pi).
#include "core/measure/curve_measure.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mesh/errors.h"

namespace meshwire::core {

std::vector<double> arcLengths(const Polyline& points) {
  std::vector<double> s(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  return s;
}

std::vector<double> turningAngles(const Polyline& points, bool closed) {
  const int n = static_cast<int>(points.size());
  std::vector<double> angles(points.size(), 0.0);
  const bool loop = closed && n >= 3 && points.front() == points.back();
  // Indices walk the loop without its repeated last point.
  const int m = loop ? n - 1 : n;
  auto at = [&](int i) -> const Vec3& { return points[static_cast<size_t>(((i % m) + m) % m)]; };
  for (int i = 0; i < m; ++i) {
    if (!loop && (i == 0 || i == m - 1)) continue;
    int before = i - 1, after = i + 1;
    // Repeated points have no direction: look past them (at most once round a loop).
    while ((loop || before >= 0) && i - before < m && at(before) == at(i)) --before;
    while ((loop || after < m) && after - i < m && at(after) == at(i)) ++after;
    if ((!loop && (before < 0 || after >= m)) || at(before) == at(i) || at(after) == at(i))
      continue;
    const Vec3 a = (at(i) - at(before)).normalized();
    const Vec3 b = (at(after) - at(i)).normalized();
    // atan2 of |a x b| and a . b stays accurate for the small angles of a smooth curve.
    angles[static_cast<size_t>(i)] = std::atan2(a.cross(b).norm(), a.dot(b));
  }
  if (loop) angles.back() = angles.front();
  return angles;
}

double totalTurning(const std::vector<double>& angles, bool closed) {
  double sum = 0.0;
  for (double a : angles) sum += a;
  if (closed && angles.size() >= 3) sum -= angles.back();
  return sum;
}

double fieldAt(const Mesh& mesh, const std::vector<float>& field, const SurfaceSample& sample) {
  if (static_cast<int>(field.size()) != mesh.vertexCount())
    throw InvalidArgument("field size does not match the mesh");
  if (sample.vertex >= 0) {
    if (sample.vertex >= mesh.vertexCount())
      throw InvalidArgument("vertex " + std::to_string(sample.vertex) + " is not in the mesh");
    return field[static_cast<size_t>(sample.vertex)];
  }
  if (sample.triangle < 0 || sample.triangle >= mesh.triangleCount())
    throw InvalidArgument("triangle " + std::to_string(sample.triangle) + " is not in the mesh");
  const Triangle& t = mesh.triangle(sample.triangle);
  double value = 0.0;
  for (int k = 0; k < 3; ++k) value += sample.barycentric[k] * field[static_cast<size_t>(t[k])];
  return value;
}

}  // namespace meshwire::core
