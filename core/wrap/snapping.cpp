// Hill-climbing snap over local candidate sets (paper 3.4.1, ALGORITHMS.md section 4).
#include "core/wrap/snapping.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/fields/edge_costs.h"
#include "core/mesh/errors.h"

namespace meshwire::core {

std::string toString(SnapStrategy strategy) {
  switch (strategy) {
    case SnapStrategy::Adjacent:
      return "adjacent";
    case SnapStrategy::Euclidean:
      return "euclidean";
    case SnapStrategy::Hops:
      return "hops";
  }
  return "adjacent";
}

SnapStrategy parseSnapStrategy(const std::string& name) {
  if (name == "adjacent") return SnapStrategy::Adjacent;
  if (name == "euclidean") return SnapStrategy::Euclidean;
  if (name == "hops") return SnapStrategy::Hops;
  throw InvalidArgument("unknown snap strategy '" + name + "' (adjacent, euclidean, hops)");
}

namespace {

// Open-addressing set of vertex ids sized to what a search visits, so a candidate search
// never touches a per-vertex array of the whole mesh.
class LocalSet {
 public:
  void clear() {
    if (slots_.size() < 64)
      slots_.assign(64, -1);
    else
      std::fill(slots_.begin(), slots_.end(), -1);
    count_ = 0;
  }
  // True if v was not in the set.
  bool insert(VertexId v) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    return place(v);
  }

 private:
  bool place(VertexId v) {
    const size_t mask = slots_.size() - 1;
    for (size_t i = (static_cast<uint32_t>(v) * 2654435761u) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == v) return false;
      if (slots_[i] < 0) {
        slots_[i] = v;
        ++count_;
        return true;
      }
    }
  }
  void grow() {
    std::vector<VertexId> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, -1);
    count_ = 0;
    for (VertexId v : old)
      if (v >= 0) place(v);
  }
  std::vector<VertexId> slots_;
  size_t count_ = 0;
};

double cosine(const Vec3& a, const Vec3& b) {
  const double n = a.norm() * b.norm();
  return n > 0.0 ? a.dot(b) / n : 0.0;
}

struct Candidate {
  VertexId v;
  EdgeId edge;  // u -> v if v is a neighbour of u, else -1
};

// Candidates of u (u excluded): breadth-first from u, limited by hop count or by radius.
void gatherCandidates(const Mesh& mesh, VertexId u, const SnapOptions& options, LocalSet& visited,
                      std::vector<Candidate>& out, std::vector<VertexId>& queue) {
  out.clear();
  for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
    out.push_back({mesh.edgeTarget(e), e});
  if (options.strategy == SnapStrategy::Adjacent) return;

  const Vec3& pu = mesh.point(u);
  double radius2 = std::numeric_limits<double>::infinity();
  int maxDepth = std::numeric_limits<int>::max();
  if (options.strategy == SnapStrategy::Hops) {
    maxDepth = options.hops;
  } else {
    double r = 0.0;
    if (options.radius) {
      r = *options.radius;
    } else if (options.radiusEdges) {
      r = *options.radiusEdges * mesh.meanEdgeLength();
    } else {
      for (VertexId w : mesh.neighbors(u)) r = std::max(r, (mesh.point(w) - pu).norm());
    }
    radius2 = r * r;
  }
  auto inside = [&](VertexId w) { return (mesh.point(w) - pu).squaredNorm() <= radius2; };

  // Level by level: queue holds the vertices at the current depth.
  visited.clear();
  visited.insert(u);
  std::vector<Candidate> ring;
  ring.swap(out);
  out.clear();
  queue.clear();
  for (const Candidate& c : ring)
    if (inside(c.v) && visited.insert(c.v)) {
      out.push_back(c);
      queue.push_back(c.v);
    }
  size_t levelBegin = 0;
  for (int depth = 1; depth < maxDepth && levelBegin < queue.size(); ++depth) {
    const size_t levelEnd = queue.size();
    for (size_t i = levelBegin; i < levelEnd; ++i)
      for (VertexId w : mesh.neighbors(queue[i]))
        if (inside(w) && visited.insert(w)) {
          out.push_back({w, -1});
          queue.push_back(w);
        }
    levelBegin = levelEnd;
  }
}

}  // namespace

int curvatureSign(const Mesh& mesh, VertexId v) {
  const auto ring = mesh.neighbors(v);
  if (ring.empty()) return 0;
  Vec3 centroid = Vec3::Zero();
  for (VertexId w : ring) centroid += mesh.point(w);
  centroid /= static_cast<double>(ring.size());
  const double height = (centroid - mesh.point(v)).dot(mesh.vertexNormal(v));
  const double flat = 1e-3 * mesh.meanEdgeLength();
  return height > flat ? 1 : height < -flat ? -1 : 0;
}

namespace {

// One climb; candidates of the opposite kind to `featureSign` (when not 0) are never entered.
SnapResult climb(const Mesh& mesh, const FieldSet& fields, VertexId start,
                 const SnapOptions& options, int featureSign) {
  const int n = mesh.vertexCount();
  if (start < 0 || start >= n)
    throw InvalidArgument("snap vertex " + std::to_string(start) + " out of range [0, " +
                          std::to_string(n) + ")");
  if (static_cast<int>(fields.bac.size()) != n || static_cast<int>(fields.featureMask.size()) != n)
    throw InvalidArgument("snap: fields do not match the mesh");
  if (options.strategy == SnapStrategy::Hops && options.hops < 1)
    throw InvalidArgument("--hops must be at least 1");
  if ((options.radius && !(*options.radius > 0.0)) ||
      (options.radiusEdges && !(*options.radiusEdges > 0.0)))
    throw InvalidArgument("the snap radius must be positive");
  const bool edgeCosts = static_cast<int>(fields.cost.size()) == mesh.directedEdgeCount();

  SnapResult result;
  result.start = start;
  result.trajectory.push_back(start);
  LocalSet visited;
  std::vector<Candidate> candidates;
  std::vector<VertexId> queue;
  VertexId u = start;
  // A candidate of the opposite kind to the feature's is never climbed onto.
  auto allowed = [&](VertexId w) {
    return featureSign == 0 || curvatureSign(mesh, w) != -featureSign;
  };
  if (options.coarseToFine && static_cast<int>(fields.snapGuide.size()) == n) {
    // Steepest one-ring ascent on the guide; strictly increasing, so it ends.
    for (int move = 0; move < options.maxMoves; ++move) {
      VertexId best = -1;
      for (VertexId w : mesh.neighbors(u))
        if (fields.snapGuide[w] > fields.snapGuide[u] && allowed(w) &&
            (best < 0 || fields.snapGuide[w] > fields.snapGuide[best] ||
             (fields.snapGuide[w] == fields.snapGuide[best] && w < best)))
          best = w;
      if (best < 0) break;
      u = best;
      result.trajectory.push_back(u);
    }
  }
  for (int move = 0; move < options.maxMoves; ++move) {
    const float fu = fields.potential(u);
    gatherCandidates(mesh, u, options, visited, candidates, queue);
    const VertexId o = strongestNeighbour(mesh, fields.bac, u);
    const Vec3 a = o >= 0 ? Vec3(mesh.point(o) - mesh.point(u)) : Vec3::Zero();
    VertexId best = -1;
    double bestCost = -std::numeric_limits<double>::infinity();
    for (const Candidate& c : candidates) {
      const float fv = fields.potential(c.v);
      if (!(fv > fu) || !allowed(c.v)) continue;
      double cost;
      if (c.edge >= 0 && edgeCosts) {
        cost = fields.cost[c.edge];
      } else if (c.edge >= 0) {
        cost = edgeCost(mesh, fields, u, a, c.edge);  // what a stored cost array would hold
      } else {
        const Vec3 b = mesh.point(c.v) - mesh.point(u);
        const double fd =
            fields.bac[c.v] > fields.bac[u] ? 1.0 + cosine(a, b) : 1.0 + cosine(a, -b);
        cost = fv + fields.wd * fd;
      }
      if (cost > bestCost || (cost == bestCost && c.v < best)) {
        bestCost = cost;
        best = c.v;
      }
    }
    if (best < 0) break;
    u = best;
    result.trajectory.push_back(u);
  }
  result.end = u;
  result.moves = static_cast<int>(result.trajectory.size()) - 1;
  return result;
}

}  // namespace

SnapResult snapVertex(const Mesh& mesh, const FieldSet& fields, VertexId start,
                      const SnapOptions& options, int featureSign) {
  // The paper's climb wherever it ends on the feature's kind (or flat): the sign only
  // redirects a seed that would end on the opposite kind, so a climb that passes a vertex of
  // that kind on its way (a flat face's rim beside a crease) is not blocked.
  SnapResult plain = climb(mesh, fields, start, options, 0);
  if (featureSign == 0 || curvatureSign(mesh, plain.end) != -featureSign) return plain;
  SnapResult kept = climb(mesh, fields, start, options, featureSign);
  return kept.moves > 0 || curvatureSign(mesh, kept.end) != -featureSign ? kept : plain;
}

}  // namespace meshwire::core
