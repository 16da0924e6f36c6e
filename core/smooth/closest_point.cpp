// Closest point on triangles: Ericson's region tests under a median-split AABB tree.
#include "core/smooth/closest_point.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/mesh/errors.h"

namespace meshwire::core {

namespace {

constexpr int kLeafSize = 4;

// Closest point on segment a-b, as the parameter t in [0, 1] of a + t (b - a).
double segmentParameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
}

// A zero-area triangle has no face region; its closest point is on one of its edges.
TrianglePoint closestOnDegenerate(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3* corner[3] = {&a, &b, &c};
  TrianglePoint best{a, Eigen::Vector3d(1.0, 0.0, 0.0)};
  double bestD2 = (p - a).squaredNorm();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const double t = segmentParameter(p, *corner[i], *corner[j]);
    const Vec3 q = *corner[i] + t * (*corner[j] - *corner[i]);
    const double d2 = (p - q).squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      best.point = q;
      best.barycentric.setZero();
      best.barycentric[i] = 1.0 - t;
      best.barycentric[j] = t;
    }
  }
  return best;
}

double boxDistance2(const Vec3& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - p[k];
    const double above = p[k] - hi[k];
    const double d = std::max({below, above, 0.0});
    d2 += d * d;
  }
  return d2;
}

}  // namespace

TrianglePoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  // Exactly zero area (repeated or collinear corners) would divide by zero below.
  if (ab.cross(ac).squaredNorm() <= 0.0) return closestOnDegenerate(p, a, b, c);

  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, {1.0, 0.0, 0.0}};

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, {0.0, 1.0, 0.0}};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, {1.0 - v, v, 0.0}};
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, {0.0, 0.0, 1.0}};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, {1.0 - w, 0.0, w}};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), {0.0, 1.0 - w, w}};
  }

  const double denom = va + vb + vc;
  if (!(denom > 0.0)) return closestOnDegenerate(p, a, b, c);  // nearly collinear: rounding
  const double v = vb / denom;
  const double w = vc / denom;
  return {a + v * ab + w * ac, {1.0 - v - w, v, w}};
}

TriangleClosestPoint::TriangleClosestPoint(const Mesh& mesh)
    : TriangleClosestPoint(mesh.points(), mesh.triangles()) {}

TriangleClosestPoint::TriangleClosestPoint(const std::vector<Vec3>& points,
                                           const std::vector<Triangle>& triangles) {
  const int n = static_cast<int>(triangles.size());
  if (n == 0) return;
  for (const Triangle& t : triangles)
    for (int k : t)
      if (k < 0 || k >= static_cast<int>(points.size()))
        throw InvalidArgument("TriangleClosestPoint: triangle index out of range");

  // Partitioning contiguous (centroid, id) records keeps the build streaming through memory;
  // sorting ids that point elsewhere costs a cache miss per comparison on large meshes.
  std::vector<BuildItem> items(n);
  for (int f = 0; f < n; ++f)
    items[f] = {(points[triangles[f][0]] + points[triangles[f][1]] + points[triangles[f][2]]) / 3.0,
                f};
  nodes_.reserve(2 * (n / kLeafSize + 1));
  build(items, 0, n, 0);

  triangleIds_.resize(n);
  corners_.resize(3 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    triangleIds_[i] = items[i].id;
    for (int k = 0; k < 3; ++k) corners_[3 * i + k] = points[triangles[items[i].id][k]];
  }
  // Boxes bottom-up: children always have larger indices than their parent.
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    Node& node = nodes_[i];
    if (node.left < 0) {
      node.lo = node.hi = corners_[3 * node.first];
      for (int j = 3 * node.first; j < 3 * (node.first + node.count); ++j) {
        node.lo = node.lo.cwiseMin(corners_[j]);
        node.hi = node.hi.cwiseMax(corners_[j]);
      }
    } else {
      node.lo = nodes_[node.left].lo.cwiseMin(nodes_[node.right].lo);
      node.hi = nodes_[node.left].hi.cwiseMax(nodes_[node.right].hi);
    }
  }
}

int TriangleClosestPoint::build(std::vector<BuildItem>& items, int first, int count, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  // Depth guard: identical centroids cannot be split, stop rather than recurse forever.
  if (count <= kLeafSize || depth > 60) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  Eigen::Vector3d lo = items[first].centroid, hi = lo;
  for (int i = first + 1; i < first + count; ++i) {
    lo = lo.cwiseMin(items[i].centroid);
    hi = hi.cwiseMax(items[i].centroid);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(items.begin() + first, items.begin() + first + half,
                   items.begin() + first + count, [axis](const BuildItem& x, const BuildItem& y) {
                     if (x.centroid[axis] != y.centroid[axis])
                       return x.centroid[axis] < y.centroid[axis];
                     return x.id < y.id;
                   });
  const int left = build(items, first, half, depth + 1);
  const int right = build(items, first + half, count - half, depth + 1);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

ClosestPointResult TriangleClosestPoint::query(const Vec3& p) const {
  ClosestPointResult best;
  if (nodes_.empty()) return best;
  best.squaredDistance = std::numeric_limits<double>::infinity();

  struct Entry {
    int node;
    double d2;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, boxDistance2(p, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry e = stack[--top];
    // Equal distance is still visited: a tie may hold a lower triangle id.
    if (e.d2 > best.squaredDistance) continue;
    const Node& node = nodes_[e.node];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const TrianglePoint tp =
            closestPointOnTriangle(p, corners_[3 * i], corners_[3 * i + 1], corners_[3 * i + 2]);
        const double d2 = (p - tp.point).squaredNorm();
        const int id = triangleIds_[i];
        if (d2 < best.squaredDistance || (d2 == best.squaredDistance && id < best.triangle)) {
          best.squaredDistance = d2;
          best.point = tp.point;
          best.barycentric = tp.barycentric;
          best.triangle = id;
        }
      }
      continue;
    }
    const double dl = boxDistance2(p, nodes_[node.left].lo, nodes_[node.left].hi);
    const double dr = boxDistance2(p, nodes_[node.right].lo, nodes_[node.right].hi);
    // Push the farther child first so the nearer one is searched first and tightens the bound.
    const Entry nearer = dl <= dr ? Entry{node.left, dl} : Entry{node.right, dr};
    const Entry farther = dl <= dr ? Entry{node.right, dr} : Entry{node.left, dl};
    if (farther.d2 <= best.squaredDistance) stack[top++] = farther;
    if (nearer.d2 <= best.squaredDistance) stack[top++] = nearer;
  }
  return best;
}

}  // namespace meshwire::core
