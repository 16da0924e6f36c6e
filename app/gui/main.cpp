// meshwire: the desktop application. `meshwire [MESH] [--session FILE]
// [--screenshot OUT.png]`; with no mesh it opens the bundled synthetic molar.
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <CLI/CLI.hpp>
#include <QApplication>
#include <QDeadlineTimer>
#include <QMessageBox>
#include <QThread>
#include <QWindow>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/huge_page_malloc.h"
#include "core/mesh/errors.h"
#include "drag_bench.h"
#include "hover_bench.h"
#include "meshwire/version.h"
#include "open_bench.h"
#include "ui/app/app_controller.h"
#include "ui/log/log_sink.h"
#include "ui/panels/tools_panel.h"
#include "ui/session/session_file.h"
#include "ui/view/vtk_view_widget.h"
#include "ui/window/main_window.h"

namespace {

// The bundled meshes, relative to this binary (installed or built), not to the checkout.
std::string resourceDir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return MESHWIRE_RESOURCE_RELATIVE;
  return (exe.parent_path() / MESHWIRE_RESOURCE_RELATIVE).lexically_normal().string();
}

struct Args {
  std::string mesh;
  std::string session;
  std::string screenshot;
  std::string dumpSession;
  std::vector<std::string> traceSeeds;
  std::vector<std::string> traceSeedPoints;  // F:B1:B2,... as `trace --seed-points`
  std::string method;
  std::string colorBy = "BAC";
  std::string size = "1200x760";
  bool recover = false;
  bool noRecover = false;
  bool finishTrace = false;
  bool closeTrace = false;
  std::optional<bool> snap;  // --snap / --no-snap: the tools panel's snapping
  bool snapKeepSign = false;
  bool colorLinesByBac = false;
  std::string refine;   // --refine feature|none: the tools panel's refinement
  std::string retrace;  // --retrace auto|on|off: the tools panel's second pass
  int benchDrag = 0;
  int benchHover = 0;
  double zoom = 1.0;
  std::string benchOut;
  std::string benchOpen;  // "SEED,HOVER" file vertex ids
};

bool waitExposed(QWidget& widget, int timeoutMs) {
  QDeadlineTimer deadline(timeoutMs);
  while (!deadline.hasExpired()) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    if (widget.windowHandle() != nullptr && widget.windowHandle()->isExposed()) return true;
    QThread::msleep(5);
  }
  return false;
}

std::vector<long long> parseIds(const std::string& text) {
  std::vector<long long> ids;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) ids.push_back(std::stoll(item));
  return ids;
}

// `--trace-seed-points` as `meshwire-cli trace --seed-points` reads it (core's one parser).
std::vector<meshwire::core::SurfacePoint> parseSeedPoints(const meshwire::core::Mesh& mesh,
                                                          const std::string& text) {
  try {
    return meshwire::core::parseSurfacePoints(mesh, text);
  } catch (const meshwire::core::InvalidArgument& e) {
    throw std::runtime_error(std::string("--trace-seed-points: ") + e.what());
  }
}

int run(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  Args args;
  CLI::App cli{"MeshWire: user-steered feature lines on triangle meshes (Yoo & Ha 2005)"};
  cli.set_version_flag("--version", std::string(MESHWIRE_VERSION));
  cli.add_option("mesh", args.mesh,
                 "Mesh file (OFF, OBJ, PLY, STL, VTP, VTK); default: the "
                 "bundled molar");
  cli.add_option("--session", args.session, "Open a saved session (JSON)");
  cli.add_option("--screenshot", args.screenshot, "Render once, write this PNG and exit");
  cli.add_option("--dump-session", args.dumpSession,
                 "Write the session as loaded (after recovery) to this JSON file and exit");
  cli.add_flag("--recover", args.recover,
               "Accept a crash-recovery session without asking (also MESHWIRE_RECOVERY_ACCEPT=1)");
  cli.add_flag("--no-recover", args.noRecover, "Discard a crash-recovery session");
  cli.add_option("--trace-seeds", args.traceSeeds,
                 "Place seeds at these file vertex ids as clicks would (tests and demos); one "
                 "feature per option; the last stays in progress unless --finish-trace or "
                 "--close-trace");
  cli.add_option("--trace-seed-points", args.traceSeedPoints,
                 "Click at these surface points F:B1:B2 (triangle F, barycentric (1-B1-B2, B1, "
                 "B2)) as `meshwire-cli trace --seed-points`; after the --trace-seeds features, "
                 "one feature per option, finished or closed as they are");
  cli.add_flag("--finish-trace", args.finishTrace, "Finish the --trace-seeds features (Enter)");
  cli.add_flag("--close-trace", args.closeTrace, "Close the --trace-seeds features into loops (C)");
  cli.add_option("--method", args.method, "scissors, livewire or livelane");
  cli.add_flag_function(
      "--snap,!--no-snap", [&](int64_t count) { args.snap = count > 0; },
      "Snap the cursor to features (the default) or not, as `meshwire-cli trace --snap`");
  cli.add_flag("--snap-keep-sign", args.snapKeepSign,
               "Later seeds of a feature snap to its first seed's curvature sign, as "
               "`meshwire-cli trace --snap --snap-keep-sign`");
  cli.add_option("--refine", args.refine,
                 "feature (the default) or none: committed lines cross triangles, as "
                 "`meshwire-cli trace --refine`")
      ->check(CLI::IsMember({"feature", "none"}));
  cli.add_option("--retrace", args.retrace,
                 "auto (the default), on or off: committed lines traced again along the crease "
                 "a profile fit finds, as `meshwire-cli trace --retrace`")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  cli.add_flag("--color-lines-by-bac", args.colorLinesByBac,
               "Colour the feature lines by BAC along them (Features panel)");
  cli.add_option("--color-by", args.colorBy,
                 "Point array to colour by (AC, BAC, FeatureMask, "
                 "RGB, or empty for plain)");
  cli.add_option("--size", args.size, "Window size WxH");
  cli.add_option("--zoom", args.zoom, "Camera zoom factor after fitting the mesh")
      ->check(CLI::Range(0.1, 20.0));
  cli.add_option("--bench-hover", args.benchHover,
                 "Synthesise N mouse moves (livewire, livelane), print medians and exit");
  cli.add_option("--bench-drag", args.benchDrag,
                 "Synthesise a seed drag of N mouse moves (livewire), print medians and exit");
  cli.add_option("--bench-open", args.benchOpen,
                 "Open MESH, seed at the first file vertex id, hover the second (SEED,HOVER); "
                 "print the time to that hover's path and the peak RSS as JSON, and exit");
  cli.add_option("--bench-out", args.benchOut,
                 "Write the --bench-hover/--bench-drag JSON here too");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "meshwire: " << e.what() << "\n";
    return 2;
  }
  int width = 1200, height = 760;
  if (std::sscanf(args.size.c_str(), "%dx%d", &width, &height) != 2 || width < 200 ||
      height < 150) {
    std::cerr << "meshwire: --size must be WxH (at least 200x150)\n";
    return 2;
  }

  meshwire::ui::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("meshwire"));
  QApplication::setApplicationName(QStringLiteral("meshwire"));
  meshwire::ui::installVtkLogRouting();

  const bool headless = !args.screenshot.empty() || !args.dumpSession.empty() ||
                        args.benchHover > 0 || args.benchDrag > 0 || !args.benchOpen.empty();
  meshwire::ui::MainWindow window;
  meshwire::ui::AppController controller(&window);
  window.resize(width, height);
  window.show();
  if (!waitExposed(window, 10000)) {
    std::cerr << "meshwire: the window was never shown (no display?)\n";
    return 1;
  }

  // A recovery file left by a session that did not exit cleanly.
  bool recovered = false;
  const char* acceptEnv = std::getenv("MESHWIRE_RECOVERY_ACCEPT");
  const bool autoAccept = args.recover || (acceptEnv != nullptr && std::string(acceptEnv) == "1");
  if (meshwire::ui::AppController::recoveryAvailable() && !args.noRecover) {
    bool accept = autoAccept;
    if (!accept && !headless) {
      accept = QMessageBox::question(
                   &window, QObject::tr("Recover session"),
                   QObject::tr("MeshWire did not exit cleanly last time. Recover the session "
                               "(mesh, parameters, every feature and seed)?\n\n%1")
                       .arg(controller.recoveryFile()),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    }
    if (accept) {
      recovered = controller.loadSession(controller.recoveryFile(), true);
      if (recovered) window.reportStatus(QObject::tr("Recovered the previous session"));
    } else if (!headless) {
      controller.clearRecovery();
    }
  } else if (args.noRecover) {
    controller.clearRecovery();
  }
  // Screenshots and benchmarks never touch the user's recovery file unless recovering.
  if (headless && !recovered) controller.setAutosave(false);

  if (!args.benchOpen.empty()) {
    // Opens the file itself (the way File > Open does), so nothing is loaded before it.
    std::vector<long long> ids;
    try {
      ids = parseIds(args.benchOpen);
    } catch (const std::exception&) {
    }
    if (ids.size() != 2 || args.mesh.empty()) {
      std::cerr << "meshwire: --bench-open needs MESH and two file vertex ids (SEED,HOVER)\n";
      return 2;
    }
    const nlohmann::json result = meshwire::app::runOpenBench(
        controller, QString::fromStdString(args.mesh), ids[0], ids[1], start);
    std::cout << result.dump(2) << "\n";
    if (!args.benchOut.empty()) std::ofstream(args.benchOut) << result.dump(2) << "\n";
    return result.contains("error") ? 3 : 0;
  }
  if (!recovered) {
    bool ok = false;
    if (!args.session.empty()) {
      ok = controller.loadSession(QString::fromStdString(args.session), true);
    } else {
      const std::string mesh = args.mesh.empty() ? resourceDir() + "/molar.off" : args.mesh;
      ok = controller.openMesh(QString::fromStdString(mesh), true);
    }
    if (!ok && headless) {
      std::cerr << "meshwire: nothing to show\n";
      return 3;
    }
  }
  controller.waitForFields();
  if (!args.method.empty() || args.snap || args.colorLinesByBac || !args.refine.empty() ||
      !args.retrace.empty() || args.snapKeepSign) {
    try {
      auto tools = controller.document().toolSettings();
      if (!args.method.empty()) tools.method = meshwire::core::parseWrapMethod(args.method);
      if (args.snap) tools.snap = *args.snap;
      if (args.snapKeepSign) tools.snapOptions.keepFeatureSign = true;
      if (!args.refine.empty()) tools.refine = meshwire::core::parseRefineMode(args.refine);
      if (!args.retrace.empty()) tools.retrace = meshwire::core::parseRetraceMode(args.retrace);
      tools.colorLinesByBac = tools.colorLinesByBac || args.colorLinesByBac;
      controller.document().setToolSettings(tools);
      controller.toolsPanel()->setSettings(tools);
    } catch (const std::exception& e) {
      std::cerr << "meshwire: " << e.what() << "\n";
      return 2;
    }
  }
  if (controller.document().fieldsReady())
    window.setColorArray(QString::fromStdString(args.colorBy));

  if (args.zoom != 1.0) {
    window.view()->renderer()->GetActiveCamera()->Zoom(args.zoom);
    window.view()->requestRender();
  }
  const size_t tracedFeatures = args.traceSeeds.size() + args.traceSeedPoints.size();
  if (tracedFeatures > 0 && controller.document().fieldsReady()) {
    auto& doc = controller.document();
    try {
      // Scissors and livewire: every id is a click. Livelane: the ids are the cursor walk,
      // as `trace --method livelane --cursor`: the first is clicked, the rest are hovered,
      // and the last one ends the feature (Enter or C below).
      // Surface points are clicks on a triangle: the seed sits on the point itself.
      const bool lane = doc.toolSettings().method == meshwire::core::WrapMethod::Livelane;
      for (size_t f = 0; f < tracedFeatures; ++f) {
        const bool byPoints = f >= args.traceSeeds.size();
        const char* option = byPoints ? "--trace-seed-points: " : "--trace-seeds: ";
        std::vector<meshwire::core::SurfacePoint> points;
        std::vector<long long> ids;
        if (byPoints)
          points = parseSeedPoints(doc.mesh(), args.traceSeedPoints[f - args.traceSeeds.size()]);
        else
          ids = parseIds(args.traceSeeds[f]);
        const size_t count = byPoints ? points.size() : ids.size();
        for (size_t i = 0; i < count; ++i) {
          if (byPoints) {
            doc.hover(points[i]);
          } else {
            const auto v = doc.loadedMesh().toVertex(ids[i]);
            if (!v)
              throw std::runtime_error("--trace-seeds: vertex " + std::to_string(ids[i]) +
                                       " out of range");
            doc.hover(*v);
          }
          if ((!lane || i == 0) && !doc.placeSeed())
            throw std::runtime_error(option + doc.lastError());
          QApplication::processEvents();
        }
        const bool last = f + 1 == tracedFeatures;
        if (args.closeTrace) {
          if (!doc.closeFeature()) throw std::runtime_error("--close-trace: " + doc.lastError());
        } else if (args.finishTrace || !last) {
          doc.finishFeature();
        }
      }
      doc.clearHover();
    } catch (const std::exception& e) {
      std::cerr << "meshwire: " << e.what() << "\n";
      return 2;
    }
  }

  int status = 0;
  // A benchmark mode prints its JSON (and writes it to --bench-out); exit 3 without fields.
  auto runBench = [&](int moves, auto bench) {
    if (moves <= 0) return true;
    if (!controller.document().fieldsReady()) {
      std::cerr << "meshwire: no fields to benchmark\n";
      return false;
    }
    const nlohmann::json result = bench(controller, moves);
    std::cout << result.dump(2) << "\n";
    if (!args.benchOut.empty()) {
      std::ofstream out(args.benchOut);
      out << result.dump(2) << "\n";
      if (!out) {
        std::cerr << "meshwire: cannot write " << args.benchOut << "\n";
        status = 5;
      }
    }
    return true;
  };
  if (!runBench(args.benchDrag, meshwire::app::runDragBench) ||
      !runBench(args.benchHover, meshwire::app::runHoverBench))
    return 3;
  if (!args.dumpSession.empty() &&
      !controller.saveSession(QString::fromStdString(args.dumpSession))) {
    std::cerr << "meshwire: cannot write " << args.dumpSession << "\n";
    status = 5;
  }
  if (!args.screenshot.empty()) {
    QApplication::processEvents();
    if (!window.saveScreenshot(QString::fromStdString(args.screenshot))) {
      std::cerr << "meshwire: cannot write screenshot " << args.screenshot << "\n";
      status = 5;
    }
  }
  if (headless) {
    if (recovered) controller.clearRecovery();
    return status;
  }
  const int code = QApplication::exec();
  // A clean exit: nothing to recover next time.
  controller.clearRecovery();
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  meshwire::app::useHugePageMalloc(argv);
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "meshwire: " << e.what() << "\n";
    return 1;
  }
}
