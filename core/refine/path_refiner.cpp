// The band, its Steiner graph (nodes decoded from ids, pieces costed as they are relaxed, so
// nothing per graph edge is stored), Dijkstra in it and the straightening by Brent's method.
#include "core/refine/path_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

uint64_t edgeKey(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// Brent's minimisation (golden section with parabolic steps) of f on [lo, hi], starting at x.
template <typename F>
double brentMinimise(F&& f, double lo, double hi, double x, double fx, double tol) {
  constexpr double kGold = 0.3819660112501051;
  double a = lo, b = hi, v = x, w = x, fv = fx, fw = fx, d = 0.0, e = 0.0;
  for (int iter = 0; iter < 60; ++iter) {
    const double m = 0.5 * (a + b);
    const double tol1 = tol + 1e-12 * std::abs(x), tol2 = 2.0 * tol1;
    if (std::abs(x - m) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol1) {
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double eTemp = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * eTemp) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = x < m ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = x >= m ? a - x : b - x;
      d = kGold * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const double fu = f(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

}  // namespace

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

int PathRefiner::localVertex(VertexId v) const {
  const auto it = vertexIndex_.find(v);
  return it == vertexIndex_.end() ? -1 : it->second;
}

int PathRefiner::localTriangle(int t) const {
  const auto it = triangleIndex_.find(t);
  return it == triangleIndex_.end() ? -1 : it->second;
}

int PathRefiner::addTriangle(int t) {
  const auto [it, inserted] = triangleIndex_.try_emplace(t, static_cast<int>(triangles_.size()));
  if (inserted) triangles_.push_back(t);
  return it->second;
}

void PathRefiner::buildBand(std::span<const VertexId> path, const SurfacePoint& start,
                            const SurfacePoint& end) {
  triangles_.clear();
  triangleIndex_.clear();
  vertices_.clear();
  vertexIndex_.clear();
  edges_.clear();
  edgeIndex_.clear();
  triangleEdges_.clear();
  // The feature may run up to about an edge beside the graph path: every triangle touching
  // a path vertex (and, with more rings, touching those triangles' vertices).
  for (VertexId v : path)
    for (int f : mesh_.ringFaces(v)) addTriangle(f);
  for (int ring = 1; ring < options_.bandRings; ++ring) {
    const size_t count = triangles_.size();
    for (size_t i = 0; i < count; ++i)
      for (VertexId v : mesh_.triangle(triangles_[i]))
        for (int f : mesh_.ringFaces(v)) addTriangle(f);
  }
  for (const SurfacePoint* p : {&start, &end})
    if (p->triangle >= 0) addTriangle(p->triangle);

  const int nt = static_cast<int>(triangles_.size());
  triangleEdges_.resize(nt);
  for (int lt = 0; lt < nt; ++lt) {
    const Triangle& tri = mesh_.triangle(triangles_[lt]);
    for (int k = 0; k < 3; ++k) {
      if (vertexIndex_.try_emplace(tri[k], static_cast<int>(vertices_.size())).second)
        vertices_.push_back(tri[k]);
      const VertexId a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
      const auto [it, inserted] =
          edgeIndex_.try_emplace(edgeKey(a, b), static_cast<int>(edges_.size()));
      if (inserted) edges_.push_back({std::min(a, b), std::max(a, b)});
      triangleEdges_[lt][k] = it->second;
    }
  }
  // CSR incidences: vertex -> band triangles, edge -> band triangles.
  const int nv = static_cast<int>(vertices_.size()), ne = static_cast<int>(edges_.size());
  vertexTriOffsets_.assign(nv + 1, 0);
  edgeTriOffsets_.assign(ne + 1, 0);
  for (int lt = 0; lt < nt; ++lt)
    for (int k = 0; k < 3; ++k) {
      ++vertexTriOffsets_[vertexIndex_[mesh_.triangle(triangles_[lt])[k]] + 1];
      ++edgeTriOffsets_[triangleEdges_[lt][k] + 1];
    }
  for (int i = 0; i < nv; ++i) vertexTriOffsets_[i + 1] += vertexTriOffsets_[i];
  for (int i = 0; i < ne; ++i) edgeTriOffsets_[i + 1] += edgeTriOffsets_[i];
  vertexTris_.resize(vertexTriOffsets_[nv]);
  edgeTris_.resize(edgeTriOffsets_[ne]);
  std::vector<int> vFill(vertexTriOffsets_.begin(), vertexTriOffsets_.end() - 1);
  std::vector<int> eFill(edgeTriOffsets_.begin(), edgeTriOffsets_.end() - 1);
  for (int lt = 0; lt < nt; ++lt)
    for (int k = 0; k < 3; ++k) {
      vertexTris_[vFill[vertexIndex_[mesh_.triangle(triangles_[lt])[k]]]++] = lt;
      edgeTris_[eFill[triangleEdges_[lt][k]]++] = lt;
    }
  patches_.resize(nt);
  patchReady_.assign(nt, 0);
}

// After the graph search the straightening may leave the band through a vertex's fan: the
// band grows by those triangles (the incidence lists serve the search only and stay as built).
int PathRefiner::ensureTriangle(int t) {
  const int existing = localTriangle(t);
  if (existing >= 0) return existing;
  const int lt = addTriangle(t);
  const Triangle& tri = mesh_.triangle(t);
  std::array<int, 3> local{};
  for (int k = 0; k < 3; ++k) {
    if (vertexIndex_.try_emplace(tri[k], static_cast<int>(vertices_.size())).second)
      vertices_.push_back(tri[k]);
    const VertexId a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
    const auto [it, inserted] =
        edgeIndex_.try_emplace(edgeKey(a, b), static_cast<int>(edges_.size()));
    if (inserted) edges_.push_back({std::min(a, b), std::max(a, b)});
    local[k] = it->second;
  }
  triangleEdges_.push_back(local);
  patches_.emplace_back();
  patchReady_.push_back(0);
  return lt;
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
  const int nv = static_cast<int>(vertices_.size());
  const int ns = static_cast<int>(edges_.size()) * options_.steinerPoints;
  return nv + ns + slot;
}

std::vector<int> PathRefiner::shortestNodePath(int source, int target,
                                               std::vector<int>& pieceTriangles) {
  const int k = options_.steinerPoints;
  const int nv = static_cast<int>(vertices_.size());
  const int ns = static_cast<int>(edges_.size()) * k;
  const int n = nv + ns + 2;
  auto decode = [&](int id) -> Node {
    if (id < nv) return {0, id, 0.0};
    if (id < nv + ns) {
      const int j = (id - nv) % k;
      return {1, (id - nv) / k, static_cast<double>(j + 1) / (k + 1)};
    }
    return {2, id - nv - ns, 0.0};
  };
  dist_.assign(n, std::numeric_limits<double>::infinity());
  parent_.assign(n, -1);
  parentTri_.assign(n, -1);
  done_.assign(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  dist_[source] = 0.0;
  heap.push({0.0, source});
  std::vector<int> trianglesOf, others;
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (done_[u]) continue;
    done_[u] = 1;
    if (u == target) break;
    const Node nu = decode(u);
    trianglesOf.clear();
    if (nu.kind == 0) {
      trianglesOf.assign(vertexTris_.begin() + vertexTriOffsets_[nu.index],
                         vertexTris_.begin() + vertexTriOffsets_[nu.index + 1]);
    } else if (nu.kind == 1) {
      trianglesOf.assign(edgeTris_.begin() + edgeTriOffsets_[nu.index],
                         edgeTris_.begin() + edgeTriOffsets_[nu.index + 1]);
    } else {
      trianglesOf.push_back(localTriangle(freeTriangle_[nu.index]));
    }
    for (int lt : trianglesOf) {
      others.clear();
      const Triangle& tri = mesh_.triangle(triangles_[lt]);
      for (int c = 0; c < 3; ++c) {
        others.push_back(vertexIndex_[tri[c]]);
        const int e = triangleEdges_[lt][c];
        for (int j = 0; j < k; ++j) others.push_back(nv + e * k + j);
      }
      for (int slot = 0; slot < 2; ++slot)
        if (freeUsed_[slot] && freeTriangle_[slot] == triangles_[lt])
          others.push_back(nv + ns + slot);
      const Eigen::Vector3d bu = baryIn(nu, lt);
      const DensityPatch& p = patch(lt);
      for (int w : others) {
        if (w == u || done_[w]) continue;
        const Eigen::Vector3d bw = baryIn(decode(w), lt);
        const double c =
            d + (options_.graphQuadrature == 1 ? pieceCostMidpoint(density_, p, bu, bw, inverseL_)
                                               : pieceCost(density_, p, bu, bw, inverseL_));
        if (c < dist_[w]) {
          dist_[w] = c;
          parent_[w] = u;
          parentTri_[w] = lt;
          heap.push({c, w});
        }
      }
    }
  }
  std::vector<int> ids;
  if (!done_[target]) return ids;
  for (int x = target; x >= 0; x = parent_[x]) ids.push_back(x);
  std::reverse(ids.begin(), ids.end());
  pieceTriangles.clear();
  for (size_t i = 1; i < ids.size(); ++i) pieceTriangles.push_back(parentTri_[ids[i]]);
  return ids;
}

double PathRefiner::pathCost(const std::vector<Node>& nodes, const std::vector<int>& tris) {
  double c = 0.0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) c += piece(tris[i], nodes[i], nodes[i + 1]);
  return c;
}

// One projected Newton step on every crossing parameter at once. The cost is a sum of pieces
// each depending on at most two neighbouring parameters, so its Hessian is tridiagonal (central
// differences, step h) and the step costs O(n). Parameters at an edge end that the gradient
// pushes outward stay fixed; the Hessian is shifted until positive definite; a halving line
// search keeps every accepted step a descent.
double PathRefiner::newtonStep(std::vector<Node>& nodes, const std::vector<int>& tris,
                               double cost) {
  const int n = static_cast<int>(nodes.size());
  constexpr double h = 1e-5;
  std::vector<double> g(n, 0.0), diag(n, 0.0), off(n, 0.0);  // off[i]: coupling i, i + 1
  auto variable = [&](int i) { return i > 0 && i + 1 < n && nodes[i].kind == 1; };
  for (int i = 0; i + 1 < n; ++i) {
    Node a = nodes[i], b = nodes[i + 1];
    const bool va = variable(i), vb = variable(i + 1);
    if (!va && !vb) continue;
    const double a0 = a.s, b0 = b.s;
    auto f = [&](double da, double db) {
      a.s = a0 + da;
      b.s = b0 + db;
      return piece(tris[i], a, b);
    };
    const double f00 = f(0, 0);
    if (va) {
      const double fp = f(h, 0), fm = f(-h, 0);
      g[i] += (fp - fm) / (2 * h);
      diag[i] += (fp - 2 * f00 + fm) / (h * h);
    }
    if (vb) {
      const double fp = f(0, h), fm = f(0, -h);
      g[i + 1] += (fp - fm) / (2 * h);
      diag[i + 1] += (fp - 2 * f00 + fm) / (h * h);
    }
    if (va && vb) off[i] = (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4 * h * h);
  }
  std::vector<uint8_t> active(n, 0);
  double maxDiag = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!variable(i)) continue;
    const double x = nodes[i].s;
    active[i] = !((x <= 0.0 && g[i] > 0.0) || (x >= 1.0 && g[i] < 0.0));
    if (active[i]) maxDiag = std::max(maxDiag, std::abs(diag[i]));
  }
  if (maxDiag == 0.0) return cost;
  // Thomas algorithm on (H + mu I) d = -g over the active parameters. A parameter at an edge
  // end whose step points outward is fixed and the system solved again (two passes).
  std::vector<double> d(n, 0.0), c(n, 0.0), r(n, 0.0);
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(d.begin(), d.end(), 0.0);
    for (double mu = 0.0;; mu = mu == 0.0 ? 1e-10 * maxDiag : mu * 10.0) {
      if (mu > 1e6 * maxDiag) return cost;
      bool ok = true;
      double prevC = 0.0, prevR = 0.0;
      bool prevActive = false;
      for (int i = 0; i < n && ok; ++i) {
        if (!active[i]) {
          prevActive = false;
          continue;
        }
        const double lower = prevActive ? off[i - 1] : 0.0;
        const double pivot = diag[i] + mu - lower * prevC;
        if (!(pivot > 0.0)) ok = false;
        const double upper = i + 1 < n && active[i + 1] ? off[i] : 0.0;
        c[i] = upper / pivot;
        r[i] = (-g[i] - lower * prevR) / pivot;
        prevC = c[i], prevR = r[i], prevActive = true;
      }
      if (!ok) continue;
      for (int i = n - 1; i >= 0; --i)
        if (active[i]) d[i] = r[i] - (i + 1 < n && active[i + 1] ? c[i] * d[i + 1] : 0.0);
      break;
    }
    bool fixedMore = false;
    for (int i = 0; i < n; ++i) {
      if (!active[i]) continue;
      const double x = nodes[i].s;
      if ((x <= 1e-12 && d[i] < 0.0) || (x >= 1.0 - 1e-12 && d[i] > 0.0)) {
        active[i] = 0;
        fixedMore = true;
      }
    }
    if (!fixedMore) break;
  }
  std::vector<double> start(n);
  for (int i = 0; i < n; ++i) start[i] = nodes[i].s;
  for (double alpha = 1.0; alpha > 1e-6; alpha *= 0.5) {
    for (int i = 0; i < n; ++i)
      if (active[i]) nodes[i].s = std::clamp(start[i] + alpha * d[i], 0.0, 1.0);
    const double next = pathCost(nodes, tris);
    if (next < cost) return next;
  }
  for (int i = 0; i < n; ++i) nodes[i].s = start[i];
  return cost;
}

// One sweep of coordinate descent: each crossing slides to the minimum of its two pieces by
// Brent's method. Slower than Newton, but it needs no smoothness (rho may jump across edges
// and P2's clamp has kinks), so it takes over where Newton stalls.
double PathRefiner::coordinateSweep(std::vector<Node>& nodes, const std::vector<int>& tris,
                                    bool forward) {
  const int n = static_cast<int>(nodes.size());
  const double width = 1.0 / (options_.steinerPoints + 1);
  for (int step = 1; step + 1 < n; ++step) {
    const int i = forward ? step : n - 1 - step;
    if (nodes[i].kind != 1) continue;
    Node& node = nodes[i];
    auto f = [&](double s) {
      node.s = s;
      return piece(tris[i - 1], nodes[i - 1], node) + piece(tris[i], node, nodes[i + 1]);
    };
    const double s0 = node.s;
    const double f0 = f(s0);
    const double lo = std::max(0.0, s0 - width), hi = std::min(1.0, s0 + width);
    double s = brentMinimise(f, lo, hi, s0, f0, 1e-11);
    // Brent never reports its end points: try them, the minimum may sit on a vertex.
    double fs = f(s);
    for (double end : {lo, hi}) {
      const double fe = f(end);
      if (fe < fs) s = end, fs = fe;
    }
    node.s = fs <= f0 ? s : s0;
  }
  return pathCost(nodes, tris);
}

// Newton steps while they gain, a coordinate sweep when they do not, until neither gains more
// than the tolerance. A crossing reaching an edge end stays there for this pass;
// releaseVertices() then lets the curve leave that vertex.
double PathRefiner::straighten(std::vector<Node>& nodes, const std::vector<int>& tris,
                               int& sweeps) {
  double cost = pathCost(nodes, tris);
  for (int sweep = 0; sweep < options_.maxSweeps; ++sweep) {
    ++sweeps;
    double next = newtonStep(nodes, tris, cost);
    if (!(cost - next > options_.tolerance * cost)) {
      next = coordinateSweep(nodes, tris, sweep % 2 == 0);
    }
    const double gain = cost - next;
    cost = next;
    if (!(gain > options_.tolerance * std::max(cost, 1e-300))) break;
  }
  return cost;
}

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
        const int e = edgeIndex_.at(edgeKey(v, w));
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
  // The edge path's own cost, with the joins from and to surface-point seeds.
  {
    const Node s{source < static_cast<int>(vertices_.size()) ? 0 : 2,
                 source < static_cast<int>(vertices_.size()) ? source : 0, 0.0};
    const Node t{target < static_cast<int>(vertices_.size()) ? 0 : 2,
                 target < static_cast<int>(vertices_.size()) ? target : 1, 0.0};
    const Node first{0, localVertex(path.front()), 0.0}, last{0, localVertex(path.back()), 0.0};
    if (s.kind == 2) out.edgePathCost += piece(localTriangle(start.triangle), s, first);
    for (size_t i = 1; i < path.size(); ++i) {
      const int e = edgeIndex_.at(edgeKey(path[i - 1], path[i]));
      const Node a{0, localVertex(path[i - 1]), 0.0}, b{0, localVertex(path[i]), 0.0};
      out.edgePathCost += piece(edgeTris_[edgeTriOffsets_[e]], a, b);
    }
    if (t.kind == 2) out.edgePathCost += piece(localTriangle(end.triangle), last, t);
  }

  std::vector<int> tris;
  const std::vector<int> ids = shortestNodePath(source, target, tris);
  if (ids.empty()) throw InvalidArgument("refine: the seeds are not connected in the band");
  const int k = options_.steinerPoints;
  const int nv = static_cast<int>(vertices_.size());
  const int ns = static_cast<int>(edges_.size()) * k;
  std::vector<Node> nodes;
  for (int id : ids) {
    if (id < nv)
      nodes.push_back({0, id, 0.0});
    else if (id < nv + ns)
      nodes.push_back({1, (id - nv) / k, static_cast<double>((id - nv) % k + 1) / (k + 1)});
    else
      nodes.push_back({2, id - nv - ns, 0.0});
  }
  out.graphCost = dist_[target];
  out.cost = pathCost(nodes, tris);
  if (options_.mode == RefineMode::Feature) {
    out.cost = straighten(nodes, tris, out.sweeps);
    // Leave vertices the curve passes through while that lowers the cost.
    for (int round = 0; round < options_.maxRounds; ++round) {
      std::vector<Node> trialNodes = nodes;
      std::vector<int> trialTris = tris;
      if (!releaseVertices(trialNodes, trialTris)) break;
      const double cost = straighten(trialNodes, trialTris, out.sweeps);
      if (!(cost < out.cost)) break;
      const bool small = out.cost - cost < options_.roundTolerance * out.cost && round > 0;
      nodes = std::move(trialNodes);
      tris = std::move(trialTris);
      out.cost = cost;
      if (small) break;
    }
  }
  // The search ran on the midpoint rule: should its path, straightened, still cost more than
  // the edge path under the straightening's rule, straighten the edge path itself instead.
  if (options_.mode == RefineMode::Feature && out.cost > out.edgePathCost) {
    std::vector<Node> edgeNodes;
    std::vector<int> edgeTris;
    if (source >= static_cast<int>(vertices_.size())) {
      edgeNodes.push_back({2, 0, 0.0});
      edgeTris.push_back(localTriangle(start.triangle));
    }
    for (size_t i = 0; i < path.size(); ++i) {
      edgeNodes.push_back({0, localVertex(path[i]), 0.0});
      if (i + 1 < path.size())
        edgeTris.push_back(
            edgeTris_[edgeTriOffsets_[edgeIndex_.at(edgeKey(path[i], path[i + 1]))]]);
    }
    if (target >= static_cast<int>(vertices_.size())) {
      edgeTris.push_back(localTriangle(end.triangle));
      edgeNodes.push_back({2, 1, 0.0});
    }
    double cost = pathCost(edgeNodes, edgeTris);
    for (int round = 0; round < options_.maxRounds; ++round) {
      if (!releaseVertices(edgeNodes, edgeTris)) break;
      cost = straighten(edgeNodes, edgeTris, out.sweeps);
    }
    if (cost < out.cost) {
      nodes = std::move(edgeNodes);
      out.cost = cost;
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
  double cost = 0.0;
  DensityPatch p;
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
    bool done = false;
    for (int t : {a.triangle, b.triangle}) {
      const auto ba = baryOf(a, t), bb = baryOf(b, t);
      if (!ba || !bb) continue;
      density_.fill(t, p);
      cost += pieceCost(density_, p, *ba, *bb, inverseL_);
      done = true;
      break;
    }
    if (!done) {
      // Points on a shared edge or vertex named by different triangles: search a common one.
      std::vector<int> candidates;
      for (int c = 0; c < 3; ++c)
        for (int t : mesh_.ringFaces(mesh_.triangle(a.triangle)[c])) candidates.push_back(t);
      for (int t : candidates) {
        const auto ba = baryOf(a, t), bb = baryOf(b, t);
        if (!ba || !bb) continue;
        density_.fill(t, p);
        cost += pieceCost(density_, p, *ba, *bb, inverseL_);
        done = true;
        break;
      }
    }
    if (!done) throw InvalidArgument("curveCost: consecutive points share no triangle");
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
