// The real window driven by synthesised mouse and key events on a generated molar: the cursor
// snaps where core::snapVertex says, the live path is core's, livelane features close and
// export to VTP, regions export, undo/redo and sessions round-trip, and the frame shows the
// mesh and the feature line in its colour.
#include "ui/app/app_controller.h"

#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkXMLPolyDataReader.h>

#include <QApplication>
#include <QMouseEvent>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "core/wrap/live_path.h"
#include "core/wrap/snapping.h"
#include "gui_test_registry.h"
#include "gui_test_support.h"
#include "ui/interaction/feature_scene.h"
#include "ui/panels/features_panel.h"
#include "ui/session/session_file.h"
#include "ui/view/cell_pick.h"
#include "ui/view/vtk_view_widget.h"
#include "ui/window/main_window.h"

using meshwire::core::VertexId;
namespace core = meshwire::core;
namespace ui = meshwire::ui;

class AppControllerTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::unique_ptr<ui::MainWindow> window_;
  ui::AppController* controller_ = nullptr;
  core::SampleMesh molar_;
  QString meshPath_;

  ui::Document& doc() { return controller_->document(); }
  ui::VtkViewWidget* view() { return window_->view(); }

  // The widget position (logical pixels, top-left origin) where vertex v is drawn.
  QPointF widgetPos(VertexId v) {
    vtkRenderer* renderer = view()->renderer();
    const core::Vec3& p = doc().mesh().point(v);
    renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    const double ratio = view()->devicePixelRatioF();
    const double deviceHeight = std::lround(view()->height() * ratio);
    return {std::round(d[0]) / ratio, (deviceHeight - 1.0 - std::round(d[1])) / ratio};
  }

  // Whether the picker sees v at its own projected pixel (not hidden, not beside a neighbour).
  bool pickable(VertexId v) {
    const QPoint display = view()->toVtkDisplay(widgetPos(v));
    const auto hit = window_->picker()->pick(display.x(), display.y(), view()->renderer());
    return hit && hit->vertexId == v;
  }

  void send(QEvent::Type type, const QPointF& pos, Qt::MouseButton button,
            Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    const Qt::MouseButtons buttons = type == QEvent::MouseButtonPress ? button : Qt::NoButton;
    QMouseEvent event(type, pos, view()->mapToGlobal(pos), button, buttons, modifiers);
    QApplication::sendEvent(view(), &event);
  }
  void moveTo(VertexId v) { send(QEvent::MouseMove, widgetPos(v), Qt::NoButton); }
  void clickAt(VertexId v, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    const QPointF pos = widgetPos(v);
    send(QEvent::MouseMove, pos, Qt::NoButton, modifiers);
    send(QEvent::MouseButtonPress, pos, Qt::LeftButton, modifiers);
    send(QEvent::MouseButtonRelease, pos, Qt::LeftButton, modifiers);
  }
  void key(Qt::Key k) { QTest::keyClick(view(), k); }

  // The mesh vertex nearest to a point.
  VertexId nearestVertex(const core::Vec3& p) {
    const core::Mesh& mesh = doc().mesh();
    VertexId best = 0;
    for (VertexId v = 1; v < mesh.vertexCount(); ++v)
      if ((mesh.point(v) - p).squaredNorm() < (mesh.point(best) - p).squaredNorm()) best = v;
    return best;
  }
  int featureIndex(const std::string& name) {
    for (size_t i = 0; i < molar_.featureNames.size(); ++i)
      if (molar_.featureNames[i] == name) return static_cast<int>(i);
    return -1;
  }
  // Vertices nearest to the points at fractions ts of a ground-truth fissure.
  std::vector<VertexId> onFissure(const std::string& name, std::vector<double> ts) {
    const auto& line = molar_.features[static_cast<size_t>(featureIndex(name))];
    std::vector<VertexId> out;
    for (double t : ts)
      out.push_back(
          nearestVertex(line[static_cast<size_t>(t * static_cast<double>(line.size() - 1))]));
    return out;
  }
  void setTools(const std::function<void(ui::ToolSettings&)>& edit) {
    ui::ToolSettings tools = doc().toolSettings();
    edit(tools);
    doc().setToolSettings(tools);
  }
  bool adjacentPath(const std::vector<VertexId>& path) {
    for (size_t i = 1; i < path.size(); ++i)
      if (doc().mesh().findEdge(path[i - 1], path[i]) < 0) return false;
    return true;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    qputenv("MESHWIRE_RECOVERY_FILE", dir_.filePath(QStringLiteral("recovery.json")).toUtf8());
    meshPath_ = dir_.filePath(QStringLiteral("molar60.off"));
    molar_ = meshwire::test::writeSmallMolar(meshPath_.toStdString());
    window_ = std::make_unique<ui::MainWindow>();
    controller_ = new ui::AppController(window_.get());
    window_->resize(1100, 760);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(controller_->openMesh(meshPath_, true));
    QVERIFY(doc().fieldsReady());
    QCOMPARE(window_->colorArray(), QStringLiteral("BAC"));
    view()->grabFrame();  // camera clipping and size as shown
  }

  void cleanupTestCase() { window_.reset(); }

  void init() {
    doc().cancelFeature();
    doc().setFeatures({});
    doc().clearRegion();
    setTools([](ui::ToolSettings& t) { t = ui::ToolSettings{}; });
  }

  void hoverSnapsWhereCoreSnaps() {
    // Vertices a few edges beside the fissures: snapping must climb onto them.
    const core::Mesh& mesh = doc().mesh();
    const core::FieldSet& fields = doc().fields();
    const core::SnapOptions options = doc().toolSettings().snapOptions;
    int moved = 0, checked = 0;
    for (VertexId v = 0; v < mesh.vertexCount() && moved < 12; v += 37) {
      if (!pickable(v)) continue;
      const core::SnapResult expected = core::snapVertex(mesh, fields, v, options);
      moveTo(v);
      const ui::Document::Hover& hover = doc().lastHover();
      QCOMPARE(hover.picked, v);
      QCOMPARE(hover.cursor, expected.end);
      QCOMPARE(hover.trajectory, expected.trajectory);
      // The marker sits at the snapped vertex (lifted along its normal).
      const double* at = controller_->scene()->markerActor()->GetPosition();
      const core::Vec3 marker(at[0], at[1], at[2]);
      QVERIFY((marker - mesh.point(expected.end)).norm() < 0.5 * mesh.meanEdgeLength());
      ++checked;
      if (expected.end != v) {
        ++moved;
        QVERIFY(fields.featureMask[static_cast<size_t>(expected.end)] != 0 ||
                fields.potential(expected.end) > fields.potential(v));
      }
    }
    QVERIFY2(checked >= 12, qPrintable(QString::number(checked)));
    QVERIFY2(moved >= 3, qPrintable(QString::number(moved)));
  }

  void livewirePathMatchesCore() {
    setTools([](ui::ToolSettings& t) {
      t.snap = false;
      t.method = core::WrapMethod::Livewire;
    });
    const auto seeds = onFissure("central", {0.1, 0.45, 0.85});
    for (VertexId s : seeds) QVERIFY(pickable(s));
    clickAt(seeds[0]);
    QVERIFY(doc().activeFeature().has_value());
    moveTo(seeds[1]);
    // The drawn live path is core's LivePath hover from the seed.
    core::LivePathOptions options;
    options.method = core::WrapMethod::Livewire;
    core::LivePath live(doc().mesh(), doc().fields().weight, options);
    QVERIFY(live.start(seeds[0]));
    const auto expected = live.hover(seeds[1]);
    QVERIFY(expected.has_value());
    QCOMPARE(doc().lastHover().livePath, *expected);
    vtkPolyData* drawn = controller_->scene()->livePathData();
    auto* ids = vtkIdTypeArray::SafeDownCast(drawn->GetPointData()->GetArray("MeshVertexId"));
    QVERIFY(ids != nullptr);
    QCOMPARE(static_cast<size_t>(ids->GetNumberOfTuples()), expected->size());
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
      QCOMPARE(ids->GetValue(i), static_cast<vtkIdType>((*expected)[static_cast<size_t>(i)]));
    clickAt(seeds[1]);
    clickAt(seeds[2]);
    key(Qt::Key_Return);
    QCOMPARE(doc().features().size(), size_t{1});
    const ui::Feature& feature = doc().features()[0];
    QVERIFY(feature.finished);
    core::TraceOptions trace;
    trace.method = core::WrapMethod::Livewire;
    trace.seeds = seeds;
    const core::TraceResult result = core::traceFeature(doc().mesh(), doc().fields(), trace);
    QVERIFY(result.found);
    QCOMPARE(feature.path(), result.vertexPath);
    // The traced line follows the fissure's analytic centre-line.
    const auto& truth = molar_.features[static_cast<size_t>(featureIndex("central"))];
    double worst = 0.0, sum = 0.0;
    for (VertexId v : feature.path()) {
      double best = 1e300;
      for (const auto& q : truth) best = std::min(best, (doc().mesh().point(v) - q).norm());
      worst = std::max(worst, best);
      sum += best;
    }
    const double L = doc().mesh().meanEdgeLength();
    const double mean = sum / static_cast<double>(feature.path().size());
    QVERIFY2(worst < 2.0 * L && mean < 0.6 * L,
             qPrintable(QString("worst %1 L, mean %2 L").arg(worst / L).arg(mean / L)));
  }

  // A click inside a triangle puts the seed on the picked point itself (ARCHITECTURE.md,
  // Picking): the pick's triangle and position reach the feature, and the committed curve
  // passes through the point.
  void clickPlacesTheSeedAtThePickedPoint() {
    setTools([](ui::ToolSettings& t) {
      t.snap = false;
      t.method = core::WrapMethod::Livewire;
    });
    const core::Mesh& mesh = doc().mesh();
    const double L = mesh.meanEdgeLength();
    std::vector<std::array<double, 3>> picked;
    for (VertexId v : onFissure("central", {0.2, 0.7})) {
      // The centroid of a triangle at v, where the view shows it.
      const int t = core::lowestTriangleOfVertex(mesh, v);
      const core::Triangle& c = mesh.triangle(t);
      const core::Vec3 centroid = (mesh.point(c[0]) + mesh.point(c[1]) + mesh.point(c[2])) / 3.0;
      vtkRenderer* renderer = view()->renderer();
      renderer->SetWorldPoint(centroid.x(), centroid.y(), centroid.z(), 1.0);
      renderer->WorldToDisplay();
      double d[3];
      renderer->GetDisplayPoint(d);
      const double ratio = view()->devicePixelRatioF();
      const double deviceHeight = std::lround(view()->height() * ratio);
      const QPointF pos(std::round(d[0]) / ratio, (deviceHeight - 1.0 - std::round(d[1])) / ratio);
      const QPoint display = view()->toVtkDisplay(pos);
      const auto hit = window_->picker()->pick(display.x(), display.y(), view()->renderer());
      QVERIFY(hit.has_value());
      send(QEvent::MouseMove, pos, Qt::NoButton);
      const ui::Document::Hover& hover = doc().lastHover();
      QVERIFY(hover.pickedPoint.has_value());
      QCOMPARE(static_cast<vtkIdType>(hover.pickedPoint->triangle), hit->cellId);
      const core::Vec3 at(hit->position[0], hit->position[1], hit->position[2]);
      QVERIFY2((hover.pickedPoint->position - at).norm() < 1e-6 * L,
               qPrintable(QString::number((hover.pickedPoint->position - at).norm() / L)));
      // Off the vertices: the nearest vertex is not where the seed goes.
      QVERIFY(!hover.pickedPoint->vertex(mesh, 0.01).has_value());
      QCOMPARE(hover.picked, hover.pickedPoint->nearestCorner(mesh));
      send(QEvent::MouseButtonPress, pos, Qt::LeftButton);
      send(QEvent::MouseButtonRelease, pos, Qt::LeftButton);
      picked.push_back(hit->position);
    }
    key(Qt::Key_Return);
    QCOMPARE(doc().features().size(), size_t{1});
    const ui::Feature& feature = doc().features()[0];
    QCOMPARE(feature.seeds.size(), size_t{2});
    const core::TracedFeature* curve = doc().featureCurve(0);
    QVERIFY(curve && curve->refined);
    for (size_t i = 0; i < 2; ++i) {
      QVERIFY(feature.seeds[i].point.has_value());
      const core::Vec3 at(picked[i][0], picked[i][1], picked[i][2]);
      QVERIFY((feature.seeds[i].point->position - at).norm() < 1e-6 * L);
      // The refined curve starts and ends exactly on the seed points.
      const core::Vec3 end =
          i == 0 ? curve->refined->points.front().position : curve->refined->points.back().position;
      QVERIFY2((end - feature.seeds[i].point->position).norm() <= 1e-9 * L,
               qPrintable(QString::number((end - feature.seeds[i].point->position).norm() / L)));
    }
  }

  void livelaneLoopExportsAndRegion() {
    setTools([](ui::ToolSettings& t) { t.method = core::WrapMethod::Livelane; });
    const auto clicks = onFissure("lips", {0.0, 0.25, 0.5, 0.75});
    for (VertexId v : clicks) QVERIFY(pickable(v));
    for (VertexId v : clicks) clickAt(v);
    key(Qt::Key_C);
    QCOMPARE(doc().features().size(), size_t{1});
    const ui::Feature& f = doc().features()[0];
    QVERIFY(f.closed);
    QVERIFY(f.finished);
    QCOMPARE(f.segments.size(), f.seeds.size());
    QVERIFY(adjacentPath(f.path()));
    QCOMPARE(f.path().front(), f.path().back());
    int automatic = 0;
    for (const auto& s : f.seeds) automatic += s.kind == core::SeedKind::Automatic ? 1 : 0;
    // Clicks a quarter loop apart are farther than the window: livelane adds its own seeds.
    QVERIFY2(automatic >= 1, qPrintable(QString::number(automatic)));
    // Each segment runs between its two seeds.
    for (size_t i = 0; i < f.segments.size(); ++i) {
      QCOMPARE(f.segments[i].front(), f.seeds[i].vertex);
      QCOMPARE(f.segments[i].back(), f.seeds[(i + 1) % f.seeds.size()].vertex);
    }

    const QString vtp = dir_.filePath(QStringLiteral("features.vtp"));
    QVERIFY(controller_->exportVtp(vtp));
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(vtp.toUtf8().constData());
    reader->Update();
    vtkPolyData* read = reader->GetOutput();
    auto* featureId = vtkIntArray::SafeDownCast(read->GetCellData()->GetArray("FeatureId"));
    auto* kind = vtkIntArray::SafeDownCast(read->GetCellData()->GetArray("Kind"));
    auto* closed = vtkIntArray::SafeDownCast(read->GetCellData()->GetArray("Closed"));
    auto* meshIds = vtkIdTypeArray::SafeDownCast(read->GetPointData()->GetArray("MeshVertexId"));
    auto* isSeed = vtkIntArray::SafeDownCast(read->GetPointData()->GetArray("IsSeed"));
    QVERIFY(featureId && kind && closed && meshIds && isSeed);
    int rawCells = 0;
    for (vtkIdType c = 0; c < read->GetNumberOfCells(); ++c) {
      if (kind->GetValue(c) != 0) continue;
      ++rawCells;
      QCOMPARE(featureId->GetValue(c), 0);
      QCOMPARE(closed->GetValue(c), 1);
      vtkIdType n = 0;
      const vtkIdType* pts = nullptr;
      read->GetCellPoints(c, n, pts);
      std::vector<VertexId> ids;
      int seeds = 0, autos = 0;
      for (vtkIdType i = 0; i < n; ++i) {
        ids.push_back(static_cast<VertexId>(meshIds->GetValue(pts[i])));
        seeds += isSeed->GetValue(pts[i]) != 0 ? 1 : 0;
        autos += isSeed->GetValue(pts[i]) == 2 ? 1 : 0;
      }
      // MeshVertexId holds the file's ids.
      std::vector<VertexId> path;
      for (VertexId v : f.path())
        path.push_back(static_cast<VertexId>(doc().loadedMesh().toFileId(v)));
      if (ids.size() + 1 == path.size()) path.pop_back();  // the closure may not repeat
      QCOMPARE(ids, path);
      QVERIFY(seeds >= static_cast<int>(f.seeds.size()));
      QCOMPARE(autos, automatic);
    }
    QCOMPARE(rawCells, 1);

    // Alt+click inside the loop selects the region it encloses; it exports as its own VTP.
    const auto& lips = molar_.features[static_cast<size_t>(featureIndex("lips"))];
    core::Vec3 centre = core::Vec3::Zero();
    for (const auto& p : lips) centre += p;
    centre /= static_cast<double>(lips.size());
    const VertexId inside = nearestVertex(centre);
    clickAt(inside, Qt::AltModifier);
    const auto& region = doc().selectedRegion();
    QVERIFY(!region.empty());
    QVERIFY(static_cast<int>(region.size()) * 3 < doc().mesh().triangleCount());
    QVERIFY(controller_->scene()->regionActor()->GetVisibility() != 0);
    const QString regionPath = dir_.filePath(QStringLiteral("region.vtp"));
    QVERIFY(controller_->exportRegion(regionPath));
    vtkNew<vtkXMLPolyDataReader> regionReader;
    regionReader->SetFileName(regionPath.toUtf8().constData());
    regionReader->Update();
    // Cut along the refined loop (refinement is on by default): the file has the cut's
    // triangles, more than the mesh triangles they lie in, which the highlight shows.
    const core::FeatureRegion& cut = doc().selectedRegionCut();
    QVERIFY(cut.cut.has_value());
    QVERIFY(cut.triangleCount() > region.size());
    QCOMPARE(regionReader->GetOutput()->GetNumberOfCells(),
             static_cast<vtkIdType>(cut.triangleCount()));
  }

  void editsBackspaceEscapeDragInsert() {
    setTools([](ui::ToolSettings& t) {
      t.snap = false;
      t.method = core::WrapMethod::Livewire;
    });
    const auto seeds = onFissure("central", {0.15, 0.5, 0.8});
    for (VertexId v : seeds) clickAt(v);
    QCOMPARE(doc().features()[0].seeds.size(), size_t{3});
    key(Qt::Key_Backspace);
    QCOMPARE(doc().features()[0].seeds.size(), size_t{2});
    QCOMPARE(doc().features()[0].seeds.back().vertex, seeds[1]);
    key(Qt::Key_Return);
    QVERIFY(doc().features()[0].finished);
    // A click on the finished path (no feature in progress) inserts a seed there.
    const std::vector<VertexId> path = doc().features()[0].path();
    const VertexId mid = path[path.size() / 3];
    QVERIFY(pickable(mid));
    clickAt(mid);
    QCOMPARE(doc().features().size(), size_t{1});
    QCOMPARE(doc().features()[0].seeds.size(), size_t{3});
    QCOMPARE(doc().features()[0].seeds[1].vertex, mid);
    QCOMPARE(doc().features()[0].path(), path);  // inserting does not re-route
    // Dragging the last seed re-routes its segment to core's path from the previous seed.
    const VertexId target = onFissure("central", {0.65})[0];
    const QPointF from = widgetPos(seeds[1]), to = widgetPos(target);
    send(QEvent::MouseMove, from, Qt::NoButton);
    send(QEvent::MouseButtonPress, from, Qt::LeftButton);
    send(QEvent::MouseMove, (from + to) / 2, Qt::NoButton);
    send(QEvent::MouseMove, to, Qt::NoButton);
    send(QEvent::MouseButtonRelease, to, Qt::LeftButton);
    const ui::Feature& moved = doc().features()[0];
    QCOMPARE(moved.seeds.back().vertex, target);
    core::TraceOptions trace;
    trace.method = core::WrapMethod::Livewire;
    trace.seeds = {seeds[0], mid, target};
    QCOMPARE(moved.path(), core::traceFeature(doc().mesh(), doc().fields(), trace).vertexPath);
    // Esc cancels only the feature in progress.
    clickAt(onFissure("buccal", {0.3})[0]);
    QCOMPARE(doc().features().size(), size_t{2});
    key(Qt::Key_Escape);
    QCOMPARE(doc().features().size(), size_t{1});
  }

  void rerouteAfterAWeightChangeFollowsTheNewCosts() {
    setTools([](ui::ToolSettings& t) {
      t.snap = false;
      t.method = core::WrapMethod::Livewire;
    });
    const auto seeds = onFissure("central", {0.1, 0.5, 0.9});
    for (VertexId v : seeds) clickAt(v);
    key(Qt::Key_Return);
    const std::vector<VertexId> before = doc().features()[0].path();
    // Edge lengths alone: the shortest geodesic, no longer held in the fissure.
    const core::FieldOptions original = doc().fieldOptions();
    core::FieldOptions lengthOnly = original;
    lengthOnly.cost.mode = core::CostMode::Length;
    doc().setFieldOptions(lengthOnly);
    doc().updateFields();
    doc().fieldsUpdated();
    QCOMPARE(doc().features()[0].path(), before);  // committed features keep their route
    // The features panel's button re-routes the selected feature on the new weights.
    auto* panel = window_->findChild<ui::FeaturesPanel*>();
    QVERIFY(panel != nullptr);
    panel->findChild<QTableWidget*>()->selectRow(0);
    QPushButton* reroute = nullptr;
    for (QPushButton* b : panel->findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("Re-route")) reroute = b;
    QVERIFY(reroute != nullptr);
    reroute->click();
    core::TraceOptions trace;
    trace.method = core::WrapMethod::Livewire;
    trace.seeds = seeds;
    const auto expected = core::traceFeature(doc().mesh(), doc().fields(), trace).vertexPath;
    QCOMPARE(doc().features()[0].path(), expected);
    QVERIFY(expected != before);
    QVERIFY(doc().undo());
    QCOMPARE(doc().features()[0].path(), before);
    doc().setFieldOptions(original);
    doc().updateFields();
    doc().fieldsUpdated();
  }

  void undoRedoAndSessionRoundTrip() {
    setTools([](ui::ToolSettings& t) { t.method = core::WrapMethod::Livelane; });
    for (VertexId v : onFissure("central", {0.1, 0.4})) clickAt(v);
    key(Qt::Key_Return);
    for (VertexId v : onFissure("buccal", {0.1, 0.9})) clickAt(v);
    const std::vector<ui::Feature> before = doc().features();
    QCOMPARE(before.size(), size_t{2});
    QVERIFY(!before[1].finished);
    // Undo walks back every edit; redo restores exactly.
    int undos = 0;
    while (controller_->undo()) ++undos;
    QVERIFY(doc().features().empty());
    for (int i = 0; i < undos; ++i) QVERIFY(controller_->redo());
    QVERIFY(doc().features() == before);
    QVERIFY(controller_->undo());
    QVERIFY(!(doc().features() == before));
    QVERIFY(controller_->redo());
    QVERIFY(doc().features() == before);

    const QString session = dir_.filePath(QStringLiteral("session.json"));
    QVERIFY(controller_->saveSession(session));
    doc().setFeatures({});
    setTools([](ui::ToolSettings& t) { t.method = core::WrapMethod::Scissors; });
    QVERIFY(controller_->loadSession(session, true));
    QVERIFY(doc().features() == before);
    QVERIFY(doc().toolSettings().method == core::WrapMethod::Livelane);
    QCOMPARE(doc().activeFeature(), std::optional<int>(1));
    // The recovery file (autosaved after every change) holds the same features.
    QTRY_VERIFY(QFile::exists(controller_->recoveryFile()));
    QTest::qWait(50);
    ui::Session recovered = ui::readSession(controller_->recoveryFile().toStdString());
    ui::resolveSession(recovered, doc().loadedMesh());
    QVERIFY(recovered.features == before);
  }

  void screenshotShowsMeshAndFeatureLine() {
    setTools([](ui::ToolSettings& t) { t.method = core::WrapMethod::Livewire; });
    for (VertexId v : onFissure("central", {0.05, 0.5, 0.95})) clickAt(v);
    key(Qt::Key_Return);
    moveTo(0);  // the live path off the feature
    const auto color = doc().features()[0].color;
    auto countColor = [&](const QImage& image) {
      int n = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
          const QRgb p = image.pixel(x, y);
          if (std::abs(qRed(p) - color[0]) < 40 && std::abs(qGreen(p) - color[1]) < 40 &&
              std::abs(qBlue(p) - color[2]) < 40)
            ++n;
        }
      return n;
    };
    const QImage frame = view()->grabFrame();
    const auto stats = meshwire::test::pixelStats(frame, view()->background());
    QVERIFY2(stats.foregroundShare > 0.2, qPrintable(QString::number(stats.foregroundShare)));
    QVERIFY(stats.blackShare < 0.05);
    const int withLine = countColor(frame);
    doc().setFeatureVisible(0, false);
    const int withoutLine = countColor(view()->grabFrame());
    QVERIFY2(withLine > 150 && withoutLine * 10 < withLine,
             qPrintable(QString("%1 vs %2").arg(withLine).arg(withoutLine)));
    QVERIFY(frame.save(dir_.filePath(QStringLiteral("frame.png"))));
  }
};

MESHWIRE_GUI_TEST(AppControllerTest);
#include "app_controller_test.moc"
