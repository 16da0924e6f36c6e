// Difficult but valid meshes: holes, non-manifold edges and vertices, zero-area and
// duplicate faces, isolated vertices, inconsistent orientation, several components, a single
// triangle, a million-vertex grid. Each must give finite fields for every curvature kind and
// blur, and working snapping (all strategies), tracing (all methods) and smoothing.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/feature/feature_tracer.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"
#include "core/wrap/live_path.h"
#include "core/wrap/snapping.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

constexpr CurvatureKind kKinds[] = {CurvatureKind::Normal, CurvatureKind::Circle,
                                    CurvatureKind::CirclePaper, CurvatureKind::Mean,
                                    CurvatureKind::Gauss};
constexpr BlurMode kBlurs[] = {BlurMode::Normalized, BlurMode::Paper, BlurMode::None};
constexpr WrapMethod kMethods[] = {WrapMethod::Scissors, WrapMethod::Livewire,
                                   WrapMethod::Livelane};
constexpr SmoothMode kSmooths[] = {SmoothMode::None, SmoothMode::BSpline, SmoothMode::SeedSpline};
constexpr SnapStrategy kStrategies[] = {SnapStrategy::Adjacent, SnapStrategy::Euclidean,
                                        SnapStrategy::Hops};

void expectFiniteFields(const Mesh& mesh, const FieldSet& f) {
  ASSERT_EQ(f.ac.size(), static_cast<size_t>(mesh.vertexCount()));
  ASSERT_EQ(f.weight.size(), static_cast<size_t>(mesh.directedEdgeCount()));
  for (size_t v = 0; v < f.ac.size(); ++v) {
    ASSERT_TRUE(std::isfinite(f.ac[v]) && f.ac[v] >= 0 && f.ac[v] <= 1) << "AC of " << v;
    ASSERT_TRUE(std::isfinite(f.bac[v])) << "BAC of " << v;
    if (mesh.isIsolatedVertex(static_cast<VertexId>(v))) {
      EXPECT_EQ(f.ac[v], 0.0f);
    }
  }
  for (float w : f.weight) ASSERT_TRUE(std::isfinite(w) && w >= 0);
}

void expectWalk(const Mesh& mesh, const std::vector<VertexId>& path) {
  for (size_t i = 0; i + 1 < path.size(); ++i)
    ASSERT_GE(mesh.findEdge(path[i], path[i + 1]), 0) << "step " << i << " is not an edge";
}

// Every field variant is finite; with the default fields, snapping from `a` and `b` and tracing
// a -> b with every method and smoothing mode works.
void exercise(const Mesh& mesh, VertexId a, VertexId b, bool allFieldVariants = true,
              bool snapBeforeTracing = true) {
  MeshFields fields(mesh);
  if (allFieldVariants) {
    for (CurvatureKind kind : kKinds)
      for (BlurMode blur : kBlurs) {
        if (!snapBeforeTracing && blur == BlurMode::None) continue;  // the big grid: both blurs
        SCOPED_TRACE(toString(kind) + " / " + toString(blur));
        FieldOptions options;
        options.curvature.kind = kind;
        options.blur.mode = blur;
        fields.setOptions(options);
        expectFiniteFields(mesh, fields.update());
      }
    fields.setOptions({});
  }
  const FieldSet& set = fields.update();
  expectFiniteFields(mesh, set);
  for (SnapStrategy strategy : kStrategies)
    for (VertexId v : {a, b}) {
      SnapOptions options;
      options.strategy = strategy;
      const SnapResult r = snapVertex(mesh, set, v, options);
      ASSERT_EQ(r.trajectory.front(), v);
      EXPECT_EQ(r.trajectory.back(), r.end);
      EXPECT_EQ(mesh.componentOf(r.end), mesh.componentOf(v));
    }
  for (WrapMethod method : kMethods)
    for (SmoothMode smooth : kSmooths)
      for (bool snap : {false, snapBeforeTracing}) {
        SCOPED_TRACE(toString(method) + " " + smoothModeName(smooth) + (snap ? " snap" : ""));
        FeatureRequest request;
        request.method = method;
        request.smooth.mode = smooth;
        request.snap = snap;
        FeatureTracer tracer(mesh, set, request);
        const TracedFeature f = tracer.trace({a, b});
        ASSERT_TRUE(f.trace.found) << f.trace.noPathReason;
        const VertexId start = snap ? snapVertex(mesh, set, a, request.snapOptions).end : a;
        EXPECT_EQ(f.trace.vertexPath.front(), start);
        expectWalk(mesh, f.trace.vertexPath);
        EXPECT_TRUE(std::isfinite(f.trace.length));
        if (smooth != SmoothMode::None) {
          ASSERT_TRUE(f.smoothed);
          for (const Vec3& p : f.smoothed->points) ASSERT_TRUE(p.allFinite());
          EXPECT_TRUE(std::isfinite(f.smoothed->length));
        }
      }
}

MeshGeometry withIsolated(MeshGeometry g, Vec3 p) {
  g.points.push_back(p);
  return g;
}

TEST(DifficultMeshes, HoleAndBoundary) {
  MeshGeometry g = test::grid(8, 8);
  // Remove the triangles of the four centre quads: an inner hole.
  std::vector<Triangle> kept;
  for (const Triangle& t : g.triangles) {
    Vec3 c = (g.points[t[0]] + g.points[t[1]] + g.points[t[2]]) / 3.0;
    if (std::abs(c.x() - 4) < 1 && std::abs(c.y() - 4) < 1) continue;
    kept.push_back(t);
  }
  ASSERT_EQ(kept.size(), g.triangles.size() - 8);
  g.triangles = kept;
  const Mesh mesh(g);
  EXPECT_EQ(mesh.boundaryEdgeCount(), 32 + 8);  // outer square + hole
  // Vertices on opposite sides of the hole (3,4) and (5,4): paths go around it.
  exercise(mesh, 4 * 9 + 3, 4 * 9 + 5);
}

TEST(DifficultMeshes, NonManifoldEdgeFin) {
  MeshGeometry g = test::grid(4, 4);
  // A fin: two extra triangles on grid edge (2,2)-(3,2), making it shared by four faces.
  const int u = 2 * 5 + 2, v = 2 * 5 + 3;
  g.points.push_back({2.5, 2.0, 1.0});
  g.points.push_back({2.5, 2.0, -1.0});
  g.triangles.push_back({u, v, 25});
  g.triangles.push_back({v, u, 26});
  const Mesh mesh(g);
  EXPECT_EQ(mesh.nonManifoldEdgeCount(), 1);
  exercise(mesh, 0, 25);
}

TEST(DifficultMeshes, NonManifoldVertexBowtie) {
  // Two fans of a 3x3 grid touching only at one corner vertex.
  MeshGeometry a = test::grid(3, 3);
  MeshGeometry b = test::grid(3, 3);
  const int n = static_cast<int>(a.points.size());
  for (auto& p : b.points) p = Vec3(p.x() + 3, p.y() + 3, p.z());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (Triangle t : b.triangles) {
    for (int& i : t) i = i == 0 ? 15 : i + n;  // b's corner (0,0) is a's corner (3,3) = 15
    a.triangles.push_back(t);
  }
  const Mesh mesh(a);
  EXPECT_TRUE(mesh.isNonManifoldVertex(15));
  EXPECT_EQ(mesh.isolatedVertexCount(), 1);  // b's own unused corner copy
  exercise(mesh, 0, n + 15);                 // across the pinch
}

TEST(DifficultMeshes, ZeroAreaAndDuplicateFaces) {
  MeshGeometry g = test::grid(5, 5);
  // A zero-area sliver (three collinear points) glued on a boundary edge, and duplicates.
  g.points.push_back({0.5, 0.0, 0.0});
  g.triangles.push_back({0, 1, 36});
  g.triangles.push_back(g.triangles[3]);
  g.triangles.push_back(g.triangles[10]);
  const Mesh mesh(g);
  exercise(mesh, 36, 35);
}

TEST(DifficultMeshes, IsolatedVertices) {
  MeshGeometry g = withIsolated(withIsolated(test::icosphere(1.0, 2), {5, 5, 5}), {-5, 0, 0});
  const Mesh mesh(g);
  EXPECT_EQ(mesh.isolatedVertexCount(), 2);
  exercise(mesh, 0, 11);
}

TEST(DifficultMeshes, InconsistentOrientation) {
  MeshGeometry g = test::cube(1.0, 3);
  for (size_t f = 0; f < g.triangles.size(); f += 3)
    std::swap(g.triangles[f][1], g.triangles[f][2]);
  const Mesh mesh(g);
  EXPECT_GT(mesh.flippedFaceCount(), 0);  // re-oriented consistently on construction
  exercise(mesh, 0, mesh.vertexCount() - 1);
}

TEST(DifficultMeshes, SingleTriangle) {
  MeshGeometry g;
  g.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  g.triangles = {{0, 1, 2}};
  const Mesh mesh(g);
  exercise(mesh, 0, 2);
}

TEST(DifficultMeshes, SeveralComponentsNoPathAcross) {
  MeshGeometry g = test::icosphere(1.0, 1);
  MeshGeometry far = test::icosphere(1.0, 1);
  const int n = static_cast<int>(g.points.size());
  for (auto& p : far.points) g.points.push_back(p + Vec3(5, 0, 0));
  for (Triangle t : far.triangles) g.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  const Mesh mesh(g);
  ASSERT_EQ(mesh.componentCount(), 2);
  exercise(mesh, 0, 5);
  exercise(mesh, n, n + 5, false);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  for (WrapMethod method : kMethods) {
    FeatureRequest request;
    request.method = method;
    FeatureTracer tracer(mesh, set, request);
    const TracedFeature f = tracer.trace({0, n + 3});
    EXPECT_FALSE(f.trace.found) << toString(method);
    EXPECT_EQ(f.trace.reason, NoPathReason::DifferentComponent) << toString(method);
    EXPECT_FALSE(f.trace.noPathReason.empty());
  }
}

TEST(DifficultMeshes, MillionVertexGridWithOneIsolatedVertex) {
  MeshGeometry g = withIsolated(test::grid(999, 999, true), {-10, -10, 3});
  ASSERT_EQ(g.points.size(), 1000001u);
  const Mesh mesh(g);
  EXPECT_EQ(mesh.isolatedVertexCount(), 1);
  // Every field variant on the whole grid; traces over 100 rows and columns (a longer one
  // only costs CI time: the tree code is the same).
  exercise(mesh, 0, 100 * 1000 + 100, true, false);
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  EXPECT_EQ(set.ac[1000000], 0.0f);
  const TraceResult lonely = traceFeature(mesh, set, TraceOptions{.seeds = {0, 1000000}});
  EXPECT_FALSE(lonely.found);
}

}  // namespace
}  // namespace meshwire::core
