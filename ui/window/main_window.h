// The main window shell: the 3D view in the centre, menus, docks for the pipeline, tools,
// features and log panels, status bar, file drag and drop, and showing a mesh with its fields.
#pragma once

#include <vtkSmartPointer.h>

#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>

class QAction;
class QDockWidget;
class QDragEnterEvent;
class QDropEvent;
class QLabel;
class QMenu;
class vtkActor;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkScalarBarActor;

namespace meshwire::ui {

class LogPanel;
class SurfacePicker;
class VtkViewWidget;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Reads a mesh file; throws (any std::exception) with a readable message on failure. The lead
  // connects the project's readMesh here; the window itself knows no file format.
  using MeshReader = std::function<vtkSmartPointer<vtkPolyData>(const QString& path)>;

  enum class Panel { Pipeline, Tools, Features, Log };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  void setMeshReader(MeshReader reader);

  // Reads path with the mesh reader and shows it; on failure reports the error (status bar and
  // log) and keeps the current mesh. Successful opens go to the recent-files list.
  bool openFile(const QString& path);

  // Shows mesh (the window keeps a reference), coloured by the named point array, or plain when
  // colorArray is empty or not a point array of mesh. Resets the camera and the picker.
  void loadPolyData(vtkPolyData* mesh, const QString& colorArray = {});

  // Colours by a point array: one component (or the magnitude of several) through a lookup
  // table with a scalar bar; unsigned char RGB/RGBA (a scan's own vertex colours) directly,
  // without a bar. Empty name: plain. False (and plain) when the mesh has no such array.
  bool setColorArray(const QString& name);
  QString colorArray() const;
  // The point arrays of the current mesh that setColorArray accepts.
  QStringList colorableArrays() const;
  // Call after arrays were added to or removed from the shown mesh (View > Color by).
  void refreshColorMenu();

  bool saveScreenshot(const QString& path);

  // The text of Help > Bindings (HTML); the interaction work extends it.
  void setBindingsText(const QString& html);
  QString bindingsText() const;

  QStringList recentFiles() const;
  QString currentFile() const;

  // Status-bar message (also logged as info) and error (status bar in red, logged as error).
  void reportStatus(const QString& text);
  void reportError(const QString& text);

  VtkViewWidget* view() const;
  SurfacePicker* picker() const;
  // The view's frame count when the current mesh was put into the mapper: any later frame
  // shows it (the open benchmark's first frame).
  int framesBeforeMesh() const { return framesBeforeMesh_; }
  vtkPolyData* polyData() const;
  vtkActor* meshActor() const;
  vtkPolyDataMapper* meshMapper() const;
  vtkScalarBarActor* scalarBar() const;
  QDockWidget* dock(Panel panel) const;
  LogPanel* logPanel() const;

 signals:
  void meshLoaded(vtkPolyData* mesh);
  // Emitted with a path the user chose in the matching dialog; the lead connects the handlers.
  void exportVtpRequested(const QString& path);
  void saveSessionRequested(const QString& path);
  void loadSessionRequested(const QString& path);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void buildMenus();
  void buildDocks();
  bool docksFitted_ = false;
  QDockWidget* addPanelDock(const QString& title, const QString& objectName, QWidget* content,
                            Qt::DockWidgetArea area);
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void rebuildColorMenu();
  void showBindings();
  void openWithDialog();
  void screenshotWithDialog();
  // Asks for a path and emits requested(path), or says the feature is not connected yet.
  void requestPath(bool save, const QString& caption, const QString& filter,
                   void (MainWindow::*requested)(const QString&));

  VtkViewWidget* view_ = nullptr;
  LogPanel* logPanel_ = nullptr;
  QDockWidget* pipelineDock_ = nullptr;
  QDockWidget* toolsDock_ = nullptr;
  QDockWidget* featuresDock_ = nullptr;
  QDockWidget* logDock_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* colorMenu_ = nullptr;
  QLabel* meshLabel_ = nullptr;

  MeshReader reader_;
  std::unique_ptr<SurfacePicker> picker_;
  vtkSmartPointer<vtkPolyData> mesh_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  int framesBeforeMesh_ = 0;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkLookupTable> lookupTable_;
  vtkSmartPointer<vtkScalarBarActor> scalarBar_;
  QString colorArray_;
  QString currentFile_;
  QString bindingsText_;
};

}  // namespace meshwire::ui
