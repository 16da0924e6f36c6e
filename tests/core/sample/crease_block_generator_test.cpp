#include "core/sample/crease_block_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/mesh/errors.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {
namespace {

using S = CreaseBlockShape;
constexpr double kDeg = 180.0 / std::numbers::pi;

// Angle in degrees between the normals of the two faces on the undirected edge (u, v).
double dihedral(const Mesh& mesh, VertexId u, VertexId v) {
  std::vector<int> faces;
  for (int f : mesh.ringFaces(u)) {
    const Triangle& t = mesh.triangle(f);
    if (t[0] == v || t[1] == v || t[2] == v) faces.push_back(f);
  }
  EXPECT_EQ(faces.size(), 2u);
  if (faces.size() != 2) return -1.0;
  const Vec3 a = mesh.faceNormals()[faces[0]], b = mesh.faceNormals()[faces[1]];
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg;
}

int vertexAt(const MeshGeometry& g, const Vec3& p) {
  for (int v = 0; v < static_cast<int>(g.points.size()); ++v)
    if ((g.points[v] - p).norm() < 1e-9) return v;
  return -1;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(CreaseBlockGenerator, CountsFollowTheHeaderFormula) {
  // Resolution 40, h = 0.25: nRad = 6, nTop = round(18) = 18, nLeft = 10, nArc = round(9.42) = 9;
  // nA = 24, nB = 16, M = 24 + 16 + 18 + 9 + 10 = 77. Rings m_k = round(1.5 k) = 2, 3, 5, 6, 8, 9
  // (halves round up): sum (m_k - 1) = 27. C = 25 * 11 + 19 * 6 + 27 = 416, I = 339.
  // V = 77 * 41 + 2 * 339 = 3835, T = 2 * 77 * 40 + 2 * (2 * 339 + 77 - 2) = 7666.
  const SampleMesh a = generateCreaseBlock({40, 1});
  EXPECT_EQ(a.geometry.points.size(), 3835u);
  EXPECT_EQ(a.geometry.triangles.size(), 7666u);
  // Resolution 4, h = 2.5: nRad = 1, nTop = 2, nLeft = 1, nArc = 2; nA = 3, nB = 2, M = 10;
  // m_1 = 2: C = 4 * 2 + 3 * 1 + 1 = 12, I = 2. V = 10 * 5 + 4 = 54, T = 80 + 2 * 12 = 104.
  const SampleMesh b = generateCreaseBlock({4, 1});
  EXPECT_EQ(b.geometry.points.size(), 54u);
  EXPECT_EQ(b.geometry.triangles.size(), 104u);
  EXPECT_THROW(generateCreaseBlock({3, 1}), InvalidArgument);
  EXPECT_THROW(generateCreaseBlock({2001, 1}), InvalidArgument);
}

TEST(CreaseBlockGenerator, IsClosedManifoldAndOutwardOriented) {
  for (int n : {4, 13, 40}) {
    const SampleMesh m = generateCreaseBlock({n, 1});
    const Mesh mesh(m.geometry);
    EXPECT_EQ(mesh.boundaryEdgeCount(), 0) << n;
    EXPECT_EQ(mesh.nonManifoldEdgeCount(), 0) << n;
    EXPECT_EQ(mesh.componentCount(), 1) << n;
    EXPECT_EQ(mesh.flippedFaceCount(), 0) << n;
    EXPECT_EQ(mesh.vertexCount() - mesh.undirectedEdgeCount() + mesh.triangleCount(), 2) << n;
    // Divergence theorem: the volume is the length times the profile polygon's area, i.e. the
    // box minus the fillet corner (1 - pi / 4) r^2, less the arc's chord segments.
    const int nArc = std::max(2, static_cast<int>(std::lround(std::numbers::pi * S::filletRadius /
                                                              2.0 / (S::length / n))));
    const double alpha = std::numbers::pi / 2.0 / nArc, r = S::filletRadius;
    const double area = S::depth * S::height - (1.0 - std::numbers::pi / 4.0) * r * r -
                        nArc * 0.5 * r * r * (alpha - std::sin(alpha));
    double volume = 0.0, minArea = 1e300;
    for (const Triangle& t : m.geometry.triangles) {
      const Vec3 &a = m.geometry.points[t[0]], &b = m.geometry.points[t[1]],
                 &c = m.geometry.points[t[2]];
      volume += a.dot(b.cross(c)) / 6.0;
      minArea = std::min(minArea, 0.5 * (b - a).cross(c - a).norm());
    }
    EXPECT_NEAR(volume, S::length * area, 1e-9) << n;
    // Roughly uniform: no sliver (a right triangle with legs h has area h^2 / 2). At
    // resolution 4 the fillet (r = 1.5 < h = 2.5) forces smaller cells.
    const double h = S::length / n;
    if (n >= 10) {
      EXPECT_GT(minArea, 0.25 * h * h / 2.0) << n;
    }
  }
}

TEST(CreaseBlockGenerator, VerticesLieOnTheAnalyticSurface) {
  const SampleMesh m = generateCreaseBlock({40, 7});
  const double r = S::filletRadius, eps = 1e-12;
  for (const Vec3& p : m.geometry.points) {
    const double dy = r - p.y(), dz = p.z() - (S::height - r);
    const bool onCylinder = dy >= -eps && dz >= -eps && std::abs(std::hypot(dy, dz) - r) < 1e-12;
    const bool onPlane = std::abs(p.x()) < eps || std::abs(p.x() - S::length) < eps ||
                         std::abs(p.z()) < eps || std::abs(p.y() - S::depth) < eps ||
                         (std::abs(p.y()) < eps && p.z() <= S::height - r + eps) ||
                         (std::abs(p.z() - S::height) < eps && p.y() >= r - eps);
    ASSERT_TRUE(onCylinder || onPlane) << p.transpose();
    ASSERT_TRUE(p.x() >= -eps && p.x() <= S::length + eps && p.y() >= -eps &&
                p.y() <= S::depth + eps && p.z() >= -eps && p.z() <= S::height + eps);
  }
}

TEST(CreaseBlockGenerator, CreasesAreMeshEdgesWithTheDesignAngles) {
  const int n = 40;
  const SampleMesh m = generateCreaseBlock({n, 1});
  const Mesh mesh(m.geometry);
  const std::vector<std::string> names{
      "sharp-bottom-front", "sharp-bottom-back",  "sharp-top-back",      "sharp-end-x0",
      "sharp-end-x1",       "fillet-tangent-top", "fillet-tangent-front"};
  ASSERT_EQ(m.featureNames, names);
  EXPECT_EQ(m.featureClosed, (std::vector<bool>{false, false, false, true, true, false, false}));
  // nArc = 9 at resolution 40: each fillet strip turns 10 degrees; its first chord leaves the
  // tangent plane at half that.
  const double filletStep = 90.0 / 9;
  int sharpSegments = 0;
  for (size_t f = 0; f < m.features.size(); ++f) {
    const Polyline& line = m.features[f];
    std::vector<int> ids;
    for (const Vec3& p : line) {
      ids.push_back(vertexAt(m.geometry, p));
      ASSERT_GE(ids.back(), 0) << names[f] << " point " << p.transpose() << " is not a vertex";
    }
    const size_t segments = m.featureClosed[f] ? ids.size() : ids.size() - 1;
    for (size_t i = 0; i < segments; ++i) {
      const int u = ids[i], v = ids[(i + 1) % ids.size()];
      ASSERT_GE(mesh.findEdge(u, v), 0) << names[f] << " segment " << i;
      const double angle = dihedral(mesh, u, v);
      if (startsWith(names[f], "sharp-")) {
        EXPECT_NEAR(angle, 90.0, 1e-9) << names[f] << " segment " << i;
        ++sharpSegments;
      } else {
        EXPECT_NEAR(angle, filletStep / 2.0, 1e-9) << names[f] << " segment " << i;
      }
    }
    // Straight creases run the full length; the end loops go once around the profile.
    if (!m.featureClosed[f]) {
      EXPECT_NEAR(line.front().x(), 0.0, 1e-15);
      EXPECT_NEAR(line.back().x(), S::length, 1e-15);
    }
  }
  EXPECT_EQ(sharpSegments, 3 * n + 2 * 77);
  // No other edge is sharp: every edge above 30 degrees is one of the listed crease segments,
  // and the fillet's own edges turn by exactly one strip step.
  int sharpEdges = 0;
  for (EdgeId e = 0; e < mesh.directedEdgeCount(); ++e) {
    const VertexId u = mesh.edgeSource(e), v = mesh.edgeTarget(e);
    if (u > v) continue;
    const double angle = dihedral(mesh, u, v);
    if (angle > 30.0) {
      ++sharpEdges;
      EXPECT_NEAR(angle, 90.0, 1e-9);
    } else {
      EXPECT_LT(angle, filletStep + 1e-9);
    }
  }
  EXPECT_EQ(sharpEdges, sharpSegments);
}

TEST(CreaseBlockGenerator, SameSeedSameMeshOtherSeedOtherMesh) {
  const SampleMesh a = generateCreaseBlock({20, 1});
  const SampleMesh b = generateCreaseBlock({20, 1});
  const SampleMesh c = generateCreaseBlock({20, 2});
  EXPECT_EQ(a.geometry.points, b.geometry.points);
  EXPECT_EQ(a.geometry.triangles, b.geometry.triangles);
  EXPECT_EQ(a.features, b.features);
  ASSERT_EQ(a.geometry.points.size(), c.geometry.points.size());
  EXPECT_EQ(a.geometry.triangles, c.geometry.triangles);
  EXPECT_NE(a.geometry.points, c.geometry.points);
  // The end loops do not move with the seed (x = 0 and x = length are fixed).
  EXPECT_EQ(a.features[3], c.features[3]);
}

}  // namespace
}  // namespace meshwire::core
