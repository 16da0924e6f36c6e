#include "ui/view/vtk_view_widget.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkOpenGLState.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <QCursor>
#include <QEnterEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <QtGlobal>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/mesh/phase_timer.h"
#include "ui/view/key_sym.h"

namespace meshwire::ui {

namespace {

// Qt's angleDelta unit: one wheel notch is 120 eighths of a degree.
constexpr int kWheelNotch = 120;

int toDevice(double logical, double ratio) {
  return static_cast<int>(std::lround(logical * ratio));
}

Qt::CursorShape qtCursor(int vtkShape) {
  switch (vtkShape) {
    case VTK_CURSOR_ARROW:
      return Qt::ArrowCursor;
    case VTK_CURSOR_SIZENE:
    case VTK_CURSOR_SIZESW:
      return Qt::SizeBDiagCursor;
    case VTK_CURSOR_SIZENW:
    case VTK_CURSOR_SIZESE:
      return Qt::SizeFDiagCursor;
    case VTK_CURSOR_SIZENS:
      return Qt::SizeVerCursor;
    case VTK_CURSOR_SIZEWE:
      return Qt::SizeHorCursor;
    case VTK_CURSOR_SIZEALL:
      return Qt::SizeAllCursor;
    case VTK_CURSOR_HAND:
      return Qt::PointingHandCursor;
    case VTK_CURSOR_CROSSHAIR:
      return Qt::CrossCursor;
    default:
      return Qt::ArrowCursor;
  }
}

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      renderWindow_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()),
      defaultStyle_(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);

  // VTK renders into its own framebuffers; paintGL blits the result into ours.
  renderWindow_->SetOwnContext(false);
  renderWindow_->SetFrameBlitModeToNoBlit();
  renderWindow_->SetMultiSamples(0);
  renderWindow_->SetReadyForRendering(false);
  renderWindow_->AddRenderer(renderer_);
  renderer_->SetBackground(0.32, 0.34, 0.43);

  renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                             &VtkViewWidget::onMakeCurrent);
  renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkViewWidget::onIsCurrent);
  renderWindow_->AddObserver(vtkCommand::CursorChangedEvent, this, &VtkViewWidget::onCursorChanged);

  // Styles and widgets call interactor->Render(); turn that into a Qt repaint so every VTK
  // render happens inside paintGL, where the blit target is bound.
  interactor_->SetRenderWindow(renderWindow_);
  interactor_->EnableRenderOff();
  interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkViewWidget::onRenderRequested);
  interactor_->SetInteractorStyle(defaultStyle_);
  interactor_->Enable();
}

VtkViewWidget::~VtkViewWidget() {
  // Release VTK's GL resources while our context still exists.
  if (context() != nullptr) {
    makeCurrent();
    renderWindow_->Finalize();
    doneCurrent();
  }
  renderWindow_->RemoveAllObservers();
  interactor_->RemoveAllObservers();
}

void VtkViewWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);
}

vtkRenderer* VtkViewWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return renderWindow_; }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return interactor_; }

void VtkViewWidget::setInteractorStyle(vtkInteractorStyle* style) {
  interactor_->SetInteractorStyle(style != nullptr ? style : defaultStyle_.Get());
}

vtkInteractorStyle* VtkViewWidget::interactorStyle() const {
  return vtkInteractorStyle::SafeDownCast(interactor_->GetInteractorStyle());
}

void VtkViewWidget::setBackground(const QColor& color) {
  renderer_->SetBackground(color.redF(), color.greenF(), color.blueF());
  requestRender();
}

QColor VtkViewWidget::background() const {
  double rgb[3];
  renderer_->GetBackground(rgb);
  return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                          static_cast<float>(rgb[2]));
}

void VtkViewWidget::resetCamera() {
  renderer_->ResetCamera();
  requestRender();
}

void VtkViewWidget::requestRender() {
  renderRequested_ = true;
  update();
}

QImage VtkViewWidget::grabFrame() {
  // grabFramebuffer runs paintGL into the widget's FBO and reads it back: the same pixels the
  // screen gets, independent of window-system compositing.
  renderRequested_ = true;
  QImage image = grabFramebuffer();
  if (image.isNull()) {
    return image;
  }
  return image.convertToFormat(QImage::Format_RGB32);
}

bool VtkViewWidget::saveScreenshot(const QString& path) {
  const QImage image = grabFrame();
  if (image.isNull()) {
    std::cerr << "meshwire: cannot grab the view for " << path.toStdString() << '\n';
    return false;
  }
  if (!image.save(path, "PNG")) {
    std::cerr << "meshwire: cannot write screenshot " << path.toStdString() << '\n';
    return false;
  }
  return true;
}

QPoint VtkViewWidget::toVtkDisplay(const QPointF& widgetPos) const {
  const double ratio = devicePixelRatioF();
  const int deviceHeight = toDevice(height(), ratio);
  return {toDevice(widgetPos.x(), ratio), deviceHeight - toDevice(widgetPos.y(), ratio) - 1};
}

void VtkViewWidget::initializeGL() {
  renderWindow_->SetOwnContext(false);
  renderWindow_->SetReadyForRendering(true);
  renderWindow_->SetIsDirect(true);
  renderWindow_->SetSupportsOpenGL(true);
  renderWindow_->SetMapped(true);
  renderWindow_->OpenGLInitContext();
  renderRequested_ = true;  // a new context holds no frame of ours
  syncSize();
  if (interactor_->GetInitialized() == 0) {
    interactor_->Initialize();
  }
}

void VtkViewWidget::resizeGL(int, int) { syncSize(); }

void VtkViewWidget::syncSize() {
  const double ratio = devicePixelRatioF();
  const int w = toDevice(width(), ratio);
  const int h = toDevice(height(), ratio);
  renderWindow_->SetSize(w, h);
  interactor_->UpdateSize(w, h);
}

void VtkViewWidget::paintGL() {
  syncSize();
  vtkOpenGLState* state = renderWindow_->GetState();
  // Qt changed GL state between frames behind VTK's cache.
  state->Reset();
  state->Push();
  const int* size = renderWindow_->GetSize();
  const bool render = renderRequested_ || size[0] != renderedSize_[0] ||
                      size[1] != renderedSize_[1] || sceneStamp() > renderedStamp_;
  if (render) {
    // A scan's first frames are phases of the open (MESHWIRE_PHASES): seconds on llvmpipe.
    core::PhaseTimer phases;
    inPaint_ = true;
    renderWindow_->Render();
    inPaint_ = false;
    phases.mark("gui: frame");
    renderRequested_ = false;
    // Taken after the render: it resets the camera's clipping range and moves the headlight.
    renderedStamp_ = sceneStamp();
    renderedSize_[0] = size[0];
    renderedSize_[1] = size[1];
  } else {
    ++framesReused_;
  }

  state->PushDrawFramebufferBinding();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
  state->vtkglDrawBuffers(1, &drawBuffer);
  state->vtkglViewport(0, 0, size[0], size[1]);
  state->vtkglScissor(0, 0, size[0], size[1]);
  renderWindow_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, size[0], size[1],
                                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // The widget is composited with its alpha: force it opaque.
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0F, 0.0F, 0.0F, 1.0F);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->PopDrawFramebufferBinding();
  state->Pop();
  if (render) {
    ++framesPainted_;
    lastFrameEnd_ = std::chrono::steady_clock::now();
  }
}

unsigned long long VtkViewWidget::sceneStamp() const {
  vtkMTimeType stamp = renderWindow_->GetMTime();
  vtkRendererCollection* renderers = renderWindow_->GetRenderers();
  stamp = std::max(stamp, renderers->GetMTime());
  vtkCollectionSimpleIterator it;
  renderers->InitTraversal(it);
  while (vtkRenderer* renderer = renderers->GetNextRenderer(it)) {
    stamp = std::max(stamp, renderer->GetMTime());
    if (renderer->IsActiveCameraCreated())
      stamp = std::max(stamp, renderer->GetActiveCamera()->GetMTime());
    vtkLightCollection* lights = renderer->GetLights();
    stamp = std::max(stamp, lights->GetMTime());
    vtkCollectionSimpleIterator lit;
    lights->InitTraversal(lit);
    while (vtkLight* light = lights->GetNextLight(lit)) stamp = std::max(stamp, light->GetMTime());
    vtkPropCollection* props = renderer->GetViewProps();
    stamp = std::max(stamp, props->GetMTime());
    vtkCollectionSimpleIterator pit;
    props->InitTraversal(pit);
    while (vtkProp* prop = props->GetNextProp(pit)) stamp = std::max(stamp, prop->GetRedrawMTime());
  }
  return stamp;
}

void VtkViewWidget::onMakeCurrent(vtkObject*, unsigned long, void*) {
  // Make the context current, never QOpenGLWidget::makeCurrent(): that would rebind our FBO
  // behind VTK's state cache and VTK would attach its textures to it (black frames).
  QOpenGLContext* ctx = context();
  if (ctx != nullptr && QOpenGLContext::currentContext() != ctx) {
    ctx->makeCurrent(ctx->surface());
  }
}

void VtkViewWidget::onIsCurrent(vtkObject*, unsigned long, void* callData) {
  auto* current = static_cast<bool*>(callData);
  *current = context() != nullptr && QOpenGLContext::currentContext() == context();
}

void VtkViewWidget::onRenderRequested(vtkObject*, unsigned long, void*) {
  if (!inPaint_) {
    requestRender();
  }
}

void VtkViewWidget::onCursorChanged(vtkObject*, unsigned long, void* callData) {
  if (callData != nullptr) {
    setCursor(QCursor(qtCursor(*static_cast<int*>(callData))));
  }
}

void VtkViewWidget::setModifiers(const QInputEvent* event) {
  const Qt::KeyboardModifiers mods = event->modifiers();
  interactor_->SetControlKey(mods.testFlag(Qt::ControlModifier) ? 1 : 0);
  interactor_->SetShiftKey(mods.testFlag(Qt::ShiftModifier) ? 1 : 0);
  interactor_->SetAltKey(mods.testFlag(Qt::AltModifier) ? 1 : 0);
}

void VtkViewWidget::setPosition(const QPointF& widgetPos, const QInputEvent* event,
                                int repeatCount) {
  syncSize();
  const double ratio = devicePixelRatioF();
  const Qt::KeyboardModifiers mods = event->modifiers();
  interactor_->SetEventInformationFlipY(
      toDevice(widgetPos.x(), ratio), toDevice(widgetPos.y(), ratio),
      mods.testFlag(Qt::ControlModifier) ? 1 : 0, mods.testFlag(Qt::ShiftModifier) ? 1 : 0, 0,
      repeatCount, nullptr);
  interactor_->SetAltKey(mods.testFlag(Qt::AltModifier) ? 1 : 0);
}

void VtkViewWidget::forwardButton(QMouseEvent* event, bool press, int repeatCount) {
  unsigned long vtkEvent = 0;
  switch (event->button()) {
    case Qt::LeftButton:
      vtkEvent = press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
      break;
    case Qt::MiddleButton:
      vtkEvent = press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
      break;
    case Qt::RightButton:
      vtkEvent = press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
      break;
    default:
      event->ignore();
      return;
  }
  setPosition(event->position(), event, repeatCount);
  interactor_->InvokeEvent(vtkEvent, event);
  event->accept();
}

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  forwardButton(event, true, 0);
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) { forwardButton(event, false, 0); }

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  // Qt replaces the second press by a double click; VTK expects a press with repeat count 1.
  forwardButton(event, true, 1);
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  setPosition(event->position(), event, 0);
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, event);
  event->accept();
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  setPosition(event->position(), event, 0);
  // Touchpads deliver fractions of a notch: fire one VTK event per accumulated notch.
  wheelAccumulatorY_ += event->angleDelta().y();
  wheelAccumulatorX_ += event->angleDelta().x();
  while (wheelAccumulatorY_ >= kWheelNotch) {
    wheelAccumulatorY_ -= kWheelNotch;
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  }
  while (wheelAccumulatorY_ <= -kWheelNotch) {
    wheelAccumulatorY_ += kWheelNotch;
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  }
  while (wheelAccumulatorX_ >= kWheelNotch) {
    wheelAccumulatorX_ -= kWheelNotch;
    interactor_->InvokeEvent(vtkCommand::MouseWheelLeftEvent, event);
  }
  while (wheelAccumulatorX_ <= -kWheelNotch) {
    wheelAccumulatorX_ += kWheelNotch;
    interactor_->InvokeEvent(vtkCommand::MouseWheelRightEvent, event);
  }
  event->accept();
}

void VtkViewWidget::forwardKey(QKeyEvent* event, bool press) {
  const KeyInfo key = vtkKeyInfo(*event);
  const QPoint cursorPos = mapFromGlobal(QCursor::pos());
  setPosition(QPointF(cursorPos), event, 0);
  interactor_->SetKeyCode(key.keyCode);
  interactor_->SetKeySym(key.keySym.empty() ? nullptr : key.keySym.c_str());
  interactor_->SetRepeatCount(event->isAutoRepeat() ? 1 : 0);
  if (press) {
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent, event);
    if (key.keyCode != 0) {
      interactor_->InvokeEvent(vtkCommand::CharEvent, event);
    }
  } else {
    interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, event);
  }
  event->accept();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* event) { forwardKey(event, true); }
void VtkViewWidget::keyReleaseEvent(QKeyEvent* event) { forwardKey(event, false); }

void VtkViewWidget::enterEvent(QEnterEvent* event) {
  setPosition(event->position(), event, 0);
  interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
}

void VtkViewWidget::leaveEvent(QEvent* event) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
}

bool VtkViewWidget::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::KeyRelease: {
      // Tab would otherwise move the focus instead of reaching VTK.
      auto* keyEvent = static_cast<QKeyEvent*>(event);
      if (keyEvent->key() == Qt::Key_Tab || keyEvent->key() == Qt::Key_Backtab) {
        forwardKey(keyEvent, event->type() == QEvent::KeyPress);
        return true;
      }
      break;
    }
    case QEvent::ScreenChangeInternal:
      // Moving to a screen with another device pixel ratio resizes the framebuffer.
      update();
      break;
    default:
      break;
  }
  return QOpenGLWidget::event(event);
}

}  // namespace meshwire::ui
