#include "hover_bench.h"

#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <algorithm>
#include <chrono>
#include <random>

#include "core/wrap/shortest_path_tree.h"
#include "ui/app/app_controller.h"
#include "ui/interaction/feature_scene.h"
#include "ui/interaction/wire_interactor_style.h"
#include "ui/view/cell_pick.h"
#include "ui/view/vtk_view_widget.h"
#include "ui/window/main_window.h"

namespace meshwire::app {

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

std::array<int, 2> project(vtkRenderer* renderer, const core::Vec3& p) {
  renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  return {static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1]))};
}

}  // namespace

nlohmann::json runHoverBench(ui::AppController& controller, int moves) {
  ui::Document& doc = controller.document();
  ui::MainWindow* window = controller.window();
  ui::VtkViewWidget* view = window->view();
  vtkRenderer* renderer = view->renderer();
  const core::Mesh& mesh = doc.mesh();
  view->grabFrame();  // camera clipping range and window size as shown

  // Two far-apart vertices that the picker sees (fixed random seed).
  std::mt19937 random(7);
  std::uniform_int_distribution<int> pickVertex(0, mesh.vertexCount() - 1);
  std::vector<core::VertexId> visible;
  for (int i = 0; i < 600 && visible.size() < 200; ++i) {
    const core::VertexId v = pickVertex(random);
    const auto xy = project(renderer, mesh.point(v));
    const auto hit = window->picker()->pick(xy[0], xy[1], renderer);
    if (hit && hit->vertexId == v) visible.push_back(v);
  }
  core::VertexId a = -1, b = -1;
  double far = -1.0;
  for (size_t i = 0; i < visible.size(); ++i)
    for (size_t j = i + 1; j < visible.size(); ++j) {
      const double d = (mesh.point(visible[i]) - mesh.point(visible[j])).norm();
      if (d > far && mesh.componentOf(visible[i]) == mesh.componentOf(visible[j])) {
        far = d;
        a = visible[i];
        b = visible[j];
      }
    }
  nlohmann::json out;
  out["vertices"] = mesh.vertexCount();
  out["triangles"] = mesh.triangleCount();
  if (a < 0) {
    out["error"] = "no two visible vertices";
    return out;
  }
  // By vertex, not by edge: the mesh derives an edge's source by binary search.
  std::vector<float> lengths(static_cast<size_t>(mesh.directedEdgeCount()));
  for (core::VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (core::EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
      lengths[static_cast<size_t>(e)] =
          static_cast<float>((mesh.point(mesh.edgeTarget(e)) - mesh.point(u)).norm());
  core::ShortestPathTree tree(mesh);
  tree.reset(lengths, a);
  tree.growUntilSettled(b);
  const std::vector<core::VertexId> path = tree.pathTo(b);
  // Cursor walk: the path forth and back until `moves` steps.
  std::vector<core::VertexId> walk;
  for (int i = 0; static_cast<int>(walk.size()) < moves; ++i) {
    const int n = static_cast<int>(path.size());
    const int k = (i / (n - 1)) % 2 == 0 ? i % (n - 1) : n - 1 - i % (n - 1);
    walk.push_back(path[static_cast<size_t>(k)]);
  }
  std::vector<std::array<int, 2>> screen;
  for (core::VertexId v : walk) screen.push_back(project(renderer, mesh.point(v)));
  out["path_vertices"] = path.size();
  out["moves"] = walk.size();
  out["snap"] = doc.toolSettings().snap;

  ui::WireInteractorStyle* style = controller.style();
  for (core::WrapMethod method : {core::WrapMethod::Livewire, core::WrapMethod::Livelane}) {
    ui::ToolSettings tools = doc.toolSettings();
    tools.method = method;
    doc.setToolSettings(tools);
    doc.cancelFeature();
    // Pick-inclusive: what a mouse move costs in the app (pick, snap, path, scene update).
    style->hoverAt(screen[0][0], screen[0][1]);
    doc.placeSeed();
    style->clearHoverTimes();
    int withPath = 0;
    for (size_t i = 1; i < screen.size(); ++i) {
      style->hoverAt(screen[i][0], screen[i][1]);
      withPath += doc.lastHover().livePath.size() >= 2 ? 1 : 0;
    }
    const std::vector<double> total = style->hoverTimesMs();
    const int seeds =
        doc.activeFeature()
            ? static_cast<int>(
                  doc.features()[static_cast<size_t>(*doc.activeFeature())].seeds.size())
            : 0;
    // Model only: document hover + scene geometry for the vertex itself (no pick).
    doc.cancelFeature();
    doc.hover(walk[0]);
    doc.placeSeed();
    std::vector<double> model;
    for (size_t i = 1; i < walk.size(); ++i) {
      const auto t0 = Clock::now();
      doc.hover(walk[i]);
      controller.scene()->updateLive(doc);
      model.push_back(ms(t0, Clock::now()));
    }
    doc.cancelFeature();
    out[core::toString(method)] = {{"hover_median_ms", quantile(total, 0.5)},
                                   {"hover_p90_ms", quantile(total, 0.9)},
                                   {"hover_max_ms", quantile(total, 1.0)},
                                   {"model_median_ms", quantile(model, 0.5)},
                                   {"model_p90_ms", quantile(model, 0.9)},
                                   {"hovers_with_path", withPath},
                                   {"seeds_at_end", seeds}};
  }
  std::vector<double> renders;
  for (int i = 0; i < 15; ++i) {
    const auto t0 = Clock::now();
    view->grabFrame();
    renders.push_back(ms(t0, Clock::now()));
  }
  out["render_median_ms"] = quantile(renders, 0.5);
  out["render_note"] = "grabFrame: paintGL render + readback, Mesa llvmpipe under Xvfb";
  return out;
}

}  // namespace meshwire::app
