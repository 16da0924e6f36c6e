// Splits the triangles a closed surface curve passes through along its pieces (each touched
// triangle's boundary polygon cut by the curve, then ear-clipped) and flood-fills one side.
#include "core/region/curve_cut.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

constexpr double kZero = 1e-12;  // a barycentric weight this small is on the opposite side

using Point2 = Eigen::Vector2d;

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Ear clipping of a simple polygon given counter-clockwise; appends triangles of node ids.
// Collinear runs (points inserted along a side) are kept: only ears of positive area that
// hold no other polygon point (boundary included) are cut.
void earClip(std::vector<int> poly, const std::map<int, Point2>& at,
             std::vector<std::array<int, 3>>& out) {
  while (poly.size() > 3) {
    const int m = static_cast<int>(poly.size());
    int best = -1;
    double bestArea = -1.0;
    for (int i = 0; i < m; ++i) {
      const int a = poly[(i + m - 1) % m], b = poly[i], c = poly[(i + 1) % m];
      const double area = cross(at.at(a), at.at(b), at.at(c));
      if (area <= kZero) continue;
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        const int p = poly[j];
        if (p == a || p == b || p == c) continue;
        const Point2& q = at.at(p);
        empty = !(cross(at.at(a), at.at(b), q) >= -kZero &&
                  cross(at.at(b), at.at(c), q) >= -kZero && cross(at.at(c), at.at(a), q) >= -kZero);
      }
      if (empty) {
        best = i;
        break;
      }
      if (area > bestArea) bestArea = area, best = i;  // no clean ear: the largest one
    }
    if (best < 0) return;  // all collinear: nothing of positive area is left
    out.push_back({poly[(best + m - 1) % m], poly[best], poly[(best + 1) % m]});
    poly.erase(poly.begin() + best);
  }
  if (poly.size() == 3 && cross(at.at(poly[0]), at.at(poly[1]), at.at(poly[2])) > kZero)
    out.push_back({poly[0], poly[1], poly[2]});
}

bool holdsVertex(const Triangle& t, VertexId v) { return t[0] == v || t[1] == v || t[2] == v; }

}  // namespace

CurveCutResult cutAlongCurve(const Mesh& mesh, const std::vector<SurfacePoint>& closedCurve,
                             int inside) {
  if (inside < 0 || inside >= mesh.triangleCount())
    throw InvalidArgument("cutAlongCurve: inside triangle " + std::to_string(inside) +
                          " out of range");
  for (const SurfacePoint& p : closedCurve)
    if (p.triangle < 0 || p.triangle >= mesh.triangleCount())
      throw InvalidArgument("cutAlongCurve: a curve point's triangle " +
                            std::to_string(p.triangle) + " is out of range");
  std::vector<SurfacePoint> curve = closedCurve;
  if (curve.size() >= 2 && (curve.front().position - curve.back().position).norm() == 0.0)
    curve.pop_back();
  CurveCutResult result;
  if (curve.size() < 3) {
    result.error = "a closed curve needs at least 3 points to cut the mesh";
    return result;
  }
  // Start on an edge or a vertex, so that the pieces through a point inside a triangle are
  // consecutive (the chains below) also where the curve closes.
  const auto onSide = std::find_if(curve.begin(), curve.end(), [](const SurfacePoint& p) {
    return (p.barycentric.array() <= kZero).any();
  });
  if (onSide == curve.end()) {
    result.error = "the closed curve lies inside one triangle";
    return result;
  }
  std::rotate(curve.begin(), onSide, curve.end());

  // Nodes: mesh vertices keep their ids; curve points off them become new vertices, one per
  // point of an edge (shared by both triangles of that edge) or inside a triangle.
  std::vector<Vec3> positions(mesh.points().begin(), mesh.points().end());
  std::map<std::pair<VertexId, VertexId>, std::vector<std::pair<double, int>>> onEdge;
  std::map<int, std::vector<int>> inTriangle;
  std::vector<int> node(curve.size());
  for (size_t i = 0; i < curve.size(); ++i) {
    const SurfacePoint& p = curve[i];
    const Triangle& t = mesh.triangle(p.triangle);
    std::vector<int> corners;
    for (int k = 0; k < 3; ++k)
      if (p.barycentric[k] > kZero) corners.push_back(k);
    if (corners.size() == 1) {
      node[i] = t[corners[0]];
    } else if (corners.size() == 2) {
      VertexId a = t[corners[0]], b = t[corners[1]];
      double s =
          p.barycentric[corners[1]] / (p.barycentric[corners[0]] + p.barycentric[corners[1]]);
      if (a > b) std::swap(a, b), s = 1.0 - s;
      auto& list = onEdge[{a, b}];
      const auto same = std::find_if(list.begin(), list.end(),
                                     [&](const auto& e) { return std::abs(e.first - s) < kZero; });
      if (same != list.end()) {
        node[i] = same->second;
      } else {
        node[i] = static_cast<int>(positions.size());
        positions.push_back(p.position);
        list.push_back({s, node[i]});
      }
    } else {
      node[i] = static_cast<int>(positions.size());
      positions.push_back(p.position);
      inTriangle[p.triangle].push_back(node[i]);
    }
  }
  for (auto& [edge, list] : onEdge) std::sort(list.begin(), list.end());

  // Each piece of the curve in a triangle holding both its ends.
  auto holds = [&](const SurfacePoint& p, int f) {
    if (p.triangle == f) return true;
    const Triangle& t = mesh.triangle(f);
    const Triangle& own = mesh.triangle(p.triangle);
    for (int k = 0; k < 3; ++k)
      if (p.barycentric[k] > kZero && !holdsVertex(t, own[k])) return false;
    return true;
  };
  std::map<int, std::vector<std::pair<int, int>>> pieces;  // triangle -> node pairs in order
  std::set<std::pair<int, int>> cut;                       // the curve's pieces, undirected
  for (size_t i = 0; i < curve.size(); ++i) {
    const size_t j = (i + 1) % curve.size();
    if (node[i] == node[j]) continue;
    std::vector<int> candidates{curve[i].triangle, curve[j].triangle};
    for (VertexId v : mesh.triangle(curve[i].triangle))
      for (int f : mesh.ringFaces(v)) candidates.push_back(f);
    const auto f = std::find_if(candidates.begin(), candidates.end(),
                                [&](int c) { return holds(curve[i], c) && holds(curve[j], c); });
    if (f == candidates.end())
      throw InvalidArgument("cutAlongCurve: curve points " + std::to_string(i) + " and " +
                            std::to_string(j) + " share no triangle");
    pieces[*f].push_back({node[i], node[j]});
    cut.insert(std::minmax(node[i], node[j]));
  }

  // Split every triangle the curve touches (a piece inside it or a node on one of its sides).
  std::set<int> touched;
  for (const auto& [f, list] : pieces) touched.insert(f);
  for (const auto& [edge, list] : onEdge)
    for (int f : mesh.ringFaces(edge.first))
      if (holdsVertex(mesh.triangle(f), edge.second)) touched.insert(f);
  if (touched.count(inside)) {
    result.error = "the inside triangle " + std::to_string(inside) + " lies on the curve";
    return result;
  }
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> source;
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangle(f);
    if (!touched.count(f)) {
      triangles.push_back({t[0], t[1], t[2]});
      source.push_back(f);
      continue;
    }
    // The boundary polygon in the triangle's barycentric plane (corner k at its unit point),
    // counter-clockwise like the triangle, with the nodes on its sides in order.
    std::map<int, Point2> at;
    const Point2 corner[3] = {{0, 0}, {1, 0}, {0, 1}};
    std::vector<int> polygon;
    for (int k = 0; k < 3; ++k) {
      const VertexId a = t[k], b = t[(k + 1) % 3];
      at[a] = corner[k];
      polygon.push_back(a);
      const auto it = onEdge.find(std::minmax(a, b));
      if (it == onEdge.end()) continue;
      std::vector<std::pair<double, int>> along = it->second;  // s from the lower id
      if (a > b)
        for (auto& e : along) e.first = 1.0 - e.first;
      std::sort(along.begin(), along.end());
      for (const auto& [s, n] : along) {
        at[n] = (1.0 - s) * corner[k] + s * corner[(k + 1) % 3];
        polygon.push_back(n);
      }
    }
    if (const auto it = inTriangle.find(f); it != inTriangle.end())
      for (int n : it->second) {
        const size_t i = std::find(node.begin(), node.end(), n) - node.begin();
        at[n] = Point2(curve[i].barycentric[1], curve[i].barycentric[2]);
      }
    // Chains: consecutive pieces joined at points inside the triangle; each chain runs from
    // one side to another and splits the polygon holding both its ends in two.
    std::vector<std::vector<int>> polygons{polygon};
    std::vector<std::vector<int>> chains;
    for (const auto& [u, v] : pieces[f]) {
      if (!chains.empty() && chains.back().back() == u && inTriangle.count(f) &&
          std::count(inTriangle[f].begin(), inTriangle[f].end(), u))
        chains.back().push_back(v);
      else
        chains.push_back({u, v});
    }
    for (const std::vector<int>& chain : chains) {
      const int u = chain.front(), v = chain.back();
      for (size_t p = 0; p < polygons.size(); ++p) {
        const std::vector<int>& poly = polygons[p];
        const auto iu = std::find(poly.begin(), poly.end(), u),
                   iv = std::find(poly.begin(), poly.end(), v);
        if (iu == poly.end() || iv == poly.end()) continue;
        const int m = static_cast<int>(poly.size());
        const int a = static_cast<int>(iu - poly.begin()), b = static_cast<int>(iv - poly.begin());
        if (chain.size() == 2 && ((a + 1) % m == b || (b + 1) % m == a)) break;  // along a side
        std::vector<int> first, second;
        for (int k = a; k != b; k = (k + 1) % m) first.push_back(poly[k]);
        first.push_back(poly[b]);
        for (size_t c = chain.size() - 2; c >= 1; --c) first.push_back(chain[c]);
        for (int k = b; k != a; k = (k + 1) % m) second.push_back(poly[k]);
        second.push_back(poly[a]);
        for (size_t c = 1; c + 1 < chain.size(); ++c) second.push_back(chain[c]);
        polygons[p] = std::move(first);
        polygons.push_back(std::move(second));
        break;
      }
    }
    for (const std::vector<int>& poly : polygons) {
      earClip(poly, at, triangles);
      source.resize(triangles.size(), f);
    }
  }

  // Flood from the inside triangle across every side that is not a piece of the curve.
  std::map<std::pair<int, int>, std::vector<int>> sides;
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      sides[std::minmax(triangles[i][k], triangles[i][(k + 1) % 3])].push_back(static_cast<int>(i));
  const int start =
      static_cast<int>(std::find(source.begin(), source.end(), inside) - source.begin());
  std::vector<uint8_t> in(triangles.size(), 0);
  std::vector<int> stack{start};
  in[start] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const auto side = std::minmax(triangles[i][k], triangles[i][(k + 1) % 3]);
      if (cut.count(side)) continue;
      for (int j : sides[side])
        if (!in[j]) in[j] = 1, stack.push_back(j);
    }
  }
  for (const auto& side : cut) {
    const auto it = sides.find(side);
    if (it == sides.end()) continue;
    int count = 0;
    for (int j : it->second) count += in[j];
    if (count > 1) {
      result.error = "the closed curve does not separate the mesh (the region reaches both sides)";
      return result;
    }
  }
  std::vector<int> compact(positions.size(), -1);
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (!in[i]) continue;
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      int& c = compact[triangles[i][k]];
      if (c < 0) {
        c = static_cast<int>(result.geometry.points.size());
        result.geometry.points.push_back(positions[triangles[i][k]]);
        // Nodes below vertexCount are the mesh's own vertices; the rest are curve points.
        result.sourceVertex.push_back(triangles[i][k] < mesh.vertexCount() ? triangles[i][k] : -1);
      }
      tri[k] = c;
    }
    result.geometry.triangles.push_back(tri);
    result.sourceTriangle.push_back(source[i]);
  }
  return result;
}

}  // namespace meshwire::core
