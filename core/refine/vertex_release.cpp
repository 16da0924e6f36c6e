// Leaving vertices (ALGORITHMS.md section 8, step 4): a curve through a vertex may leave it
// through the fan between its two pieces; folds are removed before straightening again.
#include <algorithm>
#include <cmath>

#include "core/refine/path_refiner.h"

namespace meshwire::core {

// A curve through a vertex V (the graph path's, or a crossing slid to an edge end) can only
// leave V through the fan of triangles between the two pieces meeting there. On the side of
// the smaller angle (where a straighter curve would pass), each spoke of that fan gets a
// crossing just beside V, and the pieces run through the fan's triangles; straightening then
// moves them off V if that is cheaper, or back onto it.
bool PathRefiner::releaseVertices(std::vector<Node>& nodes, std::vector<int>& tris) {
  bool changed = false;
  // The descent approaches a minimum on an edge end without reaching it exactly: within
  // kAtEnd of an end a crossing is there (a crossing released just beside a vertex that did
  // not move away counts as back on it).
  constexpr double kAtEnd = 1e-5, nudge = 1e-6;
  for (Node& x : nodes)
    if (x.kind == 1) {
      if (x.s > 0.0 && x.s < kAtEnd) x.s = 0.0, changed = true;
      if (x.s < 1.0 && x.s > 1.0 - kAtEnd) x.s = 1.0, changed = true;
    }
  // Crossings slid onto an edge end are that vertex; a run of them at one vertex is one node
  // (entered by the run's first piece, left by its last).
  {
    std::vector<Node> merged{nodes.front()};
    std::vector<int> mergedTris;
    auto vertexOf = [&](const Node& x) -> int {
      if (x.kind == 0) return vertices_[x.index];
      if (x.kind == 1 && x.s <= 0.0) return edges_[x.index][0];
      if (x.kind == 1 && x.s >= 1.0) return edges_[x.index][1];
      return -1;
    };
    for (size_t i = 1; i < nodes.size(); ++i) {
      const int v = vertexOf(nodes[i]);
      if (i + 1 < nodes.size() && v >= 0 && v == vertexOf(merged.back()) && merged.size() > 1) {
        changed = true;  // drop nodes[i]: the piece leaving it becomes the run's last piece
        continue;
      }
      mergedTris.push_back(tris[i - 1]);
      merged.push_back(nodes[i]);
    }
    // The piece leaving a run is the one after its last node: fix the triangle list so each
    // piece's triangle holds both of its nodes.
    for (size_t i = 0; i + 1 < merged.size(); ++i) {
      const int lt = mergedTris[i];
      const Triangle& tri = mesh_.triangle(triangles_[lt]);
      auto holds = [&](const Node& x) {
        const SurfacePoint p = surfacePointOf(x);
        if (x.kind == 2) return p.triangle == triangles_[lt];
        const auto v = p.vertex(mesh_);
        if (v) return std::find(tri.begin(), tri.end(), *v) != tri.end();
        const auto& e = edges_[x.index];
        return std::find(tri.begin(), tri.end(), e[0]) != tri.end() &&
               std::find(tri.begin(), tri.end(), e[1]) != tri.end();
      };
      if (holds(merged[i]) && holds(merged[i + 1])) continue;
      // Search the original pieces for a triangle holding both (the run's last piece).
      bool found = false;
      for (int t : tris)
        if (!found) {
          mergedTris[i] = t;
          found = holds(merged[i]) && holds(merged[i + 1]);
        }
      if (!found) return false;
    }
    nodes = std::move(merged);
    tris = std::move(mergedTris);
  }
  // Folds: a curve that touches a triangle's side and turns back into the same triangle, or
  // enters a neighbour along an edge and returns, gains nothing from the detour for a density
  // without local minima inside the triangle, and its zero-length pieces stall the descent.
  for (bool folded = true; folded;) {
    folded = false;
    for (size_t i = 1; i + 1 < nodes.size(); ++i) {
      if (tris[i - 1] == tris[i]) {
        const int lt = tris[i];
        if (piece(lt, nodes[i - 1], nodes[i + 1]) <=
            piece(lt, nodes[i - 1], nodes[i]) + piece(lt, nodes[i], nodes[i + 1])) {
          nodes.erase(nodes.begin() + static_cast<long>(i));
          tris.erase(tris.begin() + static_cast<long>(i));
          folded = changed = true;
          break;
        }
      }
      if (i + 2 < nodes.size() && nodes[i].kind == 1 && nodes[i + 1].kind == 1 &&
          nodes[i].index == nodes[i + 1].index && tris[i - 1] == tris[i + 1]) {
        // In through edge e and straight back out through e: one crossing of e instead.
        nodes[i].s = 0.5 * (nodes[i].s + nodes[i + 1].s);
        nodes.erase(nodes.begin() + static_cast<long>(i + 1));
        tris.erase(tris.begin() + static_cast<long>(i));
        folded = changed = true;
        break;
      }
    }
  }
  std::vector<Node> outNodes{nodes.front()};
  std::vector<int> outTris;
  for (size_t i = 1; i < nodes.size(); ++i) {
    Node node = nodes[i];
    const bool interior = i + 1 < nodes.size();
    if (interior && node.kind == 1 && (node.s <= 0.0 || node.s >= 1.0))
      node = {0, localVertex(edges_[node.index][node.s <= 0.0 ? 0 : 1]), 0.0};
    if (!interior || node.kind != 0) {
      outTris.push_back(tris[i - 1]);
      outNodes.push_back(nodes[i]);
      continue;
    }
    const VertexId v = vertices_[node.index];
    const int t1 = triangles_[tris[i - 1]], t2 = triangles_[tris[i]];
    const auto ring = mesh_.ringFaces(v);
    const int m = static_cast<int>(ring.size());
    const int ia = static_cast<int>(std::find(ring.begin(), ring.end(), t1) - ring.begin());
    const int ib = static_cast<int>(std::find(ring.begin(), ring.end(), t2) - ring.begin());
    std::vector<int> best;  // fan faces from t1 to t2 on the chosen side
    double bestAngle = 1e300;
    if (ia < m && ib < m && ia != ib) {
      const Vec3 pv = mesh_.point(v);
      const Vec3 before = surfacePointOf(nodes[i - 1]).position - pv;
      const Vec3 after = surfacePointOf(nodes[i + 1]).position - pv;
      for (int dir : {1, -1}) {
        std::vector<int> faces{ring[ia]};
        bool ok = true;
        for (int f = ia; f != ib;) {
          const int link = dir > 0 ? f : (f - 1 + m) % m;
          const int next = (f + dir + m) % m;
          if (!mesh_.ringFaceLinked(v, link)) {
            ok = false;
            break;
          }
          ensureTriangle(ring[next]);
          faces.push_back(ring[next]);
          f = next;
        }
        if (!ok) continue;
        // Angle swept at V from `before` to `after` through these faces.
        auto angle = [](const Vec3& a, const Vec3& b) {
          return std::atan2(a.cross(b).norm(), a.dot(b));
        };
        std::vector<Vec3> spokes;
        for (size_t f = 0; f + 1 < faces.size(); ++f) {
          const Triangle &x = mesh_.triangle(faces[f]), &y = mesh_.triangle(faces[f + 1]);
          for (VertexId w : x)
            if (w != v && std::find(y.begin(), y.end(), w) != y.end())
              spokes.push_back(mesh_.point(w) - pv);
        }
        if (spokes.size() + 1 != faces.size()) continue;
        double sum = angle(before, spokes.front()) + angle(spokes.back(), after);
        for (size_t s = 0; s + 1 < spokes.size(); ++s) sum += angle(spokes[s], spokes[s + 1]);
        if (sum < bestAngle) bestAngle = sum, best = faces;
      }
    } else if (ia < m && ia == ib) {
      // Both pieces in one triangle: the straight piece inside it is a candidate.
      const int lt = tris[i - 1];
      if (piece(lt, nodes[i - 1], nodes[i + 1]) <
          piece(lt, nodes[i - 1], node) + piece(lt, node, nodes[i + 1])) {
        changed = true;
        continue;  // drop V; the next piece starts from the previous node in that triangle
      }
    }
    if (best.size() < 2 || bestAngle >= M_PI - 1e-9) {
      outTris.push_back(tris[i - 1]);
      outNodes.push_back(nodes[i]);
      continue;
    }
    outTris.push_back(tris[i - 1]);
    for (size_t f = 0; f + 1 < best.size(); ++f) {
      const Triangle &x = mesh_.triangle(best[f]), &y = mesh_.triangle(best[f + 1]);
      for (VertexId w : x) {
        if (w == v || std::find(y.begin(), y.end(), w) == y.end()) continue;
        const int e = localEdge(v, w);
        outNodes.push_back({1, e, edges_[e][0] == v ? nudge : 1.0 - nudge});
        // The piece to the next crossing; the last one's piece is tris[i] (the fan's end).
        if (f + 2 < best.size()) outTris.push_back(localTriangle(best[f + 1]));
      }
    }
    changed = true;
  }
  nodes = std::move(outNodes);
  tris = std::move(outTris);
  return changed;
}

}  // namespace meshwire::core
