#include "ui/app/app_controller.h"

#include <vtkCallbackCommand.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <QAction>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QThread>
#include <QTimer>
#include <filesystem>

#include "core/mesh/errors.h"
#include "core/mesh/phase_timer.h"
#include "ui/interaction/feature_scene.h"
#include "ui/interaction/wire_interactor_style.h"
#include "ui/log/log_sink.h"
#include "ui/panels/features_panel.h"
#include "ui/panels/pipeline_panel.h"
#include "ui/panels/tools_panel.h"
#include "ui/session/session_file.h"
#include "ui/view/cell_pick.h"
#include "ui/view/vtk_view_widget.h"
#include "ui/window/main_window.h"
#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/read_mesh.h"

namespace meshwire::ui {

namespace {

void onStyleEvent(vtkObject*, unsigned long event, void* clientData, void* callData) {
  auto* window = static_cast<MainWindow*>(clientData);
  switch (event) {
    case ActionFailedEvent:
      window->reportStatus(QString::fromUtf8(static_cast<const char*>(callData)));
      break;
    case FeatureFinishedEvent:
      window->reportStatus(QObject::tr("Feature finished"));
      break;
    case FeatureClosedEvent:
      window->reportStatus(QObject::tr("Feature closed into a loop"));
      break;
    case FeatureCancelledEvent:
      window->reportStatus(QObject::tr("Feature cancelled"));
      break;
    case RegionSelectedEvent:
      window->reportStatus(QObject::tr("Region selected (Features > Export region...)"));
      break;
    default:
      break;
  }
}

}  // namespace

template <typename F>
bool AppController::guarded(const QString& what, F&& body) {
  try {
    body();
    return true;
  } catch (const std::exception& e) {
    window_->reportError(what + QStringLiteral(": ") + QString::fromLocal8Bit(e.what()));
  } catch (...) {
    window_->reportError(what + QStringLiteral(": unknown error"));
  }
  return false;
}

AppController::AppController(MainWindow* window)
    : QObject(window), window_(window), view_(window->view()) {
  window_->setMeshReader([this](const QString& path) { return readMeshFile(path); });
  scene_ = std::make_unique<FeatureScene>(window_->view()->renderer());
  style_ = vtkSmartPointer<WireInteractorStyle>::New();
  style_->setDocument(&document_);
  style_->setPicker(window_->picker());
  style_->setScene(scene_.get());
  window_->view()->setInteractorStyle(style_);
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(onStyleEvent);
  callback->SetClientData(window_);
  for (unsigned long event : {ActionFailedEvent, FeatureFinishedEvent, FeatureClosedEvent,
                              FeatureCancelledEvent, RegionSelectedEvent})
    style_->AddObserver(event, callback);
  window_->setBindingsText(QString::fromStdString(WireInteractorStyle::bindingsHtml()));

  pipeline_ = new PipelinePanel;
  pipeline_->setOptions(document_.fieldOptions());
  window_->dock(MainWindow::Panel::Pipeline)->setWidget(pipeline_);
  tools_ = new ToolsPanel;
  tools_->setSettings(document_.toolSettings());
  window_->dock(MainWindow::Panel::Tools)->setWidget(tools_);
  features_ = new FeaturesPanel(&document_);
  window_->dock(MainWindow::Panel::Features)->setWidget(features_);

  connect(pipeline_, &PipelinePanel::optionsChanged, this,
          [this](const core::FieldOptions& options) {
            guarded(tr("Field options"), [&] {
              if (worker_ != nullptr) cancelFields();
              document_.setFieldOptions(options);
              computeFields();
            });
          });
  connect(pipeline_, &PipelinePanel::cancelRequested, this, [this] {
    cancel_ = true;
    restartFields_ = false;
  });
  connect(tools_, &ToolsPanel::settingsChanged, this, [this](const ToolSettings& settings) {
    guarded(tr("Tool settings"), [&] { document_.setToolSettings(settings); });
  });
  connect(features_, &FeaturesPanel::exportRegionRequested, this, [this] {
    const QString path = QFileDialog::getSaveFileName(window_, tr("Export region"), QString(),
                                                      tr("VTK PolyData (*.vtp)"));
    if (!path.isEmpty()) exportRegion(path);
  });
  connect(features_, &FeaturesPanel::exportMeasurementsRequested, this, [this](int feature) {
    const QString path = QFileDialog::getSaveFileName(window_, tr("Export measurements"), QString(),
                                                      tr("CSV (*.csv)"));
    if (!path.isEmpty()) exportMeasurements(path, feature);
  });
  connect(window_, &MainWindow::meshLoaded, this, [this](vtkPolyData*) { computeFields(); });
  connect(window_, &MainWindow::exportVtpRequested, this,
          [this](const QString& path) { exportVtp(path); });
  connect(window_, &MainWindow::saveSessionRequested, this,
          [this](const QString& path) { saveSession(path); });
  connect(window_, &MainWindow::loadSessionRequested, this,
          [this](const QString& path) { loadSession(path); });
  document_.addListener([this](Change change) { onDocumentChange(change); });
  buildMenus();
}

AppController::~AppController() {
  cancel_ = true;
  if (worker_ != nullptr) worker_->wait();
  if (view_) view_->setInteractorStyle(nullptr);
  style_->setScene(nullptr);
  style_->setPicker(nullptr);
  style_->setDocument(nullptr);
  scene_.reset();
}

void AppController::buildMenus() {
  QMenu* edit = new QMenu(tr("&Edit"), window_);
  window_->menuBar()->insertMenu(window_->menuBar()->actions().value(1), edit);
  undoAction_ = edit->addAction(tr("&Undo"), this, [this] { undo(); });
  undoAction_->setShortcut(QKeySequence::Undo);
  redoAction_ = edit->addAction(tr("&Redo"), this, [this] { redo(); });
  redoAction_->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});
  edit->addSeparator();
  edit->addAction(tr("&Finish feature (Enter)"), this, [this] {
    if (!document_.finishFeature())
      window_->reportStatus(QString::fromStdString(document_.lastError()));
  });
  edit->addAction(tr("&Close feature into a loop (C)"), this, [this] {
    if (!document_.closeFeature())
      window_->reportStatus(QString::fromStdString(document_.lastError()));
  });
  edit->addAction(tr("Export selected &region..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(window_, tr("Export region"), QString(),
                                                      tr("VTK PolyData (*.vtp)"));
    if (!path.isEmpty()) exportRegion(path);
  });
  updateUndoActions();
}

void AppController::updateUndoActions() {
  if (undoAction_ != nullptr) undoAction_->setEnabled(document_.canUndo());
  if (redoAction_ != nullptr) redoAction_->setEnabled(document_.canRedo());
}

vtkSmartPointer<vtkPolyData> AppController::readMeshFile(const QString& path) {
  core::PhaseTimer phases;
  core::LoadedMesh mesh = vtk::readMesh(path.toStdString());
  phases.mark("gui: read mesh");
  cancelFields();
  document_.setMesh(std::move(mesh));
  phases.mark("gui: document");
  const MeshSession& session = document_.session();
  chain_.setMesh(session.sharedMesh(), session.sharedFields());
  chain_.configure(document_.fieldOptions());
  // The window draws one polydata per mesh: the chain's geometry (the core's own arrays,
  // shown before any field exists), to which the field stages' arrays are added when ready.
  // One object for the mesh's lifetime keeps the picker's cell locator valid.
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(chain_.meshOutput());
  phases.mark("gui: mesh source");
  return data;
}

bool AppController::openMesh(const QString& path, bool synchronous) {
  if (!window_->openFile(path)) return false;
  if (synchronous) {
    waitForFields();
    window_->picker()->waitUntilReady();
  }
  return true;
}

void AppController::cancelFields() {
  if (worker_ == nullptr) return;
  cancel_ = true;
  restartFields_ = false;
  worker_->wait();
  QCoreApplication::sendPostedEvents(this);
  // The finished signal may not have been delivered yet.
  if (worker_ != nullptr) {
    worker_->deleteLater();
    worker_ = nullptr;
    pipeline_->setBusy(false);
  }
}

void AppController::computeFields(bool synchronous) {
  if (!document_.hasMesh()) return;
  if (worker_ != nullptr) {
    // A change during a computation: cancel it and start again once it stopped.
    restartFields_ = true;
    cancel_ = true;
    if (synchronous) waitForFields();
    return;
  }
  if (synchronous) {
    pipeline_->setStatus(tr("Computing fields..."));
    QString error;
    try {
      document_.updateFields();
    } catch (const std::exception& e) {
      error = QString::fromLocal8Bit(e.what());
    }
    onFieldsFinished(error.isEmpty(), error);
    return;
  }
  cancel_ = false;
  auto error = std::make_shared<QString>();
  auto cancelled = std::make_shared<bool>(false);
  PipelinePanel* panel = pipeline_;
  worker_ = QThread::create([this, panel, error, cancelled] {
    try {
      document_.updateFields([this, panel](double fraction) {
        QMetaObject::invokeMethod(
            panel, [panel, fraction] { panel->setProgress(fraction); }, Qt::QueuedConnection);
        return !cancel_.load();
      });
    } catch (const core::Cancelled&) {
      *cancelled = true;
    } catch (const std::exception& e) {
      *error = QString::fromLocal8Bit(e.what());
    } catch (...) {
      *error = QStringLiteral("unknown error");
    }
  });
  QThread* thread = worker_;
  connect(thread, &QThread::finished, this, [this, thread, error, cancelled] {
    thread->deleteLater();
    if (worker_ != thread) return;  // already collected by cancelFields
    worker_ = nullptr;
    pipeline_->setBusy(false);
    if (*cancelled) {
      pipeline_->setStatus(tr("Cancelled"));
      window_->reportStatus(tr("Field computation cancelled"));
    } else {
      onFieldsFinished(error->isEmpty(), *error);
    }
    if (restartFields_) {
      restartFields_ = false;
      computeFields();
    }
  });
  thread->start();
  // Only now the panel: showing its progress bar relays out the window, which may paint the
  // view at once, and a scan's first frame takes seconds; the fields are computed meanwhile.
  pipeline_->setStatus(tr("Computing fields..."));
  pipeline_->setBusy(true);
}

bool AppController::waitForFields(int timeoutMs) {
  QDeadlineTimer deadline(timeoutMs);
  while (worker_ != nullptr || restartFields_) {
    if (deadline.hasExpired()) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(2);
  }
  return document_.fieldsReady();
}

void AppController::onFieldsFinished(bool ok, const QString& error) {
  pipeline_->setBusy(false);
  if (!ok) {
    pipeline_->setStatus(tr("Failed: %1").arg(error));
    window_->reportError(tr("Field computation failed: %1").arg(error));
    return;
  }
  document_.fieldsUpdated();
  const core::FieldSet& f = document_.fields();
  int featureVertices = 0;
  for (uint8_t m : f.featureMask) featureVertices += m;
  pipeline_->setStatus(tr("%1 feature vertices (BAC > %2)")
                           .arg(featureVertices)
                           .arg(document_.fieldOptions().cost.threshold));
  emit fieldsReady();
}

void AppController::addFieldArrays() {
  vtkPolyData* data = window_->polyData();
  if (data == nullptr || !document_.fieldsReady()) return;
  // The chain reads the fields the worker computed for these options: nothing is computed
  // again here, the stages only wrap their values as arrays.
  chain_.configure(document_.fieldOptions());
  vtkPolyData* fields = chain_.fieldOutput();
  if (fields->GetNumberOfPoints() != data->GetNumberOfPoints()) return;
  for (const char* name : {"AC", "BAC", "FeatureMask"})
    if (vtkDataArray* array = fields->GetPointData()->GetArray(name))
      data->GetPointData()->AddArray(array);
  data->Modified();
  const QString current = window_->colorArray();
  window_->refreshColorMenu();
  window_->setColorArray(current.isEmpty() ? QStringLiteral("BAC") : current);
}

void AppController::reportRepeats() {
  // Where no simple route existed (a dead end, a strip too narrow) the editor keeps the best
  // route; the user hears of the vertices it visits twice once per edit.
  const auto& repeats = document_.seeding().lastRepeats();
  if (repeats.empty() || reportedRepeatsRevision_ == document_.revision()) return;
  reportedRepeatsRevision_ = document_.revision();
  QStringList ids;
  for (size_t i = 0; i < repeats.size() && i < 8; ++i)
    ids << QString::number(document_.loadedMesh().toFileId(repeats[i]));
  if (repeats.size() > 8) ids << QStringLiteral("...");
  LogSink::instance().post(LogSink::Level::Warning,
                           tr("No simple route: the feature visits %1 vertices twice (%2)")
                               .arg(repeats.size())
                               .arg(ids.join(QStringLiteral(", "))));
}

void AppController::onDocumentChange(Change change) {
  switch (change) {
    case Change::Mesh:
      scene_->clear();
      features_->refresh();
      updateUndoActions();
      break;
    case Change::Fields:
      addFieldArrays();
      scene_->updateFeatures(document_);
      autosave();
      break;
    case Change::Features:
      reportRepeats();
      [[fallthrough]];
    case Change::Selection:
      scene_->updateFeatures(document_);
      scene_->updateLive(document_);
      features_->refresh();
      updateUndoActions();
      autosave();
      break;
    case Change::Settings:
      scene_->updateFeatures(document_);
      scene_->updateLive(document_);
      autosave();
      break;
    case Change::Live:
      return;  // the style updates the live geometry itself
  }
  window_->view()->requestRender();
}

bool AppController::exportVtp(const QString& path) {
  const bool ok =
      guarded(tr("Export %1").arg(path), [&] { document_.exportVtp(path.toStdString()); });
  if (ok)
    window_->reportStatus(
        tr("Exported %1 features to %2").arg(document_.features().size()).arg(path));
  return ok;
}

bool AppController::exportRegion(const QString& path) {
  const bool ok = guarded(tr("Export region %1").arg(path),
                          [&] { document_.exportRegion(path.toStdString()); });
  if (ok)
    window_->reportStatus(tr("Region of %1 triangles written to %2")
                              .arg(document_.selectedRegion().size())
                              .arg(path));
  return ok;
}

bool AppController::exportMeasurements(const QString& path, int feature) {
  const bool ok = guarded(tr("Export measurements %1").arg(path), [&] {
    document_.exportMeasurementCsv(path.toStdString(),
                                   feature >= 0 ? std::vector<int>{feature} : std::vector<int>{});
  });
  if (ok) window_->reportStatus(tr("Measurements written to %1").arg(path));
  return ok;
}

bool AppController::saveSession(const QString& path) {
  const bool ok = guarded(tr("Save session %1").arg(path),
                          [&] { ui::saveSession(document_, path.toStdString()); });
  if (ok) window_->reportStatus(tr("Session saved to %1").arg(path));
  return ok;
}

bool AppController::loadSession(const QString& path, bool synchronous) {
  return guarded(tr("Load session %1").arg(path), [&] {
    Session session = readSession(path.toStdString());
    if (session.meshPath.empty()) throw core::InvalidArgument("the session names no mesh");
    cancelFields();
    pendingSession_ = std::make_unique<Session>(session);
    pipeline_->setOptions(session.fieldOptions);
    tools_->setSettings(session.tools);
    document_.setFieldOptions(session.fieldOptions);
    std::error_code ec;
    const bool sameMesh =
        document_.hasMesh() &&
        std::filesystem::equivalent(document_.loadedMesh().path, session.meshPath, ec);
    if (!sameMesh) {
      if (!window_->openFile(QString::fromStdString(session.meshPath))) {
        pendingSession_.reset();
        throw core::IoError("cannot open the session's mesh " + session.meshPath);
      }
    } else {
      computeFields();
    }
    applyPendingSession();
    if (synchronous) waitForFields();
    window_->reportStatus(tr("Session %1: %2 features").arg(path).arg(document_.features().size()));
  });
}

void AppController::applyPendingSession() {
  if (!pendingSession_ || !document_.hasMesh()) return;
  std::unique_ptr<Session> session = std::move(pendingSession_);
  if (!session->meshHash.empty() && session->meshHash != document_.meshHash())
    window_->reportStatus(tr("Warning: %1 changed since the session was saved")
                              .arg(QString::fromStdString(session->meshPath)));
  resolveSession(*session, document_.loadedMesh());
  applySession(document_, *session);
}

WireInteractorStyle* AppController::style() const { return style_.Get(); }

bool AppController::undo() {
  if (!document_.undo()) {
    window_->reportStatus(QString::fromStdString(document_.lastError()));
    return false;
  }
  return true;
}

bool AppController::redo() {
  if (!document_.redo()) {
    window_->reportStatus(QString::fromStdString(document_.lastError()));
    return false;
  }
  return true;
}

void AppController::setAutosave(bool enabled) { autosave_ = enabled; }

QString AppController::recoveryFile() const { return QString::fromStdString(recoveryFilePath()); }

bool AppController::recoveryAvailable() {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(recoveryFilePath(), ec)) return false;
  // A session without a feature holds nothing the user could lose: it is not offered.
  try {
    return !readSession(recoveryFilePath()).features.empty();
  } catch (const std::exception&) {
    return true;  // unreadable: offer it, loading says what is wrong with it
  }
}

void AppController::clearRecovery() {
  std::error_code ec;
  std::filesystem::remove(recoveryFilePath(), ec);
}

void AppController::autosave() {
  if (!autosave_ || !document_.hasMesh() || autosavePending_) return;
  // Coalesced into the next event-loop turn: a burst of edits (livelane seeds during one
  // hover) writes once, and never inside the hover's own time.
  autosavePending_ = true;
  QTimer::singleShot(0, this, [this] {
    autosavePending_ = false;
    writeRecovery();
  });
}

void AppController::writeRecovery() {
  if (!autosave_ || !document_.hasMesh()) return;
  const std::string path = recoveryFilePath();
  try {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    ui::saveSession(document_, path);
  } catch (const std::exception& e) {
    static bool warned = false;
    if (!warned) {
      warned = true;
      LogSink::instance().post(LogSink::Level::Warning, tr("Autosave to %1 failed: %2")
                                                            .arg(QString::fromStdString(path),
                                                                 QString::fromLocal8Bit(e.what())));
    }
  }
}

}  // namespace meshwire::ui
