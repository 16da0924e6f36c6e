// Livelane cursor walks (fixed random seeds) on real and generated meshes: no finished feature
// has a spike (u -> a -> u) or visits a vertex twice (ALGORITHMS.md section 5). The walks move
// steadily in one direction, as a hand tracing a line does, so a simple route always exists.
#include <gtest/gtest.h>

#include <random>

#include "core/fields/mesh_fields.h"
#include "core/mesh/off_reader.h"
#include "core/sample/crease_block_generator.h"
#include "core/sample/molar_generator.h"
#include "core/wrap/live_path.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// From a random vertex, `steps` moves to a neighbour that advances along a random direction
// (tangent at the start), choosing at random among the advancing ones: a wobbly stroke.
std::vector<VertexId> cursorWalk(const Mesh& mesh, std::mt19937& random, int steps) {
  std::uniform_int_distribution<int> anyVertex(0, mesh.vertexCount() - 1);
  VertexId at = anyVertex(random);
  while (mesh.edgeEnd(at) == mesh.edgeBegin(at)) at = anyVertex(random);
  std::normal_distribution<double> gauss;
  Vec3 direction(gauss(random), gauss(random), gauss(random));
  direction.normalize();
  std::vector<VertexId> walk{at};
  for (int i = 0; i < steps; ++i) {
    std::vector<VertexId> ahead;
    for (EdgeId e = mesh.edgeBegin(at); e < mesh.edgeEnd(at); ++e) {
      const VertexId v = mesh.edgeTarget(e);
      if ((mesh.point(v) - mesh.point(at)).dot(direction) > 0.0)
        ahead.push_back(v);
    }
    if (ahead.empty()) break;
    at = ahead[std::uniform_int_distribution<size_t>(0, ahead.size() - 1)(random)];
    walk.push_back(at);
  }
  return walk;
}

struct Checked {
  int features = 0;
  int autoSeeds = 0;
};

Checked checkWalks(const Mesh& mesh, uint32_t seed, int walks) {
  MeshFields fields(mesh);
  const FieldSet& set = fields.update();
  std::mt19937 random(seed);
  Checked checked;
  for (int k = 0; k < walks; ++k) {
    const std::vector<VertexId> stroke = cursorWalk(mesh, random, 80);
    if (stroke.size() < 10) continue;
    // Mouse events arrive every few vertices, and a fast hand jumps far past the window.
    const size_t stride = std::uniform_int_distribution<size_t>(1, 40)(random);
    std::vector<VertexId> walk;
    for (size_t i = 0; i < stroke.size(); i += stride) walk.push_back(stroke[i]);
    if (walk.back() != stroke.back()) walk.push_back(stroke.back());
    TraceResult r = traceFeature(mesh, set, {.method = WrapMethod::Livelane, .cursor = walk});
    if (!r.found) continue;
    ++checked.features;
    checked.autoSeeds += static_cast<int>(r.autoSeeds.size());
    const auto& p = r.vertexPath;
    for (size_t i = 1; i + 1 < p.size(); ++i)
      EXPECT_NE(p[i - 1], p[i + 1]) << "spike at " << p[i] << ", walk " << k;
    EXPECT_TRUE(r.repeatedVertices.empty()) << r.repeatedVertices.size() << " repeats, walk " << k;
  }
  return checked;
}

TEST(LivelaneSimplePaths, GeneratedMolarAndCreaseBlock) {
  const Checked molar = checkWalks(Mesh(generateMolar({}).geometry), 3, 40);
  const Checked block = checkWalks(Mesh(generateCreaseBlock({}).geometry), 5, 40);
  EXPECT_GE(molar.features, 20);
  EXPECT_GE(block.features, 20);
  // The walks outrun the window: automatic seeds are placed, so the rule is exercised.
  EXPECT_GT(molar.autoSeeds + block.autoSeeds, 100);
}

TEST(LivelaneSimplePaths, RealCgalMeshes) {
  int meshes = 0;
  for (const char* name : {"fandisk.off", "anchor_dense.off", "joint.off", "rotor.off"}) {
    const std::string path = test::cgalMesh(name);
    if (path.empty()) continue;
    OffData off = readOff(path);
    const Checked c = checkWalks(Mesh(std::move(off.geometry)), 11, 30);
    EXPECT_GE(c.features, 10) << name;
    ++meshes;
  }
  if (meshes == 0) GTEST_SKIP() << "libcgal-demo not installed";
}

}  // namespace
}  // namespace meshwire::core
