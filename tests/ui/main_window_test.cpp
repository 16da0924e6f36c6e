// The main window shell: shows a mesh plain or coloured by a point array with a scalar bar,
// routes VTK's own messages to the log panel, reports file errors without losing the mesh,
// remembers recent files, and opens dropped files.
#include "ui/window/main_window.h"

#include <vtkActor.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkScalarBarActor.h>
#include <vtkXMLPolyDataReader.h>

#include <QApplication>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <stdexcept>

#include "gui_test_registry.h"
#include "gui_test_support.h"
#include "ui/log/log_panel.h"
#include "ui/view/cell_pick.h"
#include "ui/view/vtk_view_widget.h"

using meshwire::ui::MainWindow;

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    QSettings().clear();
    window_ = std::make_unique<MainWindow>();
    window_->resize(1000, 700);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() { window_.reset(); }

  void plainMeshIsVisible() {
    auto sphere = meshwire::test::sphereWithHeight();
    window_->loadPolyData(sphere);
    QCOMPARE(window_->polyData(), sphere.Get());
    QCOMPARE(window_->picker()->mesh(), sphere.Get());
    QVERIFY(!window_->scalarBar()->GetVisibility());
    QCOMPARE(window_->meshMapper()->GetScalarVisibility(), 0);
    const QImage frame = window_->view()->grabFrame();
    const auto stats = meshwire::test::pixelStats(frame, window_->view()->background());
    QVERIFY2(stats.foregroundShare > 0.05 && stats.foregroundShare < 0.95,
             qPrintable(QString::number(stats.foregroundShare)));
    QVERIFY(stats.blackShare < 0.05);
    QVERIFY(stats.meanForegroundLuma > 90.0);
    // Plain beige: no saturated blue anywhere.
    QCOMPARE(stats.blueDominant, 0);
  }

  void framesAfterTheMeshAreCounted() {
    // The open benchmark's first frame: one painted after the mesh went into the mapper.
    window_->view()->grabFrame();
    const int before = window_->view()->framesPainted();
    QVERIFY(before > 0);
    window_->loadPolyData(meshwire::test::sphereWithHeight());
    QCOMPARE(window_->framesBeforeMesh(), before);
    window_->view()->grabFrame();
    QCOMPARE(window_->view()->framesPainted(), before + 1);
    QVERIFY(window_->view()->lastFrameEnd() > std::chrono::steady_clock::time_point{});
  }

  void colouredByArrayShowsRangeAndScalarBar() {
    auto sphere = meshwire::test::sphereWithHeight();
    window_->loadPolyData(sphere, QStringLiteral("height"));
    QCOMPARE(window_->colorArray(), QStringLiteral("height"));
    QVERIFY(window_->colorableArrays().contains(QStringLiteral("height")));
    QVERIFY(window_->scalarBar()->GetVisibility());
    QCOMPARE(QString::fromUtf8(window_->scalarBar()->GetTitle()), QStringLiteral("height"));
    // The colour map spans the array's range, close to [-1, 1] on a unit sphere.
    double arrayRange[2];
    sphere->GetPointData()->GetArray("height")->GetRange(arrayRange);
    QVERIFY(arrayRange[0] < -0.99 && arrayRange[1] > 0.99);
    const double* range = window_->meshMapper()->GetScalarRange();
    QCOMPARE(range[0], arrayRange[0]);
    QCOMPARE(range[1], arrayRange[1]);

    const QImage frame = window_->view()->grabFrame();
    const auto stats = meshwire::test::pixelStats(frame, window_->view()->background());
    QVERIFY2(stats.redDominant > 1000 && stats.blueDominant > 1000,
             qPrintable(QString("%1 red, %2 blue").arg(stats.redDominant).arg(stats.blueDominant)));
    // y up on screen: the top of the sphere (high) is red, the bottom (low) blue.
    int redTopRows = 0;
    int blueBottomRows = 0;
    const int cx = frame.width() / 2;
    for (int y = 0; y < frame.height() / 2; ++y) {
      const QColor c = frame.pixelColor(cx, y);
      redTopRows += c.red() - c.blue() > 60 ? 1 : 0;
    }
    for (int y = frame.height() / 2; y < frame.height(); ++y) {
      const QColor c = frame.pixelColor(cx, y);
      blueBottomRows += c.blue() - c.red() > 60 ? 1 : 0;
    }
    QVERIFY(redTopRows > 10);
    QVERIFY(blueBottomRows > 10);

    QVERIFY(window_->setColorArray(QString()));
    QVERIFY(!window_->scalarBar()->GetVisibility());
    QVERIFY(!window_->setColorArray(QStringLiteral("no-such-array")));
    QCOMPARE(window_->colorArray(), QString());
  }

  void vtkMessagesReachTheLogPanel() {
    vtkGenericWarningMacro("probe-warning-4711");
    QTRY_VERIFY(window_->logPanel()->toPlainText().contains(QStringLiteral("probe-warning-4711")));
    QVERIFY(window_->logPanel()->toPlainText().contains(QStringLiteral("[warning]")));
    // A real VTK error from a filter.
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName("/nonexistent/meshwire-probe.vtp");
    reader->Update();
    QTRY_VERIFY(window_->logPanel()->toPlainText().contains(QStringLiteral("meshwire-probe.vtp")));
    QVERIFY(window_->logPanel()->toPlainText().contains(QStringLiteral("[error]")));
  }

  void failedOpenKeepsTheMeshAndReports() {
    auto sphere = meshwire::test::sphereWithHeight();
    window_->loadPolyData(sphere);
    window_->setMeshReader([](const QString&) -> vtkSmartPointer<vtkPolyData> {
      throw std::runtime_error("bad header");
    });
    QVERIFY(!window_->openFile(QStringLiteral("/tmp/broken.off")));
    QCOMPARE(window_->polyData(), sphere.Get());
    QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("bad header")));
    QTRY_VERIFY(window_->logPanel()->toPlainText().contains(QStringLiteral("bad header")));
    QVERIFY(window_->recentFiles().isEmpty());

    MainWindow noReader;
    QVERIFY(!noReader.openFile(QStringLiteral("/tmp/x.off")));
  }

  void openedFilesBecomeRecent() {
    QStringList asked;
    window_->setMeshReader([&asked](const QString& path) {
      asked << path;
      return meshwire::test::sphereWithHeight();
    });
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.off"));
    const QString b = dir.filePath(QStringLiteral("b.off"));
    QVERIFY(window_->openFile(a));
    QVERIFY(window_->openFile(b));
    QVERIFY(window_->openFile(a));
    QCOMPARE(asked, (QStringList{a, b, a}));
    QCOMPARE(window_->recentFiles(), (QStringList{a, b}));
    QCOMPARE(window_->currentFile(), a);
    QVERIFY(window_->windowTitle().contains(QStringLiteral("a.off")));
  }

  void droppedFileIsOpened() {
    QString opened;
    window_->setMeshReader([&opened](const QString& path) {
      opened = path;
      return meshwire::test::sphereWithHeight();
    });
    const QString path = QStringLiteral("/tmp/meshwire-dropped.vtp");
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    QCOMPARE(opened, path);
    QVERIFY(window_->polyData() != nullptr);

    QMimeData text;
    text.setText(QStringLiteral("not a file"));
    QDragEnterEvent textEnter(QPoint(20, 20), Qt::CopyAction, &text, Qt::LeftButton,
                              Qt::NoModifier);
    textEnter.setAccepted(false);
    QApplication::sendEvent(window_.get(), &textEnter);
    QVERIFY(!textEnter.isAccepted());
  }

  void shellHasItsDocksAndMenus() {
    using Panel = MainWindow::Panel;
    for (Panel p : {Panel::Pipeline, Panel::Tools, Panel::Features, Panel::Log}) {
      QVERIFY(window_->dock(p) != nullptr);
      QVERIFY(window_->dock(p)->widget() != nullptr);
    }
    QCOMPARE(window_->dock(Panel::Log)->widget(), static_cast<QWidget*>(window_->logPanel()));
    QCOMPARE(window_->centralWidget(), static_cast<QWidget*>(window_->view()));
    QStringList menus;
    for (QAction* a : window_->menuBar()->actions()) {
      menus << a->text().remove(QLatin1Char('&'));
    }
    QCOMPARE(menus, (QStringList{"File", "View", "Help"}));
    QVERIFY(window_->bindingsText().contains(QStringLiteral("rotate")));
  }

  void screenshotShowsTheMesh() {
    window_->loadPolyData(meshwire::test::sphereWithHeight(), QStringLiteral("height"));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("window.png"));
    QVERIFY(window_->saveScreenshot(path));
    QImage png;
    QVERIFY(png.load(path));
    const auto stats = meshwire::test::pixelStats(png, window_->view()->background());
    QVERIFY(stats.foregroundShare > 0.05 && stats.foregroundShare < 0.95);
    QVERIFY(stats.redDominant > 1000);
  }

 private:
  std::unique_ptr<MainWindow> window_;
};

MESHWIRE_GUI_TEST(MainWindowTest);

#include "main_window_test.moc"
