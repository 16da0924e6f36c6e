// Snapping reads eq. 5 of an edge from FieldSet::cost when a caller stores it and evaluates
// it on demand otherwise (MeshFields stores none): both must give the same climb.
#include <gtest/gtest.h>

#include "core/fields/edge_costs.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/off_reader.h"
#include "core/wrap/snapping.h"
#include "tests/support/test_meshes.h"

namespace meshwire::core {
namespace {

// Snapping chooses its direction by eq. 5 of the edge: the same climb whether the cost array
// is stored or evaluated on demand, and a stored array really is what it reads.
TEST(SnappingCost, SameClimbWithOrWithoutTheStoredArray) {
  const std::string path = test::cgalMesh("fandisk.off");
  if (path.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  Mesh mesh(readOff(path).geometry);
  FieldOptions options;
  options.cost.wd = 0.9;  // a strong direction term, so the cost and the potential disagree
  MeshFields fields(mesh, options);
  const FieldSet& onDemand = fields.update();
  ASSERT_TRUE(onDemand.cost.empty());
  FieldSet stored = onDemand;
  stored.cost = edgeCostArray(mesh, onDemand);
  FieldSet reversed = stored;
  for (float& c : reversed.cost) c = -c;  // cheapest first: a different climb somewhere
  const SnapOptions snap{.coarseToFine = false};
  int differ = 0, moved = 0;
  for (VertexId v = 0; v < mesh.vertexCount(); v += 3) {
    const SnapResult a = snapVertex(mesh, onDemand, v, snap);
    ASSERT_EQ(a.trajectory, snapVertex(mesh, stored, v, snap).trajectory) << v;
    if (a.moves > 1) ++moved;
    if (a.trajectory != snapVertex(mesh, reversed, v, snap).trajectory) ++differ;
  }
  EXPECT_GT(moved, 0);
  EXPECT_GT(differ, 0);
}

}  // namespace
}  // namespace meshwire::core
