// runDragBench: seeds on a length-only path (fixed random start), the middle one dragged on a
// random walk around its place, every move timed from the edit call to the updated geometry.
#include "drag_bench.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "core/wrap/live_path.h"
#include "core/wrap/shortest_path_tree.h"
#include "ui/app/app_controller.h"

namespace meshwire::app {
namespace {

using Clock = std::chrono::steady_clock;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

nlohmann::json runDragBench(ui::AppController& controller, int moves) {
  constexpr int kEdgesPerSide = 100;
  ui::Document& doc = controller.document();
  const core::Mesh& mesh = doc.mesh();
  nlohmann::json out;
  out["vertices"] = mesh.vertexCount();
  out["triangles"] = mesh.triangleCount();

  // A length-only path of 2 * kEdgesPerSide edges from a random vertex (fixed seed).
  std::vector<float> lengths(static_cast<size_t>(mesh.directedEdgeCount()));
  for (core::VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (core::EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
      lengths[static_cast<size_t>(e)] =
          static_cast<float>((mesh.point(mesh.edgeTarget(e)) - mesh.point(u)).norm());
  std::mt19937 random(11);
  std::uniform_int_distribution<int> anyVertex(0, mesh.vertexCount() - 1);
  std::vector<core::VertexId> path;
  core::ShortestPathTree tree(mesh);
  for (int attempt = 0; attempt < 50 && path.size() < 2 * kEdgesPerSide + 1; ++attempt) {
    tree.reset(lengths, anyVertex(random));
    tree.growAll();
    // The settled vertex farthest in hops, cut to the wanted length.
    const auto settled = tree.settledVertices();
    if (settled.empty()) continue;
    path = tree.pathTo(settled.back());
  }
  if (path.size() < 2 * kEdgesPerSide + 1) {
    out["error"] = "no path of " + std::to_string(2 * kEdgesPerSide) + " edges";
    return out;
  }
  path.resize(2 * kEdgesPerSide + 1);
  const core::VertexId first = path.front(), middle = path[kEdgesPerSide], last = path.back();

  ui::ToolSettings tools = doc.toolSettings();
  const ui::ToolSettings saved = tools;
  tools.method = core::WrapMethod::Livewire;
  tools.snap = false;
  doc.setToolSettings(tools);
  doc.cancelFeature();
  for (core::VertexId v : {first, middle, last}) {
    doc.hover(v);
    doc.placeSeed();
  }
  doc.finishFeature();
  const int feature = static_cast<int>(doc.features().size()) - 1;
  out["seed_vertices"] = {first, middle, last};

  // The drag: a random walk of one edge a move, kept within a few rings of the middle seed.
  std::vector<core::VertexId> walk;
  core::VertexId at = middle;
  const double reach = 6.0 * mesh.meanEdgeLength();
  for (int i = 0; i < moves; ++i) {
    const int degree = mesh.edgeEnd(at) - mesh.edgeBegin(at);
    if (degree == 0) break;
    std::uniform_int_distribution<int> pick(0, degree - 1);
    core::VertexId next = mesh.edgeTarget(mesh.edgeBegin(at) + pick(random));
    if ((mesh.point(next) - mesh.point(middle)).norm() > reach) next = middle;
    at = next;
    walk.push_back(at);
  }
  std::vector<double> times, editorTimes;
  if (feature >= 0) {
    // The editor alone on the same feature and walk: the share of the move that is routing.
    core::LivePath editor(mesh, doc.fields().weight);
    editor.load(doc.features()[static_cast<size_t>(feature)].core());
    for (core::VertexId v : walk) {
      const auto start = Clock::now();
      editor.dragSeed(1, v);
      editorTimes.push_back(
          std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
  }
  if (feature >= 0 && doc.beginSeedDrag(feature, 1)) {
    for (core::VertexId v : walk) {
      const auto start = Clock::now();
      doc.dragSeedTo(v);  // re-routes both segments; the scene updates on the change
      times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    doc.endSeedDrag();
  }
  doc.setToolSettings(saved);
  out["moves"] = times.size();
  out["drag_median_ms"] = quantile(times, 0.5);
  out["drag_p90_ms"] = quantile(times, 0.9);
  out["editor_move_median_ms"] = quantile(editorTimes, 0.5);
  out["edges_per_side"] = kEdgesPerSide;
  return out;
}

}  // namespace meshwire::app
