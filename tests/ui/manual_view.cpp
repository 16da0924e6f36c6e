// A manual check of the window (not a test): opens a VTP or OFF mesh, or a coloured sphere,
// in the MeshWire main window; --screenshot OUT.png renders once, writes OUT.png and exits.
//   meshwire_ui_manual_view [MESH.vtp|MESH.off] [--array NAME] [--screenshot OUT.png]
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QTest>
#include <QTextStream>
#include <QTimer>
#include <iostream>
#include <stdexcept>

#include "gui_test_support.h"
#include "ui/view/vtk_view_widget.h"
#include "ui/window/main_window.h"

namespace {

// Just enough OFF for a manual look; the project's reader lives in vtkfilters/.
vtkSmartPointer<vtkPolyData> readOffForTesting(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    throw std::runtime_error("cannot open file");
  }
  QTextStream in(&file);
  QString header;
  in >> header;
  if (!header.endsWith(QLatin1String("OFF"))) {
    throw std::runtime_error("not an OFF file");
  }
  long nv = 0;
  long nf = 0;
  long ne = 0;
  in >> nv >> nf >> ne;
  vtkNew<vtkPoints> points;
  for (long i = 0; i < nv; ++i) {
    double x = 0;
    double y = 0;
    double z = 0;
    in >> x >> y >> z;
    points->InsertNextPoint(x, y, z);
  }
  vtkNew<vtkCellArray> polys;
  for (long f = 0; f < nf; ++f) {
    int n = 0;
    in >> n;
    polys->InsertNextCell(n);
    for (int k = 0; k < n; ++k) {
      vtkIdType id = 0;
      in >> id;
      polys->InsertCellPoint(id);
    }
    in.readLine();
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

vtkSmartPointer<vtkPolyData> readForTesting(const QString& path) {
  if (path.endsWith(QLatin1String(".vtp"), Qt::CaseInsensitive)) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.toLocal8Bit().constData());
    reader->Update();
    if (reader->GetErrorCode() != 0 || reader->GetOutput()->GetNumberOfPoints() == 0) {
      throw std::runtime_error("unreadable VTP");
    }
    return reader->GetOutput();
  }
  return readOffForTesting(path);
}

}  // namespace

int main(int argc, char** argv) {
  meshwire::ui::VtkViewWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QString meshPath;
  QString array = QStringLiteral("height");
  QString screenshot;
  const QStringList args = QApplication::arguments();
  for (int i = 1; i < args.size(); ++i) {
    if (args[i] == QLatin1String("--screenshot") && i + 1 < args.size()) {
      screenshot = args[++i];
    } else if (args[i] == QLatin1String("--array") && i + 1 < args.size()) {
      array = args[++i];
    } else {
      meshPath = args[i];
    }
  }

  meshwire::ui::MainWindow window;
  window.setMeshReader(readForTesting);
  window.show();
  if (meshPath.isEmpty()) {
    window.loadPolyData(meshwire::test::sphereWithHeight(1.0, 48), array);
  } else if (!window.openFile(meshPath)) {
    return 3;
  } else {
    window.setColorArray(array);
  }
  if (screenshot.isEmpty()) {
    return QApplication::exec();
  }
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::cerr << "window never exposed\n";
    return 1;
  }
  QApplication::processEvents();
  // The whole window (menus, docks, view) as the user sees it, and the view alone beside it.
  const QImage whole = window.grab().toImage();
  const bool ok =
      whole.save(screenshot, "PNG") &&
      window.saveScreenshot(QFileInfo(screenshot).path() + QLatin1String("/") +
                            QFileInfo(screenshot).completeBaseName() + QLatin1String("-view.png"));
  return ok ? 0 : 1;
}
