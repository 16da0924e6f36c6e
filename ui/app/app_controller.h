// Wires the application together: the Document behind the MainWindow, the interactor style and
// the scene in the view, the panels, field computation on a worker thread (progress, cancel),
// export, sessions, undo/redo and the crash-recovery autosave.
#pragma once

#include <vtkSmartPointer.h>

#include <QObject>
#include <QPointer>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>

#include "ui/document/document.h"
#include "vtkfilters/field_chain.h"

class QAction;
class QThread;
class vtkPolyData;

namespace meshwire::ui {

class FeatureScene;
class VtkViewWidget;
class FeaturesPanel;
class MainWindow;
class PipelinePanel;
class ToolsPanel;
class WireInteractorStyle;
struct Session;

class AppController : public QObject {
  Q_OBJECT

 public:
  // Takes over window's docks, view style and file signals. The window must outlive this.
  explicit AppController(MainWindow* window);
  ~AppController() override;

  // Opens a mesh (through MainWindow::openFile: recent files, errors in the status bar) and
  // starts computing its fields; synchronous computes them before returning.
  bool openMesh(const QString& path, bool synchronous = false);
  // Starts (or restarts) the field computation for the document's options.
  void computeFields(bool synchronous = false);
  bool fieldsBusy() const { return worker_ != nullptr; }
  // Waits for a running computation (processing events); false on timeout.
  bool waitForFields(int timeoutMs = 60000);
  void cancelFields();

  bool exportVtp(const QString& path);
  bool exportRegion(const QString& path);
  // The measurement CSV of one feature (-1: all), as `meshwire-cli measure --csv` writes it.
  bool exportMeasurements(const QString& path, int feature = -1);
  bool saveSession(const QString& path);
  // Opens the session's mesh (unless it is the current one), its parameters and features.
  bool loadSession(const QString& path, bool synchronous = false);
  bool undo();
  bool redo();

  // Autosave to the recovery file on every change (on by default, at recoveryFilePath()).
  void setAutosave(bool enabled);
  QString recoveryFile() const;
  // Removes the recovery file (clean exit).
  void clearRecovery();
  // Whether a recovery file from an unclean exit exists.
  static bool recoveryAvailable();

  Document& document() { return document_; }
  FeatureScene* scene() const { return scene_.get(); }
  WireInteractorStyle* style() const;
  PipelinePanel* pipelinePanel() const { return pipeline_; }
  ToolsPanel* toolsPanel() const { return tools_; }
  FeaturesPanel* featuresPanel() const { return features_; }
  MainWindow* window() const { return window_; }

 signals:
  void fieldsReady();

 private:
  vtkSmartPointer<vtkPolyData> readMeshFile(const QString& path);
  void reportRepeats();
  void onDocumentChange(Change change);
  void onFieldsFinished(bool ok, const QString& error);
  void addFieldArrays();
  void applyPendingSession();
  void autosave();

 public:
  // Writes the recovery file now (autosave() schedules this after every change).
  void writeRecovery();

 private:
  void buildMenus();
  void updateUndoActions();
  // Runs a slot body; any exception goes to the status bar and log.
  template <typename F>
  bool guarded(const QString& what, F&& body);

  MainWindow* window_;
  QPointer<VtkViewWidget> view_;  // gone first when the window destroys its children
  Document document_;
  // The display pipeline (mesh source -> curvature -> blur -> costs) over the session's one
  // field cache; the window draws its arrays.
  vtk::FieldChain chain_;
  std::unique_ptr<FeatureScene> scene_;
  vtkSmartPointer<WireInteractorStyle> style_;
  PipelinePanel* pipeline_ = nullptr;
  ToolsPanel* tools_ = nullptr;
  FeaturesPanel* features_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;

  QThread* worker_ = nullptr;
  std::atomic<bool> cancel_{false};
  bool restartFields_ = false;
  std::unique_ptr<Session> pendingSession_;
  bool autosave_ = true;
  uint64_t reportedRepeatsRevision_ = 0;
  bool autosavePending_ = false;
};

}  // namespace meshwire::ui
