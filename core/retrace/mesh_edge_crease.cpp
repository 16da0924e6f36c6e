// Bend-carrying edges along a path (see the header).
#include "core/retrace/mesh_edge_crease.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace meshwire::core {
namespace {

// The two faces of edge (a, b) and the vertex opposite it in each; nullopt unless exactly two.
struct EdgeFaces {
  std::array<int, 2> face;
  std::array<VertexId, 2> opposite;
};

std::optional<EdgeFaces> edgeFaces(const Mesh& mesh, VertexId a, VertexId b) {
  EdgeFaces out{};
  int found = 0;
  for (int f : mesh.ringFaces(a)) {
    const Triangle& t = mesh.triangle(f);
    if (t[0] != b && t[1] != b && t[2] != b) continue;
    if (found == 2) return std::nullopt;  // non-manifold
    out.face[found] = f;
    out.opposite[found] = t[0] != a && t[0] != b ? t[0] : t[1] != a && t[1] != b ? t[1] : t[2];
    ++found;
  }
  if (found != 2) return std::nullopt;
  return out;
}

// The angle between the normals of an edge's two faces, read as edgeDihedralTerm reads them
// (approximate_curvature): 0 beside a degenerate face, which has no direction, and up to sign
// on a component that cannot be oriented, whose flipped faces are not a bend.
double normalAngle(const Mesh& mesh, const EdgeFaces& faces, VertexId a) {
  const Vec3 n0 = mesh.faceNormal(faces.face[0]), n1 = mesh.faceNormal(faces.face[1]);
  if (n0.isZero() || n1.isZero()) return 0.0;
  const double c = n0.dot(n1);
  const bool orientable = mesh.isComponentOrientable(mesh.componentOf(a));
  return std::acos(std::clamp(orientable ? c : std::abs(c), -1.0, 1.0));
}

// The dihedral angle of edge (a, b); 0 on a boundary or non-manifold edge.
double dihedral(const Mesh& mesh, VertexId a, VertexId b) {
  const auto faces = edgeFaces(mesh, a, b);
  return faces ? normalAngle(mesh, *faces, a) : 0.0;
}

}  // namespace

double bendCarryingEdgeShare(const Mesh& mesh, std::span<const VertexId> path) {
  int interior = 0, carrying = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const VertexId a = path[i], b = path[i + 1];
    const auto faces = edgeFaces(mesh, a, b);
    if (!faces) continue;
    ++interior;
    const double bend = normalAngle(mesh, *faces, a);
    double others = 0.0;
    for (VertexId c : faces->opposite)
      others = std::max({others, dihedral(mesh, a, c), dihedral(mesh, b, c)});
    if (bend > 0.0 && bend >= 4.0 * others) ++carrying;
  }
  return interior > 0 ? static_cast<double>(carrying) / interior : 0.0;
}

}  // namespace meshwire::core
