// The Qt/VTK bridge: frames show the mesh (not black, not empty), Qt input reaches the VTK
// interactor with VTK's coordinates (device pixels, y up) and VTK's key names.
#include "ui/view/vtk_view_widget.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>
#include <string>
#include <vector>

#include "gui_test_registry.h"
#include "gui_test_support.h"

using meshwire::ui::VtkViewWidget;

namespace {

// What the interactor held when an observed event fired.
struct SeenEvent {
  unsigned long id = 0;
  int x = 0;
  int y = 0;
  int ctrl = 0;
  int shift = 0;
  int alt = 0;
  int repeat = 0;
  char keyCode = 0;
  std::string keySym;
};

class EventRecorder {
 public:
  EventRecorder(vtkGenericRenderWindowInteractor* interactor, std::vector<unsigned long> ids)
      : interactor_(interactor) {
    for (unsigned long id : ids) {
      const unsigned long tag = interactor->AddObserver(id, this, &EventRecorder::record);
      // Passive: still called while the camera style has grabbed the mouse focus (a drag).
      interactor->GetCommand(tag)->PassiveObserverOn();
      tags_.push_back(tag);
    }
  }
  ~EventRecorder() {
    for (unsigned long tag : tags_) {
      interactor_->RemoveObserver(tag);
    }
  }
  EventRecorder(const EventRecorder&) = delete;
  EventRecorder& operator=(const EventRecorder&) = delete;

  std::vector<SeenEvent> events;

  int count(unsigned long id) const {
    int n = 0;
    for (const SeenEvent& e : events) {
      n += e.id == id ? 1 : 0;
    }
    return n;
  }
  const SeenEvent* last(unsigned long id) const {
    for (auto it = events.rbegin(); it != events.rend(); ++it) {
      if (it->id == id) {
        return &*it;
      }
    }
    return nullptr;
  }

 private:
  void record(vtkObject*, unsigned long id, void*) {
    SeenEvent e;
    e.id = id;
    const int* pos = interactor_->GetEventPosition();
    e.x = pos[0];
    e.y = pos[1];
    e.ctrl = interactor_->GetControlKey();
    e.shift = interactor_->GetShiftKey();
    e.alt = interactor_->GetAltKey();
    e.repeat = interactor_->GetRepeatCount();
    e.keyCode = interactor_->GetKeyCode();
    e.keySym = interactor_->GetKeySym() != nullptr ? interactor_->GetKeySym() : "";
    events.push_back(e);
  }

  vtkGenericRenderWindowInteractor* interactor_;
  std::vector<unsigned long> tags_;
};

}  // namespace

class VtkViewWidgetTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    view_ = std::make_unique<VtkViewWidget>();
    view_->setBackground(QColor(82, 87, 110));
    mesh_ = meshwire::test::sphereWithHeight();
    mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper_->SetInputData(mesh_);
    mapper_->ScalarVisibilityOff();
    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(mapper_);
    view_->renderer()->AddActor(actor_);
    view_->resize(400, 300);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->resetCamera();
  }

  void cleanup() { view_.reset(); }

  void frameShowsTheMesh() {
    const QImage frame = view_->grabFrame();
    QVERIFY(!frame.isNull());
    const double ratio = view_->devicePixelRatioF();
    QCOMPARE(frame.width(), qRound(400 * ratio));
    QCOMPARE(frame.height(), qRound(300 * ratio));
    const auto stats = meshwire::test::pixelStats(frame, view_->background());
    QVERIFY2(stats.foregroundShare > 0.05 && stats.foregroundShare < 0.95,
             qPrintable(QString::number(stats.foregroundShare)));
    QVERIFY2(stats.blackShare < 0.05, qPrintable(QString::number(stats.blackShare)));
    // A lit light-grey sphere: its pixels are bright on average.
    QVERIFY2(stats.meanForegroundLuma > 90.0,
             qPrintable(QString::number(stats.meanForegroundLuma)));
    // The sphere is centred: the centre pixel is mesh, a corner pixel background.
    const QColor centre = frame.pixelColor(frame.width() / 2, frame.height() / 2);
    const QColor corner = frame.pixelColor(1, 1);
    QVERIFY(std::abs(centre.red() - view_->background().red()) > 12);
    QVERIFY(std::abs(corner.red() - view_->background().red()) <= 2);
  }

  void consecutiveFramesStayCorrect() {
    // The second frame is where a wrong FBO binding shows up (black frames).
    for (int i = 0; i < 3; ++i) {
      const auto stats = meshwire::test::pixelStats(view_->grabFrame(), view_->background());
      QVERIFY2(stats.foregroundShare > 0.05 && stats.blackShare < 0.05,
               qPrintable(QString("frame %1").arg(i)));
    }
  }

  void unchangedRepaintReusesTheFrame() {
    // A repaint Qt asks for on its own, with nothing changed, blits the last frame again: the
    // same pixels, no new render.
    const QImage rendered = view_->grabFrame();
    const int painted = view_->framesPainted();
    const int reused = view_->framesReused();
    const QImage again = view_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(view_->framesReused(), reused + 1);
    QCOMPARE(view_->framesPainted(), painted);
    QVERIFY(again == rendered);
    // A change VTK records renders anew even when nobody asked for a render: the actor's
    // property, then the mapper's input.
    actor_->GetProperty()->SetColor(1.0, 0.0, 0.0);
    const QImage red = view_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(view_->framesPainted(), painted + 1);
    QVERIFY(red != rendered);
    const QColor centre = red.pixelColor(red.width() / 2, red.height() / 2);
    QVERIFY2(centre.red() > 2 * centre.green(), qPrintable(centre.name()));
    mesh_->Modified();
    view_->grabFramebuffer();
    QCOMPARE(view_->framesPainted(), painted + 2);
    // A render request always renders.
    view_->requestRender();
    view_->grabFramebuffer();
    QCOMPARE(view_->framesPainted(), painted + 3);
    QCOMPARE(view_->framesReused(), reused + 1);
  }

  void mouseMoveReachesInteractorWithYFlipped() {
    EventRecorder recorder(view_->interactor(), {vtkCommand::MouseMoveEvent});
    const double ratio = view_->devicePixelRatioF();
    const int deviceHeight = qRound(view_->height() * ratio);
    for (const QPoint p : {QPoint(120, 80), QPoint(10, 290), QPoint(390, 0)}) {
      QTest::mouseMove(view_.get(), p);
      QTRY_VERIFY(recorder.last(vtkCommand::MouseMoveEvent) != nullptr &&
                  recorder.last(vtkCommand::MouseMoveEvent)->x == qRound(p.x() * ratio));
      const SeenEvent* e = recorder.last(vtkCommand::MouseMoveEvent);
      QCOMPARE(e->x, qRound(p.x() * ratio));
      QCOMPARE(e->y, deviceHeight - qRound(p.y() * ratio) - 1);
      QCOMPARE(view_->toVtkDisplay(QPointF(p)), QPoint(e->x, e->y));
    }
  }

  void buttonsCarryModifiersAndDoubleClickRepeat() {
    EventRecorder recorder(view_->interactor(),
                           {vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
                            vtkCommand::RightButtonPressEvent, vtkCommand::MiddleButtonPressEvent});
    const QPoint p(200, 100);
    QTest::mousePress(view_.get(), Qt::LeftButton, Qt::ControlModifier | Qt::ShiftModifier, p);
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::ControlModifier | Qt::ShiftModifier, p);
    QCOMPARE(recorder.count(vtkCommand::LeftButtonPressEvent), 1);
    const SeenEvent* press = recorder.last(vtkCommand::LeftButtonPressEvent);
    QCOMPARE(press->ctrl, 1);
    QCOMPARE(press->shift, 1);
    QCOMPARE(press->alt, 0);
    QCOMPARE(press->repeat, 0);
    QCOMPARE(QPoint(press->x, press->y), view_->toVtkDisplay(QPointF(p)));
    QCOMPARE(recorder.count(vtkCommand::LeftButtonReleaseEvent), 1);

    QTest::mouseClick(view_.get(), Qt::RightButton, Qt::AltModifier, p);
    QCOMPARE(recorder.count(vtkCommand::RightButtonPressEvent), 1);
    QCOMPARE(recorder.last(vtkCommand::RightButtonPressEvent)->alt, 1);
    QTest::mouseClick(view_.get(), Qt::MiddleButton, Qt::NoModifier, p);
    QCOMPARE(recorder.count(vtkCommand::MiddleButtonPressEvent), 1);

    recorder.events.clear();
    // Through the window system (as a real double click arrives): Qt delivers press, release,
    // double click (instead of the second press), release; VTK gets a second press, repeat 1.
    QTest::mouseDClick(view_->windowHandle(), Qt::LeftButton, Qt::NoModifier, p);
    QCOMPARE(recorder.count(vtkCommand::LeftButtonPressEvent), 2);
    QCOMPARE(recorder.count(vtkCommand::LeftButtonReleaseEvent), 2);
    QCOMPARE(recorder.events.front().repeat, 0);
    QCOMPARE(recorder.last(vtkCommand::LeftButtonPressEvent)->repeat, 1);
  }

  void wheelNotchesAccumulate() {
    EventRecorder recorder(view_->interactor(), {vtkCommand::MouseWheelForwardEvent,
                                                 vtkCommand::MouseWheelBackwardEvent});
    auto wheel = [this](int delta) {
      const QPointF pos(150, 120);
      QWheelEvent event(pos, view_->mapToGlobal(pos), QPoint(), QPoint(0, delta), Qt::NoButton,
                        Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(view_.get(), &event);
    };
    wheel(120);
    QCOMPARE(recorder.count(vtkCommand::MouseWheelForwardEvent), 1);
    wheel(60);  // half a notch (touchpad): nothing yet
    QCOMPARE(recorder.count(vtkCommand::MouseWheelForwardEvent), 1);
    wheel(60);
    QCOMPARE(recorder.count(vtkCommand::MouseWheelForwardEvent), 2);
    wheel(-240);
    QCOMPARE(recorder.count(vtkCommand::MouseWheelBackwardEvent), 2);
    QCOMPARE(QPoint(recorder.events.back().x, recorder.events.back().y),
             view_->toVtkDisplay(QPointF(150, 120)));
  }

  void keysUseVtkNames() {
    EventRecorder recorder(
        view_->interactor(),
        {vtkCommand::KeyPressEvent, vtkCommand::KeyReleaseEvent, vtkCommand::CharEvent});
    view_->setFocus();
    QTest::keyClick(view_.get(), Qt::Key_Left);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("Left"));
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keyCode, '\0');
    QCOMPARE(recorder.count(vtkCommand::CharEvent), 0);
    QCOMPARE(recorder.last(vtkCommand::KeyReleaseEvent)->keySym, std::string("Left"));

    QTest::keyClick(view_.get(), Qt::Key_A);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("a"));
    QCOMPARE(recorder.last(vtkCommand::CharEvent)->keyCode, 'a');

    // X11 types "A" for Shift+A (QTest's Key_A overload would type "a").
    QTest::keyClick(view_.get(), 'A', Qt::ShiftModifier);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("A"));
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->shift, 1);

    QTest::keyClick(view_.get(), Qt::Key_Backspace);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("BackSpace"));
    QTest::keyClick(view_.get(), Qt::Key_Return);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("Return"));
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("Escape"));
    QTest::keyClick(view_.get(), Qt::Key_Tab);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("Tab"));
    QTest::keyClick(view_.get(), Qt::Key_Delete, Qt::ControlModifier);
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->keySym, std::string("Delete"));
    QCOMPARE(recorder.last(vtkCommand::KeyPressEvent)->ctrl, 1);
  }

  void enterAndLeaveAreForwarded() {
    EventRecorder recorder(view_->interactor(), {vtkCommand::EnterEvent, vtkCommand::LeaveEvent});
    QEnterEvent enter(QPointF(30, 40), QPointF(30, 40), view_->mapToGlobal(QPointF(30, 40)));
    QApplication::sendEvent(view_.get(), &enter);
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(view_.get(), &leave);
    QCOMPARE(recorder.count(vtkCommand::EnterEvent), 1);
    QCOMPARE(recorder.count(vtkCommand::LeaveEvent), 1);
    QCOMPARE(QPoint(recorder.events.front().x, recorder.events.front().y),
             view_->toVtkDisplay(QPointF(30, 40)));
  }

  void resizeReachesRenderWindow() {
    view_->resize(320, 200);
    const QImage frame = view_->grabFrame();
    const double ratio = view_->devicePixelRatioF();
    const int* size = view_->renderWindow()->GetSize();
    QCOMPARE(size[0], qRound(320 * ratio));
    QCOMPARE(size[1], qRound(200 * ratio));
    const int* iSize = view_->interactor()->GetSize();
    QCOMPARE(iSize[0], size[0]);
    QCOMPARE(iSize[1], size[1]);
    QCOMPARE(frame.width(), size[0]);
    const auto stats = meshwire::test::pixelStats(frame, view_->background());
    QVERIFY(stats.foregroundShare > 0.05 && stats.foregroundShare < 0.95);
  }

  void cameraInteractionChangesTheFrame() {
    // A left drag rotates (trackball camera): the style's render request repaints the widget.
    const QImage before = view_->grabFrame();
    actor_->SetScale(1.0, 0.4, 1.0);  // a flattened sphere looks different when rotated
    view_->resetCamera();
    const QImage flat = view_->grabFrame();
    QTest::mousePress(view_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 150));
    for (int i = 1; i <= 10; ++i) {
      QMouseEvent move(QEvent::MouseMove, QPointF(200, 150 + 8 * i),
                       view_->mapToGlobal(QPointF(200, 150 + 8 * i)), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view_.get(), &move);
    }
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 230));
    const QImage rotated = view_->grabFrame();
    QVERIFY(before != flat);
    QVERIFY(flat != rotated);
  }

  void screenshotWritesAVisiblePng() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("shot.png"));
    QVERIFY(view_->saveScreenshot(path));
    QImage png;
    QVERIFY(png.load(path, "PNG"));
    QCOMPARE(png.width(), qRound(400 * view_->devicePixelRatioF()));
    const auto stats = meshwire::test::pixelStats(png, view_->background());
    QVERIFY2(stats.foregroundShare > 0.05 && stats.foregroundShare < 0.95,
             qPrintable(QString::number(stats.foregroundShare)));
    QVERIFY(stats.blackShare < 0.05);
    QVERIFY(!view_->saveScreenshot(dir.filePath(QStringLiteral("missing-dir/shot.png"))));
  }

 private:
  std::unique_ptr<VtkViewWidget> view_;
  vtkSmartPointer<vtkPolyData> mesh_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

MESHWIRE_GUI_TEST(VtkViewWidgetTest);

#include "vtk_view_widget_test.moc"
