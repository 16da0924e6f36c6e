// The edge term over its local peak (core/fields/local_peak.h): against a brute-force reading
// of the definition, and the two properties the default cost relies on (crests read 1, terms
// away from any peak above the floor keep the robust reading).
#include "core/fields/local_peak.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// A strong band along x = 12 (crest 2) and a weak one along x = 3 (crest 0.5, below the
// floor 1), symmetric: a function of the edge's midpoint.
std::vector<float> twoBands(const Mesh& mesh) {
  std::vector<float> term(mesh.directedEdgeCount());
  for (VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const double x = 0.5 * (mesh.point(u).x() + mesh.point(mesh.edgeTarget(e)).x());
      term[e] = static_cast<float>(2.0 * std::exp(-0.5 * (x - 12.0) * (x - 12.0)) +
                                   0.5 * std::exp(-0.5 * (x - 3.0) * (x - 3.0)));
    }
  return term;
}

// Every vertex within `hops` edges of v.
std::set<VertexId> ball(const Mesh& mesh, VertexId v, int hops) {
  std::set<VertexId> seen{v};
  std::vector<VertexId> front{v};
  for (int h = 0; h < hops; ++h) {
    std::vector<VertexId> next;
    for (VertexId w : front)
      for (VertexId x : mesh.neighbors(w))
        if (seen.insert(x).second) next.push_back(x);
    front = next;
  }
  return seen;
}

TEST(LocalPeak, IsTheTermOverTheLargestWithinTheRingsNotBelowTheFloor) {
  const Mesh mesh(test::grid(20, 12, true));
  const std::vector<float> term = twoBands(mesh);
  const float floorValue = 1.0f;
  for (int rings : {1, 2, 4}) {
    std::vector<float> peak = term;
    divideByLocalPeak(mesh, peak, floorValue, rings);
    for (VertexId u = 0; u < mesh.vertexCount(); ++u)
      for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
        const VertexId v = mesh.edgeTarget(e);
        // Ring 1 is the edges at either endpoint: vertices within rings - 1 hops of u or v.
        float largest = floorValue;
        std::set<VertexId> near = ball(mesh, u, rings - 1);
        near.merge(ball(mesh, v, rings - 1));
        for (VertexId w : near)
          for (EdgeId c = mesh.edgeBegin(w); c < mesh.edgeEnd(w); ++c)
            largest = std::max(largest, term[c]);
        ASSERT_FLOAT_EQ(peak[e], std::min(1.0f, term[e] / largest)) << rings;
        ASSERT_EQ(peak[e], peak[mesh.findEdge(v, u)]) << rings;
      }
  }
}

TEST(LocalPeak, CrestsReadOneAndTheWeakBandKeepsTheRobustReading) {
  const Mesh mesh(test::grid(20, 12, true));
  const std::vector<float> term = twoBands(mesh);
  std::vector<float> peak = term;
  divideByLocalPeak(mesh, peak, 1.0f, 4);
  int crests = 0;
  for (VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const Vec3 a = mesh.point(u), b = mesh.point(mesh.edgeTarget(e));
      const double x = 0.5 * (a.x() + b.x());
      if (a.x() == 12.0 && b.x() == 12.0) {  // on the strong crest: the largest term there
        EXPECT_FLOAT_EQ(peak[e], 1.0f);
        ++crests;
      }
      // The weak band is more than 4 rings from the strong one: term / floor, as `robust`.
      if (x <= 5.0) {
        EXPECT_FLOAT_EQ(peak[e], term[e]);
      }
      // The strong band's flank keeps its profile instead of clamping flat at 1.
      if (std::abs(x - 13.0) < 1e-9) {
        EXPECT_NEAR(peak[e], std::exp(-0.5), 1e-5);
      }
    }
  EXPECT_GT(crests, 0);
}

TEST(LocalPeak, VertexValuesOverTheLargestWithinTheRingsNotBelowTheFloor) {
  const Mesh mesh(test::grid(20, 12, true));
  std::vector<float> values(mesh.vertexCount());
  for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
    const double x = mesh.point(v).x();
    values[v] = static_cast<float>(2.0 * std::exp(-0.5 * (x - 12.0) * (x - 12.0)) +
                                   0.5 * std::exp(-0.5 * (x - 3.0) * (x - 3.0)));
  }
  for (int rings : {1, 4}) {
    std::vector<float> peak = values;
    divideVerticesByLocalPeak(mesh, peak, 1.0f, rings);
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
      float largest = 1.0f;
      for (VertexId w : ball(mesh, v, rings)) largest = std::max(largest, values[w]);
      ASSERT_FLOAT_EQ(peak[v], std::min(1.0f, values[v] / largest)) << rings;
      if (mesh.point(v).x() == 12.0) {
        ASSERT_FLOAT_EQ(peak[v], 1.0f);  // the crest
      }
      if (rings == 4 && mesh.point(v).x() <= 5.0) {
        ASSERT_FLOAT_EQ(peak[v], values[v]);
      }
    }
  }
}

TEST(LocalPeak, NoFloorLeavesTheTermUntouched) {
  const Mesh mesh(test::grid(6, 6, true));
  const std::vector<float> term = twoBands(mesh);
  std::vector<float> same = term;
  divideByLocalPeak(mesh, same, 0.0f, 4);
  EXPECT_EQ(same, term);
}

}  // namespace
}  // namespace meshwire::core
