// Fixtures of the headless document tests.
#include "tests/document/document_test_util.h"

#include "core/fields/mesh_fields.h"
#include "core/sample/crease_block_generator.h"
#include "core/sample/molar_generator.h"
#include "tests/support/test_meshes.h"
#include "vtkfilters/read_mesh.h"

namespace meshwire::test {

std::optional<core::LoadedMesh> loadCgalMesh(const std::string& name) {
  const std::string path = cgalMesh(name);
  if (path.empty()) return std::nullopt;
  return vtk::readMesh(path);
}

core::LoadedMesh generatedMolar() {
  return core::makeLoadedMesh("molar.off", core::generateMolar({}).geometry);
}

core::LoadedMesh generatedCreaseBlock() {
  return core::makeLoadedMesh("crease-block.off", core::generateCreaseBlock({}).geometry);
}

void openInDocument(ui::Document& document, core::LoadedMesh mesh) {
  document.setMesh(std::move(mesh));
  document.updateFields();
  document.fieldsUpdated();
}

namespace {

// The clicks of a scripted GUI session: a hover and a seed at each pick (livelane: the first
// only, the rest is the cursor walk), then finish or close.
template <typename Pick>
bool clickThrough(ui::Document& document, core::WrapMethod method, bool snap, bool closed,
                  const std::vector<Pick>& picks) {
  ui::ToolSettings tools = document.toolSettings();
  tools.method = method;
  tools.snap = snap;
  document.setToolSettings(tools);
  const bool lane = method == core::WrapMethod::Livelane;
  for (size_t i = 0; i < picks.size(); ++i) {
    document.hover(picks[i]);
    if ((!lane || i == 0) && !document.placeSeed()) return false;
  }
  return closed ? document.closeFeature() : document.finishFeature();
}

}  // namespace

bool traceInDocument(ui::Document& document, core::WrapMethod method, bool snap, bool closed,
                     const std::vector<core::VertexId>& vertices) {
  return clickThrough(document, method, snap, closed, vertices);
}

bool traceInDocumentAt(ui::Document& document, core::WrapMethod method, bool snap, bool closed,
                       const std::vector<core::SurfacePoint>& points) {
  return clickThrough(document, method, snap, closed, points);
}

namespace {

// `meshwire-cli trace` with the default fields: seeds at vertices (livelane: the cursor walk)
// or at surface points (--seed-points).
template <typename Input>
core::TracedFeature traceLikeCli(const core::Mesh& mesh, core::WrapMethod method, bool snap,
                                 bool closed, const std::vector<Input>& input,
                                 core::RefineMode refine, bool cursorMode) {
  const core::FieldOptions options;
  core::MeshFields fields(mesh, options);
  const core::FieldSet& set = fields.update();
  core::FeatureRequest request;
  request.method = method;
  request.closed = closed;
  request.snap = snap;
  request.windowRadius = 8.0 * mesh.meanEdgeLength();
  request.cursorMode = cursorMode;
  request.refine.mode = refine;  // as trace --refine does it
  request.cost = options.cost;
  core::FeatureTracer tracer(mesh, set, request);
  return tracer.trace(input);
}

}  // namespace

core::TracedFeature traceAsCliAt(const core::Mesh& mesh, core::WrapMethod method, bool snap,
                                 bool closed, const std::vector<core::SurfacePoint>& points,
                                 core::RefineMode refine) {
  return traceLikeCli(mesh, method, snap, closed, points, refine, false);
}

core::TracedFeature traceAsCli(const core::Mesh& mesh, core::WrapMethod method, bool snap,
                               bool closed, const std::vector<core::VertexId>& vertices,
                               core::RefineMode refine) {
  return traceLikeCli(mesh, method, snap, closed, vertices, refine,
                      method == core::WrapMethod::Livelane);
}

}  // namespace meshwire::test
