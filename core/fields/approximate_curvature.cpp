// AC kinds of paper section 3.2 and their normalisation. Each vertex reads only its own
// one-ring (and its neighbours' rings for the circle kinds), so the loops run in parallel.
#include "core/fields/approximate_curvature.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {
namespace {

using Normals = std::span<const Vec3>;

// The unit normals of one vertex's ring faces, in ring order: read from the caller's array
// when it has one, else computed here (Mesh::faceNormal, the same bits). Per ring, each face
// is computed three times, but no 24-bytes-a-face array is held (116 MB at 4.8M faces, the
// peak of a scan's fields). One per parallelFor chunk: the buffer is reused ring to ring.
class RingNormals {
 public:
  RingNormals(const Mesh& mesh, Normals given) : mesh_(mesh), given_(given) {}
  std::span<const Vec3> load(VertexId v) {
    const auto faces = mesh_.ringFaces(v);
    buffer_.resize(faces.size());
    for (size_t i = 0; i < faces.size(); ++i)
      buffer_[i] = given_.empty() ? mesh_.faceNormal(faces[i]) : given_[faces[i]];
    return buffer_;
  }

 private:
  const Mesh& mesh_;
  Normals given_;
  std::vector<Vec3> buffer_;
};

// Eq. 1: 1 - min over consecutive face pairs of f_i . f_{i+1}. Non-orientable parts use the
// absolute product, since a face flipped against its neighbour would read as a fold.
double normalCurvature(const Mesh& mesh, RingNormals& ring, VertexId v) {
  const std::span<const Vec3> normals = ring.load(v);
  const bool orientable = mesh.isComponentOrientable(mesh.componentOf(v));
  double minDot = 2.0;
  const int k = static_cast<int>(normals.size());
  for (int i = 0; i < k; ++i) {
    if (!mesh.ringFaceLinked(v, i) || k < 2) continue;
    const Vec3& a = normals[i];
    const Vec3& b = normals[i + 1 == k ? 0 : i + 1];  // no division: this loop is hot
    if (a.isZero() || b.isZero()) continue;  // a degenerate face has no direction to compare
    double d = a.dot(b);
    if (!orientable) d = std::abs(d);
    minDot = std::min(minDot, d);
  }
  return minDot > 1.5 ? 0.0 : 1.0 - minDot;
}

// Max's vertex normal (N. Max, 1999): face normals weighted by sin(angle) / (|a| |b|), i.e.
// sum of (a x b) / (|a|^2 |b|^2). It is exact for vertices on a sphere, which the tangent-
// circle reading needs: its error grows like R theta / |e| with a normal off by theta.
std::vector<Vec3> maxVertexNormals(const Mesh& mesh) {
  std::vector<Vec3> normals(mesh.vertexCount(), Vec3::Zero());
  parallelFor(mesh.vertexCount(), [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v) {
      Vec3 sum = Vec3::Zero();
      for (int f : mesh.ringFaces(v)) {
        const Triangle& t = mesh.triangle(f);
        const int c = t[0] == v ? 0 : t[1] == v ? 1 : 2;
        const Vec3 a = mesh.point(t[(c + 1) % 3]) - mesh.point(v);
        const Vec3 b = mesh.point(t[(c + 2) % 3]) - mesh.point(v);
        const double d = a.squaredNorm() * b.squaredNorm();
        if (d > 0.0) sum += a.cross(b) / d;
      }
      const double norm = sum.norm();
      normals[v] = norm > 0.0 ? Vec3(sum / norm) : mesh.vertexNormal(v);
    }
  });
  return normals;
}

// Eq. 2 read as the circle through v and its neighbour that is tangent to the surface at
// the circle's end: r = |e|^2 / (2 |n . e|). Exact on a sphere with exact normals.
double circleCurvature(const Mesh& mesh, const std::vector<Vec3>& normals, VertexId v) {
  const int k = mesh.valence(v);
  if (k == 0) return 0.0;
  double sum = 0.0;
  for (VertexId u : mesh.neighbors(v)) {
    const Vec3 e = mesh.point(u) - mesh.point(v);
    const double len2 = e.squaredNorm();
    if (len2 <= 0.0) continue;
    const double atV = 2.0 * std::abs(normals[v].dot(e)) / len2;
    const double atU = 2.0 * std::abs(normals[u].dot(e)) / len2;
    sum += 0.5 * (atV + atU);
  }
  return sum / k;
}

// 1 / circumradius of three points (0 when collinear or coincident).
double inverseCircumradius(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
  const double twiceArea = (b - a).cross(c - a).norm();
  const double denominator = ab * bc * ca;
  return denominator > 0.0 ? 2.0 * twiceArea / denominator : 0.0;
}

// Inverse radius of the circle through the midpoints of the spokes before, at and after
// position i of w's one-ring (open fans clamp at their ends).
double spokeMidpointCurvature(const Mesh& mesh, VertexId w, int i) {
  const auto ring = mesh.neighbors(w);
  const int k = static_cast<int>(ring.size());
  if (k < 3) return 0.0;
  const bool closed = !mesh.isBoundaryVertex(w) && !mesh.isNonManifoldVertex(w);
  int prev = i - 1, next = i + 1;
  if (closed) {
    prev = (prev + k) % k;
    next = next % k;
  } else if (prev < 0 || next >= k) {
    return 0.0;  // no circle through three spokes at an open fan's end
  }
  const Vec3& p = mesh.point(w);
  auto mid = [&](int j) -> Vec3 { return 0.5 * (p + mesh.point(ring[j])); };
  return inverseCircumradius(mid(prev), mid(i), mid(next));
}

// Eq. 2 as printed: circles through spoke midpoints, at v and at the neighbour's end.
double circlePaperCurvature(const Mesh& mesh, VertexId v) {
  const int k = mesh.valence(v);
  if (k == 0) return 0.0;
  double sum = 0.0;
  for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e) {
    const VertexId u = mesh.edgeTarget(e);
    const EdgeId back = mesh.findEdge(u, v);
    const double atV = spokeMidpointCurvature(mesh, v, e - mesh.edgeBegin(v));
    const double atU = back >= 0 ? spokeMidpointCurvature(mesh, u, back - mesh.edgeBegin(u)) : 0.0;
    sum += 0.5 * (atV + atU);
  }
  return sum / k;
}

// vtkCurvatures' Gauss curvature: 3 (2 pi - sum of angles) / sum of incident areas.
double gaussCurvature(const Mesh& mesh, VertexId v) {
  double angles = 0.0, area = 0.0;
  for (int f : mesh.ringFaces(v)) {
    const Triangle& t = mesh.triangle(f);
    const int c = t[0] == v ? 0 : t[1] == v ? 1 : 2;
    const Vec3 a = mesh.point(t[(c + 1) % 3]) - mesh.point(v);
    const Vec3 b = mesh.point(t[(c + 2) % 3]) - mesh.point(v);
    const double na = a.norm(), nb = b.norm();
    if (na > 0.0 && nb > 0.0) angles += std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
    area += mesh.faceArea(f);
  }
  return area > 0.0 ? 3.0 * (2.0 * M_PI - angles) / area : 0.0;
}

// vtkCurvatures' mean curvature: over manifold edges, H(e) = 3 |e| angle / (A_f + A_n),
// averaged over v's edges and halved. The angle is signed by the orientation.
double meanCurvature(const Mesh& mesh, RingNormals& ring, VertexId v) {
  const std::span<const Vec3> normals = ring.load(v);
  const auto faces = mesh.ringFaces(v);
  double sum = 0.0;
  int count = 0;
  for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e) {
    if (mesh.edgeFaceCount(e) != 2) continue;
    const VertexId u = mesh.edgeTarget(e);
    // The face holding v -> u in its orientation, and the one holding u -> v (ring indices).
    int iWith = -1, iAgainst = -1;
    for (size_t i = 0; i < faces.size(); ++i) {
      const Triangle& t = mesh.triangle(faces[i]);
      for (int c = 0; c < 3; ++c) {
        if (t[c] == v && t[(c + 1) % 3] == u) iWith = static_cast<int>(i);
        if (t[c] == u && t[(c + 1) % 3] == v) iAgainst = static_cast<int>(i);
      }
    }
    if (iWith < 0 || iAgainst < 0) continue;
    const int fWith = faces[iWith], fAgainst = faces[iAgainst];
    const Vec3 edge = mesh.point(u) - mesh.point(v);
    const double length = edge.norm();
    if (length <= 0.0) continue;
    const Vec3 &nWith = normals[iWith], &nAgainst = normals[iAgainst];
    const double cs = nWith.dot(nAgainst);
    const double sn = nWith.cross(nAgainst).dot(edge / length);
    const double angle = (sn != 0.0 || cs != 0.0) ? std::atan2(sn, cs) : 0.0;
    const double area = mesh.faceArea(fWith) + mesh.faceArea(fAgainst);
    sum += area > 0.0 ? 3.0 * length * angle / area : length * angle;
    ++count;
  }
  return count > 0 ? 0.5 * sum / count : 0.0;
}

}  // namespace

HugePageVector<Vec3> faceNormalArray(const Mesh& mesh) {
  HugePageVector<Vec3> normals(mesh.triangleCount(), Vec3::Zero());
  parallelFor(mesh.triangleCount(), [&](int begin, int end) {
    for (int f = begin; f < end; ++f) normals[f] = mesh.faceNormal(f);
  });
  return normals;
}

std::vector<double> rawCurvature(const Mesh& mesh, CurvatureKind kind, Normals faceNormals) {
  std::vector<double> values;
  assignLarge(values, mesh.vertexCount(), 0.0);
  auto compute = [&](auto&& perVertex) {
    parallelFor(mesh.vertexCount(), [&](int begin, int end) {
      for (int v = begin; v < end; ++v) values[v] = perVertex(mesh, v);
    });
  };
  // The face-normal kinds: one ring buffer per chunk.
  auto computeWithRings = [&](auto&& perVertex) {
    parallelFor(mesh.vertexCount(), [&](int begin, int end) {
      RingNormals ring(mesh, faceNormals);
      for (int v = begin; v < end; ++v) values[v] = perVertex(mesh, ring, v);
    });
  };
  switch (kind) {
    case CurvatureKind::Normal:
      computeWithRings(normalCurvature);
      break;
    case CurvatureKind::Circle: {
      const std::vector<Vec3> normals = maxVertexNormals(mesh);
      compute([&](const Mesh& m, VertexId v) { return circleCurvature(m, normals, v); });
      break;
    }
    case CurvatureKind::CirclePaper:
      compute(circlePaperCurvature);
      break;
    case CurvatureKind::Mean:
      computeWithRings(meanCurvature);
      break;
    case CurvatureKind::Gauss:
      compute(gaussCurvature);
      break;
  }
  return values;
}

std::vector<float> approximateCurvature(const Mesh& mesh, CurvatureKind kind, Normals faceNormals) {
  const std::vector<double> raw = rawCurvature(mesh, kind, faceNormals);
  double maxAbs = 0.0;
  for (double x : raw) maxAbs = std::max(maxAbs, std::abs(x));
  std::vector<float> ac;
  assignLarge(ac, raw.size(), 0.0f);
  if (maxAbs > 0.0)
    for (size_t v = 0; v < raw.size(); ++v) ac[v] = static_cast<float>(std::abs(raw[v]) / maxAbs);
  return ac;
}

std::vector<float> edgeDihedralTerm(const Mesh& mesh, Normals faceNormals) {
  std::vector<float> term;
  assignLarge(term, mesh.directedEdgeCount(), 0.0f);
  auto faceTerm = [&](const Vec3& a, const Vec3& b, bool orientable) {
    if (a.isZero() || b.isZero()) return 0.0;  // a degenerate face has no direction
    const double d = a.dot(b);
    return 1.0 - (orientable ? d : std::abs(d));
  };
  parallelFor(mesh.vertexCount(), [&](int begin, int end) {
    std::vector<int> shared;  // ring indices of the faces on one edge
    RingNormals ring(mesh, faceNormals);
    for (VertexId v = begin; v < end; ++v) {
      const bool orientable = mesh.isComponentOrientable(mesh.componentOf(v));
      const auto faces = mesh.ringFaces(v);
      const std::span<const Vec3> normals = ring.load(v);
      const int k = static_cast<int>(faces.size());
      if (!mesh.isNonManifoldVertex(v)) {
        // Consecutive linked ring faces (v, a, b) and (v, b, c) share the edge v -> b. The CSR
        // edges follow the ring (mesh.h), so v -> b is nearly always edge i + 1: checking it
        // first skips most of the edge searches.
        const EdgeId first = mesh.edgeBegin(v);
        const int valence = mesh.valence(v);
        // The wraps are compares, not modulos: two integer divisions a face were a fifth of
        // this pass.
        for (int i = 0; i < k; ++i) {
          if (!mesh.ringFaceLinked(v, i)) continue;
          const Triangle& t = mesh.triangle(faces[i]);
          const VertexId b = t[0] == v ? t[2] : t[1] == v ? t[0] : t[1];
          const int next = i + 1;
          EdgeId e = first + (next < valence ? next : next % valence);
          if (mesh.edgeTarget(e) != b) e = mesh.findEdge(v, b);
          term[e] =
              static_cast<float>(faceTerm(normals[i], normals[next < k ? next : 0], orientable));
        }
        continue;
      }
      // Non-manifold vertex: every pair of faces on each edge, the largest term.
      for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e) {
        const VertexId u = mesh.edgeTarget(e);
        shared.clear();
        for (int i = 0; i < k; ++i) {
          const Triangle& t = mesh.triangle(faces[i]);
          if (t[0] == u || t[1] == u || t[2] == u) shared.push_back(i);
        }
        double worst = 0.0;
        for (size_t i = 0; i < shared.size(); ++i)
          for (size_t j = i + 1; j < shared.size(); ++j)
            worst = std::max(worst, faceTerm(normals[shared[i]], normals[shared[j]], orientable));
        term[e] = static_cast<float>(worst);
      }
    }
  });
  return term;
}

}  // namespace meshwire::core
