#include "ui/window/main_window.h"

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMetaMethod>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QUrl>
#include <algorithm>
#include <exception>

#include "core/mesh/phase_timer.h"
#include "ui/log/log_panel.h"
#include "ui/log/log_sink.h"
#include "ui/view/cell_pick.h"
#include "ui/view/mesh_mapper.h"
#include "ui/view/vtk_view_widget.h"

namespace meshwire::ui {

namespace {

constexpr int kMaxRecentFiles = 10;
constexpr int kStatusTimeoutMs = 8000;
const char* const kRecentFilesKey = "recentFiles";
const char* const kMeshFilter = "Meshes (*.off *.obj *.ply *.stl *.vtp *.vtk);;All files (*)";

// A scan's own vertex colours: bytes, RGB or RGBA.
bool isDirectColor(vtkDataArray* array) {
  return vtkUnsignedCharArray::SafeDownCast(array) != nullptr &&
         (array->GetNumberOfComponents() == 3 || array->GetNumberOfComponents() == 4);
}

QString defaultBindings() {
  return QStringLiteral(
      "<h3>View</h3><table>"
      "<tr><td><b>Left drag</b></td><td>rotate</td></tr>"
      "<tr><td><b>Middle drag</b> / <b>Shift+Left drag</b></td><td>pan</td></tr>"
      "<tr><td><b>Right drag</b> / <b>wheel</b></td><td>zoom</td></tr>"
      "<tr><td><b>Ctrl+Left drag</b></td><td>spin</td></tr>"
      "<tr><td><b>R</b></td><td>reset view</td></tr>"
      "</table>");
}

QLabel* placeholder(const QString& text) {
  auto* label = new QLabel(text);
  label->setWordWrap(true);
  label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  label->setMargin(8);
  label->setEnabled(false);
  return label;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      picker_(std::make_unique<SurfacePicker>()),
      mapper_(vtkSmartPointer<MeshMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()),
      lookupTable_(vtkSmartPointer<vtkLookupTable>::New()),
      scalarBar_(vtkSmartPointer<vtkScalarBarActor>::New()),
      bindingsText_(defaultBindings()) {
  installVtkLogRouting();
  setWindowTitle(QStringLiteral("MeshWire"));
  setAcceptDrops(true);
  resize(1200, 760);

  view_ = new VtkViewWidget(this);
  setCentralWidget(view_);

  // Blue (low) to red (high), the usual curvature map.
  lookupTable_->SetHueRange(0.667, 0.0);
  lookupTable_->Build();
  mapper_->SetLookupTable(lookupTable_);
  mapper_->ScalarVisibilityOff();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetColor(0.86, 0.82, 0.74);
  actor_->VisibilityOff();
  view_->renderer()->AddActor(actor_);

  scalarBar_->SetLookupTable(lookupTable_);
  scalarBar_->SetNumberOfLabels(5);
  scalarBar_->SetMaximumWidthInPixels(90);
  scalarBar_->SetPosition(0.88, 0.1);
  scalarBar_->SetPosition2(0.1, 0.8);
  scalarBar_->GetTitleTextProperty()->SetFontSize(14);
  scalarBar_->VisibilityOff();
  view_->renderer()->AddViewProp(scalarBar_);

  buildDocks();
  buildMenus();
  meshLabel_ = new QLabel(this);
  statusBar()->addPermanentWidget(meshLabel_);
  statusBar()->showMessage(tr("Open a mesh (File > Open, or drop a file here)"));
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  pipelineDock_ =
      addPanelDock(tr("Pipeline"), QStringLiteral("pipelineDock"),
                   placeholder(tr("Curvature, blur, threshold and cost weights appear here.")),
                   Qt::LeftDockWidgetArea);
  toolsDock_ = addPanelDock(tr("Tools"), QStringLiteral("toolsDock"),
                            placeholder(tr("Snapping, method and smoothing appear here.")),
                            Qt::LeftDockWidgetArea);
  featuresDock_ = addPanelDock(tr("Features"), QStringLiteral("featuresDock"),
                               placeholder(tr("Extracted feature lines appear here.")),
                               Qt::RightDockWidgetArea);
  logPanel_ = new LogPanel(this);
  logDock_ =
      addPanelDock(tr("Log"), QStringLiteral("logDock"), logPanel_, Qt::BottomDockWidgetArea);
  // The view gets the height; the log is a strip a few lines tall.
  resizeDocks({logDock_}, {130}, Qt::Vertical);
}

// The side docks' widths are set once the window has its size and the panels their content
// (set after construction): as wide as their content needs, at most a quarter and a fifth of
// the window, so the 3D view keeps more than half of it.
void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (docksFitted_) return;
  docksFitted_ = true;
  auto fit = [](QDockWidget* dock, int most) {
    const QWidget* content = dock->widget();
    const int wanted = content ? content->minimumSizeHint().width() : 0;
    return std::max(std::min(wanted, most), std::min(160, most));
  };
  resizeDocks({pipelineDock_, featuresDock_},
              {fit(pipelineDock_, width() / 4), fit(featuresDock_, width() / 5)}, Qt::Horizontal);
}

QDockWidget* MainWindow::addPanelDock(const QString& title, const QString& objectName,
                                      QWidget* content, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(objectName);
  dock->setWidget(content);
  addDockWidget(area, dock);
  return dock;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, &MainWindow::openWithDialog);
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = file->addMenu(tr("Recent files"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Export VTP..."), this, [this] {
    requestPath(true, tr("Export feature lines"), tr("VTK PolyData (*.vtp)"),
                &MainWindow::exportVtpRequested);
  });
  file->addSeparator();
  file->addAction(tr("&Save session..."), this, [this] {
    requestPath(true, tr("Save session"), tr("MeshWire session (*.json)"),
                &MainWindow::saveSessionRequested);
  });
  file->addAction(tr("&Load session..."), this, [this] {
    requestPath(false, tr("Load session"), tr("MeshWire session (*.json)"),
                &MainWindow::loadSessionRequested);
  });
  file->addSeparator();
  file->addAction(tr("Screens&hot..."), this, &MainWindow::screenshotWithDialog);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewMenu->addAction(tr("&Reset view"), this, [this] { view_->resetCamera(); });
  colorMenu_ = viewMenu->addMenu(tr("&Color by"));
  rebuildColorMenu();
  viewMenu->addSeparator();
  for (QDockWidget* dock : {pipelineDock_, toolsDock_, featuresDock_, logDock_}) {
    viewMenu->addAction(dock->toggleViewAction());
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Bindings"), this, &MainWindow::showBindings);
}

void MainWindow::setMeshReader(MeshReader reader) { reader_ = std::move(reader); }

bool MainWindow::openFile(const QString& path) {
  if (!reader_) {
    reportError(tr("Cannot open %1: no mesh reader is connected").arg(path));
    return false;
  }
  vtkSmartPointer<vtkPolyData> mesh;
  try {
    mesh = reader_(path);
  } catch (const std::exception& e) {
    reportError(tr("Cannot open %1: %2").arg(path, QString::fromLocal8Bit(e.what())));
    return false;
  }
  if (mesh == nullptr || mesh->GetNumberOfPoints() == 0) {
    reportError(tr("Cannot open %1: no mesh in the file").arg(path));
    return false;
  }
  currentFile_ = QFileInfo(path).absoluteFilePath();
  loadPolyData(mesh);
  addRecentFile(currentFile_);
  setWindowTitle(QStringLiteral("MeshWire - ") + QFileInfo(path).fileName());
  reportStatus(tr("Opened %1").arg(path));
  return true;
}

void MainWindow::loadPolyData(vtkPolyData* mesh, const QString& colorArray) {
  core::PhaseTimer phases;
  mesh_ = mesh;
  mapper_->SetInputData(mesh);
  framesBeforeMesh_ = view_->framesPainted();
  actor_->SetVisibility(mesh != nullptr);
  picker_->setMesh(mesh, actor_, /*background=*/true);
  phases.mark("gui: picker set-up");
  rebuildColorMenu();
  setColorArray(colorArray);
  phases.mark("gui: colour menu");
  if (mesh != nullptr) {
    meshLabel_->setText(
        tr("%1 vertices, %2 cells").arg(mesh->GetNumberOfPoints()).arg(mesh->GetNumberOfCells()));
  } else {
    meshLabel_->clear();
  }
  view_->resetCamera();
  phases.mark("gui: camera");
  emit meshLoaded(mesh);
  phases.mark("gui: fields started");
}

QStringList MainWindow::colorableArrays() const {
  QStringList names;
  if (mesh_ == nullptr) {
    return names;
  }
  vtkPointData* pd = mesh_->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i) {
    vtkDataArray* array = pd->GetArray(i);
    if (array != nullptr && array->GetName() != nullptr && array->GetNumberOfTuples() > 0) {
      names << QString::fromUtf8(array->GetName());
    }
  }
  return names;
}

bool MainWindow::setColorArray(const QString& name) {
  vtkDataArray* array = nullptr;
  if (mesh_ != nullptr && !name.isEmpty()) {
    array = mesh_->GetPointData()->GetArray(name.toUtf8().constData());
  }
  const bool found = array != nullptr && array->GetNumberOfTuples() > 0;
  if (!found) {
    colorArray_.clear();
    mapper_->ScalarVisibilityOff();
    scalarBar_->VisibilityOff();
  } else {
    colorArray_ = name;
    const QByteArray utf8 = name.toUtf8();
    mapper_->ScalarVisibilityOn();
    mapper_->SetScalarModeToUsePointFieldData();
    mapper_->SelectColorArray(utf8.constData());
    if (isDirectColor(array)) {
      mapper_->SetColorModeToDirectScalars();
      scalarBar_->VisibilityOff();
    } else {
      // Several components: colour by magnitude (component -1 in VTK's convention).
      const int component = array->GetNumberOfComponents() == 1 ? 0 : -1;
      double range[2];
      array->GetRange(range, component);
      if (range[1] <= range[0]) {
        range[1] = range[0] + 1.0;
      }
      if (component < 0) {
        lookupTable_->SetVectorModeToMagnitude();
      } else {
        lookupTable_->SetVectorModeToComponent();
        lookupTable_->SetVectorComponent(0);
      }
      mapper_->SetColorModeToMapScalars();
      mapper_->SetScalarRange(range);
      lookupTable_->SetTableRange(range);
      lookupTable_->Build();
      scalarBar_->SetTitle(utf8.constData());
      scalarBar_->VisibilityOn();
    }
  }
  if (colorMenu_ != nullptr) {
    for (QAction* action : colorMenu_->actions()) {
      action->setChecked(action->data().toString() == colorArray_);
    }
  }
  view_->requestRender();
  return found || name.isEmpty();
}

QString MainWindow::colorArray() const { return colorArray_; }

void MainWindow::refreshColorMenu() { rebuildColorMenu(); }

void MainWindow::rebuildColorMenu() {
  colorMenu_->clear();
  auto* group = new QActionGroup(colorMenu_);
  auto addEntry = [this, group](const QString& label, const QString& array) {
    QAction* action = colorMenu_->addAction(label);
    action->setCheckable(true);
    action->setData(array);
    action->setChecked(array == colorArray_);
    group->addAction(action);
    connect(action, &QAction::triggered, this, [this, array] { setColorArray(array); });
  };
  addEntry(tr("Plain"), QString());
  for (const QString& name : colorableArrays()) {
    addEntry(name, name);
  }
}

bool MainWindow::saveScreenshot(const QString& path) {
  if (!view_->saveScreenshot(path)) {
    reportError(tr("Cannot write screenshot %1").arg(path));
    return false;
  }
  reportStatus(tr("Screenshot written to %1").arg(path));
  return true;
}

void MainWindow::setBindingsText(const QString& html) { bindingsText_ = html; }
QString MainWindow::bindingsText() const { return bindingsText_; }

void MainWindow::showBindings() {
  QMessageBox box(QMessageBox::NoIcon, tr("MeshWire bindings"), bindingsText_, QMessageBox::Close,
                  this);
  box.setTextFormat(Qt::RichText);
  box.exec();
}

QStringList MainWindow::recentFiles() const {
  return QSettings().value(kRecentFilesKey).toStringList();
}

QString MainWindow::currentFile() const { return currentFile_; }

void MainWindow::addRecentFile(const QString& path) {
  QStringList files = recentFiles();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecentFiles) {
    files.removeLast();
  }
  QSettings().setValue(kRecentFilesKey, files);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = recentFiles();
  for (const QString& path : files) {
    recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); })
        ->setToolTip(path);
  }
  recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::openWithDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open mesh"), QString(), kMeshFilter);
  if (!path.isEmpty()) {
    openFile(path);
  }
}

void MainWindow::screenshotWithDialog() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save screenshot"), QString(), tr("PNG image (*.png)"));
  if (!path.isEmpty()) {
    saveScreenshot(path);
  }
}

void MainWindow::requestPath(bool save, const QString& caption, const QString& filter,
                             void (MainWindow::*requested)(const QString&)) {
  if (!isSignalConnected(QMetaMethod::fromSignal(requested))) {
    reportStatus(tr("%1 is not available yet").arg(caption));
    return;
  }
  const QString path = save ? QFileDialog::getSaveFileName(this, caption, QString(), filter)
                            : QFileDialog::getOpenFileName(this, caption, QString(), filter);
  if (!path.isEmpty()) {
    emit(this->*requested)(path);
  }
}

void MainWindow::reportStatus(const QString& text) {
  statusBar()->setStyleSheet(QString());
  statusBar()->showMessage(text, kStatusTimeoutMs);
  LogSink::instance().post(LogSink::Level::Info, text);
}

void MainWindow::reportError(const QString& text) {
  statusBar()->setStyleSheet(QStringLiteral("QStatusBar { color: #c0392b; }"));
  statusBar()->showMessage(text);
  LogSink::instance().post(LogSink::Level::Error, text);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() && mime->urls().first().isLocalFile()) {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) {
    return;
  }
  event->acceptProposedAction();
  openFile(urls.first().toLocalFile());
}

VtkViewWidget* MainWindow::view() const { return view_; }
SurfacePicker* MainWindow::picker() const { return picker_.get(); }
vtkPolyData* MainWindow::polyData() const { return mesh_; }
vtkActor* MainWindow::meshActor() const { return actor_; }
vtkPolyDataMapper* MainWindow::meshMapper() const { return mapper_; }
vtkScalarBarActor* MainWindow::scalarBar() const { return scalarBar_; }
LogPanel* MainWindow::logPanel() const { return logPanel_; }

QDockWidget* MainWindow::dock(Panel panel) const {
  switch (panel) {
    case Panel::Pipeline:
      return pipelineDock_;
    case Panel::Tools:
      return toolsDock_;
    case Panel::Features:
      return featuresDock_;
    case Panel::Log:
      return logDock_;
  }
  return nullptr;
}

}  // namespace meshwire::ui
