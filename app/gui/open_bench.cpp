// Open to first hover, as a technician feels it: the file opened the way File > Open does
// (fields on the worker thread), the first frame with the mesh, then the seed and the hover.
#include "open_bench.h"

#include <sys/resource.h>
#include <unistd.h>

#include <QApplication>
#include <algorithm>
#include <fstream>

#include "core/wrap/feature_path.h"
#include "ui/app/app_controller.h"
#include "ui/view/cell_pick.h"
#include "ui/view/vtk_view_widget.h"
#include "ui/window/main_window.h"

namespace meshwire::app {
namespace {

// Resident set now (not the peak), for where the open's memory goes.
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0.0, resident = 0.0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace

nlohmann::json runOpenBench(ui::AppController& controller, const QString& path,
                            long long seedFileId, long long hoverFileId,
                            std::chrono::steady_clock::time_point start) {
  using Clock = std::chrono::steady_clock;
  auto since = [&] {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  nlohmann::json out;
  out["file"] = path.toStdString();
  const double beforeOpen = since();
  ui::VtkViewWidget* view = controller.window()->view();
  if (!controller.openMesh(path, false)) {
    out["error"] = "cannot open the mesh";
    return out;
  }
  out["opened_ms"] = since();
  out["rss_after_open_bytes"] = residentBytes();
  // The first frame that shows the mesh: the window paints it during the open (the pipeline
  // panel's relayout); a grab would render a second one that no user waits for.
  if (view->framesPainted() > controller.window()->framesBeforeMesh()) {
    out["first_frame_ms"] =
        std::chrono::duration<double, std::milli>(view->lastFrameEnd() - start).count();
    out["first_frame"] = "painted by the open";
  } else {
    view->grabFrame();
    out["first_frame_ms"] = since();
    out["first_frame"] = "grabbed";
  }
  out["rss_after_first_frame_bytes"] = residentBytes();
  if (!controller.waitForFields(600000) || !controller.document().fieldsReady()) {
    out["error"] = "the fields were not computed";
    return out;
  }
  out["fields_ready_ms"] = since();
  // A user's first hover picks the surface: the locator (built on its own thread) counts.
  out["rss_after_fields_bytes"] = residentBytes();
  controller.window()->picker()->waitUntilReady();
  out["locator_ready_ms"] = since();
  out["rss_after_locator_bytes"] = residentBytes();
  ui::Document& doc = controller.document();
  // Livewire: the hover's path runs from the seed to the cursor whatever the distance (a
  // livelane path stops at its window).
  ui::ToolSettings tools = doc.toolSettings();
  tools.method = core::WrapMethod::Livewire;
  doc.setToolSettings(tools);
  const auto seed = doc.loadedMesh().toVertex(seedFileId);
  const auto target = doc.loadedMesh().toVertex(hoverFileId);
  if (!seed || !target) {
    out["error"] = "a bench vertex is out of range";
    return out;
  }
  const double beforeSeed = since();
  doc.hover(*seed);
  if (!doc.placeSeed()) {
    out["error"] = "placing the seed failed: " + doc.lastError();
    return out;
  }
  const double seedPlaced = since();
  const ui::Hover& hover = doc.hover(*target);
  const double firstHover = since();
  // The seed's part (its hover and the shortest-path tree it grows) and the hover's own.
  out["seed_ms"] = seedPlaced - beforeSeed;
  out["hover_ms"] = firstHover - seedPlaced;
  out["first_hover_ms"] = firstHover;
  out["open_to_first_hover_ms"] = firstHover - beforeOpen;
  out["path_vertices"] = hover.livePath.size();
  if (hover.livePath.empty()) out["error"] = "the hover returned no path";
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  // The process's CPU time to the first hover (every thread): steadier than the wall time
  // when other jobs share the two cores.
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
  out["cpu_to_first_hover_ms"] = ms(usage.ru_utime) + ms(usage.ru_stime);
  const double peakBytes = static_cast<double>(usage.ru_maxrss) * 1024.0;
  out["peak_rss_bytes"] = peakBytes;
  out["vertices"] = doc.mesh().vertexCount();
  out["peak_rss_bytes_per_vertex"] = peakBytes / std::max(1, doc.mesh().vertexCount());
  return out;
}

}  // namespace meshwire::app
