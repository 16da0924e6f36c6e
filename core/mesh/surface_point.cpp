// Surface points: construction from vertices, edges and barycentric input, and the lookups
// (lowest-id triangle) that give every point one canonical triangle.
#include "core/mesh/surface_point.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/mesh/errors.h"

namespace meshwire::core {

int lowestTriangleOfVertex(const Mesh& mesh, VertexId v) {
  const auto faces = mesh.ringFaces(v);
  return faces.empty() ? -1 : *std::min_element(faces.begin(), faces.end());
}

int lowestTriangleOfEdge(const Mesh& mesh, VertexId a, VertexId b) {
  int best = -1;
  for (int f : mesh.ringFaces(a)) {
    const Triangle& t = mesh.triangle(f);
    if ((t[0] == b || t[1] == b || t[2] == b) && (best < 0 || f < best)) best = f;
  }
  return best;
}

SurfacePoint SurfacePoint::atVertex(const Mesh& mesh, VertexId v) {
  SurfacePoint p;
  p.position = mesh.point(v);
  p.triangle = lowestTriangleOfVertex(mesh, v);
  if (p.triangle >= 0)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangle(p.triangle)[k] == v) p.barycentric[k] = 1.0;
  return p;
}

SurfacePoint SurfacePoint::inTriangle(const Mesh& mesh, int t, const Eigen::Vector3d& b) {
  if (t < 0 || t >= mesh.triangleCount())
    throw InvalidArgument("triangle " + std::to_string(t) + " is not in the mesh");
  for (int k = 0; k < 3; ++k)
    if (!(b[k] >= -1e-12 && b[k] <= 1.0 + 1e-12))
      throw InvalidArgument("barycentric weights must lie in [0, 1] and sum to 1");
  if (std::abs(b.sum() - 1.0) > 1e-9)
    throw InvalidArgument("barycentric weights must lie in [0, 1] and sum to 1");
  SurfacePoint p;
  p.triangle = t;
  p.barycentric = b.cwiseMax(0.0);
  p.barycentric /= p.barycentric.sum();
  const Triangle& tri = mesh.triangle(t);
  p.position = p.barycentric[0] * mesh.point(tri[0]) + p.barycentric[1] * mesh.point(tri[1]) +
               p.barycentric[2] * mesh.point(tri[2]);
  return p;
}

SurfacePoint SurfacePoint::onEdge(const Mesh& mesh, VertexId a, VertexId b, double s) {
  const int t = lowestTriangleOfEdge(mesh, a, b);
  if (t < 0)
    throw InvalidArgument("vertices " + std::to_string(a) + " and " + std::to_string(b) +
                          " share no triangle");
  SurfacePoint p;
  p.triangle = t;
  const Triangle& tri = mesh.triangle(t);
  for (int k = 0; k < 3; ++k) {
    if (tri[k] == a) p.barycentric[k] += 1.0 - s;
    if (tri[k] == b) p.barycentric[k] += s;
  }
  p.position = (1.0 - s) * mesh.point(a) + s * mesh.point(b);
  return p;
}

std::optional<VertexId> SurfacePoint::vertex(const Mesh& mesh, double tolerance) const {
  if (triangle < 0) return std::nullopt;
  for (int k = 0; k < 3; ++k)
    if (barycentric[k] >= 1.0 - tolerance) return mesh.triangle(triangle)[k];
  return std::nullopt;
}

VertexId SurfacePoint::nearestCorner(const Mesh& mesh) const {
  const Triangle& tri = mesh.triangle(triangle);
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if ((mesh.point(tri[k]) - position).squaredNorm() <
        (mesh.point(tri[best]) - position).squaredNorm())
      best = k;
  return tri[best];
}

std::vector<SurfacePoint> parseSurfacePoints(const Mesh& mesh, const std::string& text) {
  std::vector<SurfacePoint> points;
  std::stringstream stream(text);
  std::string token;
  while (std::getline(stream, token, ',')) {
    std::stringstream parts(token);
    std::string f, b1, b2, extra;
    if (!std::getline(parts, f, ':') || !std::getline(parts, b1, ':') ||
        !std::getline(parts, b2, ':') || std::getline(parts, extra, ':'))
      throw InvalidArgument("'" + token + "' is not F:B1:B2");
    long long t = 0;
    double w1 = 0.0, w2 = 0.0;
    try {
      size_t used = 0, u1 = 0, u2 = 0;
      t = std::stoll(f, &used);
      w1 = std::stod(b1, &u1);
      w2 = std::stod(b2, &u2);
      if (used != f.size() || u1 != b1.size() || u2 != b2.size()) throw std::invalid_argument(f);
    } catch (const std::logic_error&) {  // stoll / stod: not a number, or out of range
      throw InvalidArgument("'" + token + "' is not F:B1:B2");
    }
    if (t < 0 || t >= mesh.triangleCount())
      throw InvalidArgument("triangle " + f + " is not in the mesh");
    points.push_back(SurfacePoint::inTriangle(mesh, static_cast<int>(t), {1.0 - w1 - w2, w1, w2}));
  }
  return points;
}

}  // namespace meshwire::core
