// The parallel mesh build (edge lookup at the smaller endpoint, union-find components, blocked
// edge lengths) against plain brute-force definitions, on a mesh big enough to split.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "core/mesh/edge_length_sum.h"
#include "core/mesh/mesh.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// A 120 x 90 grid (past parallelFor's split at 2 x 4096 vertices) with every fifth face
// flipped, a disjoint fan of 40 faces (a ring past the linear-scan limit of 16), a fin on a
// grid edge (three faces on it), a bowtie of two triangles sharing one vertex, and isolated
// vertices between the pieces.
MeshGeometry trickyMesh() {
  MeshGeometry g = test::grid(120, 90, true);
  for (size_t f = 0; f < g.triangles.size(); f += 5)
    std::swap(g.triangles[f][1], g.triangles[f][2]);
  auto add = [&](const Vec3& p) {
    g.points.push_back(p);
    return static_cast<int>(g.points.size()) - 1;
  };
  add(Vec3(-5, -5, 0));  // isolated
  const MeshGeometry fan = test::fan(40, 1.0, 0.2);
  const int base = static_cast<int>(g.points.size());
  for (const Vec3& p : fan.points) add(p + Vec3(200, 0, 0));
  for (const Triangle& t : fan.triangles)
    g.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const Triangle first = g.triangles[0];
  g.triangles.push_back({first[0], first[1], add(Vec3(0.3, 0.3, 1.0))});  // the fin
  const int hub = add(Vec3(300, 0, 0));
  const int a = add(Vec3(301, 0, 0)), b = add(Vec3(301, 1, 0));
  const int c = add(Vec3(299, 0, 0)), d = add(Vec3(299, 1, 0));
  g.triangles.push_back({hub, a, b});
  g.triangles.push_back({hub, c, d});
  add(Vec3(400, 0, 0));  // isolated
  // Shuffle the triangles so faces of a vertex are spread through the array.
  std::mt19937 rng(7);
  std::shuffle(g.triangles.begin(), g.triangles.end(), rng);
  return g;
}

TEST(MeshBuild, TopologyEqualsBruteForceDefinitions) {
  const MeshGeometry geometry = trickyMesh();
  const Mesh mesh(geometry);
  const int n = mesh.vertexCount();
  ASSERT_GT(n, 2 * 4096);
  // Neighbours and faces per vertex by definition (orientation does not change either).
  std::vector<std::set<int>> neighbours(n);
  std::vector<std::vector<Triangle>> facesOf(n);
  for (const Triangle& t : geometry.triangles)
    for (int k = 0; k < 3; ++k) {
      neighbours[t[k]].insert(t[(k + 1) % 3]);
      neighbours[t[k]].insert(t[(k + 2) % 3]);
      facesOf[t[k]].push_back(t);
    }
  int boundary = 0, nonManifold = 0;
  for (int v = 0; v < n; ++v) {
    ASSERT_EQ(mesh.valence(v), static_cast<int>(neighbours[v].size())) << "vertex " << v;
    const auto ring = mesh.neighbors(v);
    ASSERT_EQ(std::set<int>(ring.begin(), ring.end()), neighbours[v]) << "vertex " << v;
    for (EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e) {
      const int x = mesh.edgeTarget(e);
      int faces = 0;
      for (const Triangle& t : facesOf[v]) faces += std::count(t.begin(), t.end(), x);
      ASSERT_EQ(mesh.edgeFaceCount(e), faces) << "edge " << v << " -> " << x;
      if (v < x) {
        boundary += faces == 1;
        nonManifold += faces > 2;
      }
    }
  }
  EXPECT_EQ(mesh.boundaryEdgeCount(), boundary);
  EXPECT_EQ(mesh.nonManifoldEdgeCount(), nonManifold);
  EXPECT_EQ(nonManifold, 1);  // the fin's edge

  // Components: a search seeded in vertex order numbers them by their smallest vertex, the
  // ones with triangles first, then the isolated vertices in order.
  std::vector<int> component(n, -1);
  int next = 0;
  for (int s = 0; s < n; ++s) {
    if (component[s] >= 0 || neighbours[s].empty()) continue;
    std::vector<int> stack = {s};
    component[s] = next;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int w : neighbours[u])
        if (component[w] < 0) {
          component[w] = next;
          stack.push_back(w);
        }
    }
    ++next;
  }
  EXPECT_EQ(mesh.componentCount(), next);
  EXPECT_EQ(next, 3);  // grid with fin, fan, bowtie
  int isolated = 0;
  for (int v = 0; v < n; ++v)
    if (component[v] < 0) component[v] = next + isolated++;
  EXPECT_EQ(mesh.isolatedVertexCount(), isolated);
  EXPECT_EQ(isolated, 2);
  for (int v = 0; v < n; ++v) ASSERT_EQ(mesh.componentOf(v), component[v]) << "vertex " << v;

  // Mean edge length, bit for bit, in edge_length_sum.h's order: a vertex's upper neighbours
  // in increasing id, vertices in order within blocks of kEdgeLengthBlock, blocks in order.
  double sum = 0.0, block = 0.0;
  for (int u = 0; u < n; ++u) {
    if (u % kEdgeLengthBlock == 0) sum += std::exchange(block, 0.0);
    std::vector<int> upper;
    for (int w : mesh.neighbors(u))
      if (u < w) upper.push_back(w);
    std::sort(upper.begin(), upper.end());
    double vertexSum = 0.0;
    for (int w : upper) vertexSum += (mesh.point(u) - mesh.point(w)).norm();
    block += vertexSum;
  }
  sum += block;
  EXPECT_EQ(mesh.meanEdgeLength(), sum / mesh.undirectedEdgeCount());
}

TEST(MeshBuild, OneAndTwoThreadsBuildTheSameMesh) {
  const MeshGeometry geometry = trickyMesh();
  setenv("MESHWIRE_THREADS", "1", 1);
  const Mesh one(geometry);
  setenv("MESHWIRE_THREADS", "2", 1);
  const Mesh two(geometry);
  unsetenv("MESHWIRE_THREADS");
  EXPECT_EQ(one.triangles(), two.triangles());
  EXPECT_EQ(one.edgeOffsets(), two.edgeOffsets());
  EXPECT_EQ(one.edgeTargets(), two.edgeTargets());
  EXPECT_EQ(one.flippedFaceCount(), two.flippedFaceCount());
  EXPECT_GT(one.flippedFaceCount(), 0);
  EXPECT_EQ(one.meanEdgeLength(), two.meanEdgeLength());
  for (int v = 0; v < one.vertexCount(); ++v) {
    const auto a = one.ringFaces(v), b = two.ringFaces(v);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "vertex " << v;
    ASSERT_EQ(one.componentOf(v), two.componentOf(v));
    ASSERT_EQ(one.isBoundaryVertex(v), two.isBoundaryVertex(v));
    ASSERT_EQ(one.isNonManifoldVertex(v), two.isNonManifoldVertex(v));
  }
  for (int c = 0; c < one.componentCount(); ++c)
    EXPECT_EQ(one.isComponentOrientable(c), two.isComponentOrientable(c));
}

}  // namespace
}  // namespace meshwire::core
