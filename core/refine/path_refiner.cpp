// Refinement of one segment and of a whole feature (ALGORITHMS.md section 8): band, Steiner
// search, straightening and vertex release (their own files) run in turn; costs of curves.
#include "core/refine/path_refiner.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/errors.h"

namespace meshwire::core {

std::string toString(RefineMode mode) { return mode == RefineMode::None ? "none" : "feature"; }

RefineMode parseRefineMode(const std::string& name) {
  if (name == "none") return RefineMode::None;
  if (name == "feature") return RefineMode::Feature;
  throw InvalidArgument("unknown refine mode '" + name + "' (expected feature or none)");
}

std::vector<Vec3> RefinedCurve::positions() const {
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (const SurfacePoint& p : points) out.push_back(p.position);
  return out;
}

PathRefiner::PathRefiner(const Mesh& mesh, const CostDensity& density, RefineOptions options)
    : mesh_(mesh), density_(density), options_(options) {
  if (options_.steinerPoints < 0) throw InvalidArgument("refine: Steiner points must be >= 0");
  if (options_.bandRings < 1 || options_.bandRings > 3)
    throw InvalidArgument("refine: band rings must be 1, 2 or 3");
  inverseL_ = mesh.meanEdgeLength() > 0.0 ? 1.0 / mesh.meanEdgeLength() : 1.0;
}

const DensityPatch& PathRefiner::patch(int localTri) {
  if (!patchReady_[localTri]) {
    density_.fill(triangles_[localTri], patches_[localTri]);
    patchReady_[localTri] = 1;
  }
  return patches_[localTri];
}

Eigen::Vector3d PathRefiner::baryIn(const Node& node, int localTri) const {
  const Triangle& tri = mesh_.triangle(triangles_[localTri]);
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  if (node.kind == 0) {
    for (int k = 0; k < 3; ++k)
      if (tri[k] == vertices_[node.index]) b[k] = 1.0;
  } else if (node.kind == 1) {
    const auto& e = edges_[node.index];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] == e[0]) b[k] = 1.0 - node.s;
      if (tri[k] == e[1]) b[k] = node.s;
    }
  } else {
    b = free_[node.index].barycentric;
  }
  return b;
}

double PathRefiner::piece(int localTri, const Node& a, const Node& b) {
  return pieceCost(density_, patch(localTri), baryIn(a, localTri), baryIn(b, localTri), inverseL_);
}

SurfacePoint PathRefiner::surfacePointOf(const Node& node) const {
  if (node.kind == 0) return SurfacePoint::atVertex(mesh_, vertices_[node.index]);
  if (node.kind == 2) return free_[node.index];
  const auto& e = edges_[node.index];
  if (node.s <= 0.0) return SurfacePoint::atVertex(mesh_, e[0]);
  if (node.s >= 1.0) return SurfacePoint::atVertex(mesh_, e[1]);
  return SurfacePoint::onEdge(mesh_, e[0], e[1], node.s);
}

// A seed that is a vertex is that vertex's node; any other point becomes free node `slot`.
int PathRefiner::nodeOfPoint(const SurfacePoint& p, int slot) {
  if (p.triangle < 0 || p.triangle >= mesh_.triangleCount())
    throw InvalidArgument("refine: a seed point has no triangle");
  if (const auto v = p.vertex(mesh_)) return localVertex(*v);
  free_[slot] = p;
  freeTriangle_[slot] = p.triangle;
  freeUsed_[slot] = true;
  return freeId(slot);
}

// The edge path as a chain of nodes (joined to surface-point seeds by a piece in their
// triangle), each piece in a band triangle holding it.
void PathRefiner::edgePathNodes(std::span<const VertexId> path, int source, int target,
                                std::vector<Node>& nodes, std::vector<int>& tris) const {
  nodes.clear();
  tris.clear();
  if (nodeOfId(source).kind == 2) {
    nodes.push_back(nodeOfId(source));
    tris.push_back(localTriangle(freeTriangle_[0]));
  }
  for (size_t i = 0; i < path.size(); ++i) {
    nodes.push_back({0, localVertex(path[i]), 0.0});
    if (i + 1 < path.size())
      tris.push_back(edgeTris_[edgeTriOffsets_[localEdge(path[i], path[i + 1])]]);
  }
  if (nodeOfId(target).kind == 2) {
    tris.push_back(localTriangle(freeTriangle_[1]));
    nodes.push_back(nodeOfId(target));
  }
}

// Straighten, then leave vertices the curve passes through while a round lowers the cost.
double PathRefiner::straightenWithRounds(std::vector<Node>& nodes, std::vector<int>& tris,
                                         int& sweeps) {
  double cost = straighten(nodes, tris, sweeps);
  for (int round = 0; round < options_.maxRounds; ++round) {
    std::vector<Node> trialNodes = nodes;
    std::vector<int> trialTris = tris;
    if (!releaseVertices(trialNodes, trialTris)) break;
    const double next = straighten(trialNodes, trialTris, sweeps);
    if (!(next < cost)) break;
    const bool small = cost - next < options_.roundTolerance * cost && round > 0;
    nodes = std::move(trialNodes);
    tris = std::move(trialTris);
    cost = next;
    if (small) break;
  }
  return cost;
}

RefinedCurve PathRefiner::refine(std::span<const VertexId> path, const SurfacePoint& start,
                                 const SurfacePoint& end) {
  if (path.empty()) throw InvalidArgument("refine: empty path");
  for (VertexId v : path)
    if (v < 0 || v >= mesh_.vertexCount())
      throw InvalidArgument("refine: vertex " + std::to_string(v) + " out of range");
  buildBand(path, start, end);
  freeUsed_[0] = freeUsed_[1] = false;
  const int source = nodeOfPoint(start, 0);
  const int target = nodeOfPoint(end, 1);
  if (source < 0 || target < 0) throw InvalidArgument("refine: a seed lies off the band");

  RefinedCurve out;
  std::vector<Node> edgeNodes;
  std::vector<int> edgeTris;
  edgePathNodes(path, source, target, edgeNodes, edgeTris);
  out.edgePathCost = pathCost(edgeNodes, edgeTris);

  std::vector<int> tris;
  const std::vector<int> ids = shortestNodePath(source, target, tris);
  if (ids.empty()) throw InvalidArgument("refine: the seeds are not connected in the band");
  std::vector<Node> nodes;
  for (int id : ids) nodes.push_back(nodeOfId(id));
  out.graphCost = dist_[target];
  out.cost = pathCost(nodes, tris);
  if (options_.mode == RefineMode::Feature) {
    out.cost = straightenWithRounds(nodes, tris, out.sweeps);
    // The search ran on the midpoint rule: should its path, straightened, still cost more
    // than the edge path under the straightening's rule, straighten the edge path instead.
    if (out.cost > out.edgePathCost) {
      const double cost = straightenWithRounds(edgeNodes, edgeTris, out.sweeps);
      if (cost < out.cost) {
        nodes = std::move(edgeNodes);
        out.cost = cost;
      }
    }
  }
  out.points.push_back(surfacePointOf(nodes.front()));
  for (size_t i = 1; i < nodes.size(); ++i) {
    SurfacePoint p = surfacePointOf(nodes[i]);
    if ((p.position - out.points.back().position).squaredNorm() == 0.0 && i + 1 < nodes.size())
      continue;  // a crossing slid onto the vertex before it
    out.points.push_back(p);
  }
  out.points.front() = start.vertex(mesh_) ? out.points.front() : start;
  out.points.back() = end.vertex(mesh_) ? out.points.back() : end;
  for (const SurfacePoint& p : out.points) {
    const auto v = p.vertex(mesh_);
    out.meshVertex.push_back(v ? *v : -1);
  }
  for (size_t i = 1; i < out.points.size(); ++i)
    out.length += (out.points[i].position - out.points[i - 1].position).norm();
  out.seedPositions = {0, static_cast<int>(out.points.size()) - 1};
  return out;
}

double PathRefiner::curveCost(const std::vector<SurfacePoint>& points) {
  // First the triangle of every piece, then one batch fill (the density shares each vertex's
  // g and gradient between the triangles), then the pieces' integrals.
  struct Piece {
    int triangle;
    Eigen::Vector3d a, b;
  };
  std::vector<Piece> pieces;
  pieces.reserve(points.size());
  for (size_t i = 1; i < points.size(); ++i) {
    const SurfacePoint &a = points[i - 1], &b = points[i];
    // The two points share a triangle: express both in one of theirs.
    auto baryOf = [&](const SurfacePoint& q, int t) -> std::optional<Eigen::Vector3d> {
      if (q.triangle == t) return q.barycentric;
      const Triangle& tri = mesh_.triangle(t);
      const Triangle& own = mesh_.triangle(q.triangle);
      Eigen::Vector3d out = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) {
        if (q.barycentric[c] == 0.0) continue;
        const auto it = std::find(tri.begin(), tri.end(), own[c]);
        if (it == tri.end()) return std::nullopt;
        out[it - tri.begin()] = q.barycentric[c];
      }
      return out;
    };
    // Their own triangles first; points on a shared edge or vertex named by different
    // triangles: any triangle around a's corners holding both.
    std::vector<int> candidates{a.triangle, b.triangle};
    for (int c = 0; c < 3; ++c)
      for (int t : mesh_.ringFaces(mesh_.triangle(a.triangle)[c])) candidates.push_back(t);
    bool done = false;
    for (int t : candidates) {
      const auto ba = baryOf(a, t), bb = baryOf(b, t);
      if (!ba || !bb) continue;
      pieces.push_back({t, *ba, *bb});
      done = true;
      break;
    }
    if (!done) throw InvalidArgument("curveCost: consecutive points share no triangle");
  }
  std::vector<int> triangles;
  triangles.reserve(pieces.size());
  for (const Piece& piece : pieces) triangles.push_back(piece.triangle);
  std::sort(triangles.begin(), triangles.end());
  triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  std::vector<DensityPatch> patches(triangles.size());
  density_.fill(triangles, patches);
  double cost = 0.0;
  for (const Piece& piece : pieces) {
    const size_t k =
        std::lower_bound(triangles.begin(), triangles.end(), piece.triangle) - triangles.begin();
    cost += pieceCost(density_, patches[k], piece.a, piece.b, inverseL_);
  }
  return cost;
}

RefinedCurve refineFeature(const Mesh& mesh, const CostDensity& density,
                           const std::vector<std::vector<VertexId>>& segments,
                           const std::vector<SurfacePoint>& seeds, bool closed,
                           const RefineOptions& options) {
  const size_t expected = closed ? segments.size() : segments.size() + 1;
  if (seeds.size() != expected)
    throw InvalidArgument("refineFeature: " + std::to_string(seeds.size()) + " seeds for " +
                          std::to_string(segments.size()) + " segments");
  PathRefiner refiner(mesh, density, options);
  RefinedCurve out;
  out.closed = closed;
  for (size_t i = 0; i < segments.size(); ++i) {
    const SurfacePoint& a = seeds[i];
    const SurfacePoint& b = seeds[(i + 1) % seeds.size()];
    RefinedCurve piece = refiner.refine(segments[i], a, b);
    const size_t skip = out.points.empty() ? 0 : 1;  // the joint is the previous piece's end
    if (out.points.empty()) out.seedPositions.push_back(0);
    out.points.insert(out.points.end(), piece.points.begin() + skip, piece.points.end());
    out.meshVertex.insert(out.meshVertex.end(), piece.meshVertex.begin() + skip,
                          piece.meshVertex.end());
    out.seedPositions.push_back(static_cast<int>(out.points.size()) - 1);
    out.cost += piece.cost;
    out.graphCost += piece.graphCost;
    out.edgePathCost += piece.edgePathCost;
    out.length += piece.length;
    out.sweeps = std::max(out.sweeps, piece.sweeps);
  }
  // A closed curve ends on its first seed again; that last joint is not a second seed.
  if (closed && out.seedPositions.size() > 1) out.seedPositions.pop_back();
  return out;
}

}  // namespace meshwire::core
