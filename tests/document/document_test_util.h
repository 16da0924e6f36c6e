// Shared by the headless document tests: meshes loaded as the GUI loads them, a Document with
// its fields computed, and the CLI's own trace (core::FeatureTracer) for comparison.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/feature/feature_tracer.h"
#include "core/mesh/loaded_mesh.h"
#include "ui/document/document.h"

namespace meshwire::test {

// A CGAL sample mesh through vtk::readMesh (nullopt when libcgal-demo is missing), or the
// project's generated molar / crease block.
std::optional<core::LoadedMesh> loadCgalMesh(const std::string& name);
core::LoadedMesh generatedMolar();
core::LoadedMesh generatedCreaseBlock();

// Takes the mesh and computes the default fields, as opening a file in the GUI does.
void openInDocument(ui::Document& document, core::LoadedMesh mesh);
// Traces as the GUI's --trace-seeds does: scissors/livewire click every vertex; livelane
// clicks the first and hovers the rest (the cursor walk); then Enter, or C when closed.
// Returns false (with document.lastError()) when an action failed.
bool traceInDocument(ui::Document& document, core::WrapMethod method, bool snap, bool closed,
                     const std::vector<core::VertexId>& vertices);
// What `meshwire-cli trace` runs for the same request (default options, snapping as the CLI's
// defaults, window 8 L).
core::TracedFeature traceAsCli(const core::Mesh& mesh, core::WrapMethod method, bool snap,
                               bool closed, const std::vector<core::VertexId>& vertices,
                               core::RefineMode refine = core::RefineMode::None);

// The same at surface points (the GUI's clicks on a triangle): each point is hovered as a pick
// (its nearest corner, the point kept) and clicked as --trace-seeds clicks its vertices.
bool traceInDocumentAt(ui::Document& document, core::WrapMethod method, bool snap, bool closed,
                       const std::vector<core::SurfacePoint>& points);
// `meshwire-cli trace --seed-points` for those points (refinement on, as its default).
core::TracedFeature traceAsCliAt(const core::Mesh& mesh, core::WrapMethod method, bool snap,
                                 bool closed, const std::vector<core::SurfacePoint>& points,
                                 core::RefineMode refine = core::RefineMode::Feature);

}  // namespace meshwire::test
