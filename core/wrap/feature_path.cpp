// FeaturePath: the joined path, seed positions and repeat check every layer reads from.
#include "core/wrap/feature_path.h"

#include <algorithm>

#include "core/mesh/errors.h"

namespace meshwire::core {

std::string toString(WrapMethod method) {
  switch (method) {
    case WrapMethod::Scissors:
      return "scissors";
    case WrapMethod::Livewire:
      return "livewire";
    case WrapMethod::Livelane:
      return "livelane";
  }
  return "livewire";
}

WrapMethod parseWrapMethod(const std::string& name) {
  if (name == "scissors") return WrapMethod::Scissors;
  if (name == "livewire") return WrapMethod::Livewire;
  if (name == "livelane") return WrapMethod::Livelane;
  throw InvalidArgument("unknown method '" + name + "' (scissors, livewire, livelane)");
}

bool Seed::operator==(const Seed& other) const {
  if (vertex != other.vertex || kind != other.kind || point.has_value() != other.point.has_value())
    return false;
  return !point || (point->triangle == other.point->triangle &&
                    point->barycentric == other.point->barycentric &&
                    point->position == other.point->position);
}

bool seedPointFits(const Mesh& mesh, VertexId vertex, const SurfacePoint& point) {
  if (point.triangle < 0 || point.triangle >= mesh.triangleCount()) return false;
  const Triangle& t = mesh.triangle(point.triangle);
  return t[0] == vertex || t[1] == vertex || t[2] == vertex;
}

SurfacePoint seedPoint(const Mesh& mesh, const Seed& seed) {
  return seed.point ? *seed.point : SurfacePoint::atVertex(mesh, seed.vertex);
}

std::vector<VertexId> FeaturePath::path() const {
  std::vector<VertexId> out;
  if (seeds.empty()) return out;
  out.push_back(seeds.front().vertex);
  for (const auto& segment : segments)
    for (VertexId v : segment)
      if (out.back() != v) out.push_back(v);
  return out;
}

std::vector<int> FeaturePath::seedPositions() const {
  std::vector<int> positions;
  if (seeds.empty()) return positions;
  positions.push_back(0);
  int at = 0;
  for (const auto& segment : segments) {
    if (segment.size() < 2) continue;
    at += static_cast<int>(segment.size()) - 1;
    positions.push_back(at);
  }
  if (closed && positions.size() > 1) positions.pop_back();
  return positions;
}

std::vector<VertexId> FeaturePath::repeatedVertices() const {
  std::vector<VertexId> visited = path();
  if (closed && visited.size() > 1 && visited.back() == visited.front()) visited.pop_back();
  std::sort(visited.begin(), visited.end());
  std::vector<VertexId> repeated;
  for (size_t i = 1; i < visited.size(); ++i)
    if (visited[i] == visited[i - 1] && (repeated.empty() || repeated.back() != visited[i]))
      repeated.push_back(visited[i]);
  return repeated;
}

double pathLength(const Mesh& mesh, std::span<const VertexId> path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
    length += (mesh.point(path[i]) - mesh.point(path[i - 1])).norm();
  return length;
}

}  // namespace meshwire::core
