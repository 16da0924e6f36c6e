// The 3D view: a QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow (Debian's VTK Qt module is
// built for Qt5), forwarding every Qt input event to a VTK interactor. Hosts the paper's Sec. 4 UI.
#pragma once

#include <vtkSmartPointer.h>

#include <QColor>
#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <chrono>

class QInputEvent;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkInteractorStyle;
class vtkObject;
class vtkRenderer;

namespace meshwire::ui {

// Owns one renderer in one render window. VTK renders into its own framebuffer (NoBlit) and
// paintGL blits it into the widget's framebuffer; a render requested by VTK (interactor styles,
// widgets) schedules a Qt repaint instead of rendering directly. A repaint Qt asks for on its
// own (a sibling's relayout, a backing-store flush) with the scene and the size unchanged
// blits VTK's last frame again instead of rendering it anew: on a scan that is a second or so
// of llvmpipe, and the open's window relayout asked for such a frame before the first hover.
class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  VtkViewWidget(const VtkViewWidget&) = delete;
  VtkViewWidget& operator=(const VtkViewWidget&) = delete;

  // The OpenGL 3.2 core profile with depth and stencil VTK needs. Must be called before the
  // QApplication is constructed (it sets QSurfaceFormat's default).
  static void setDefaultSurfaceFormat();

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // Replaces the interactor style (trackball camera by default). Null restores the default.
  void setInteractorStyle(vtkInteractorStyle* style);
  vtkInteractorStyle* interactorStyle() const;

  void setBackground(const QColor& color);
  QColor background() const;

  // Fits the camera to every visible prop and schedules a repaint.
  void resetCamera();
  // Schedules a repaint (the VTK render happens inside paintGL).
  void requestRender();

  // Renders now (even an unchanged scene) and returns the frame at device-pixel resolution,
  // alpha opaque.
  QImage grabFrame();
  // Frames painted so far and when the last one ended (the open benchmark's first frame is the
  // one the window paints itself, not a grab that renders another). A repaint that only blits
  // the last frame again is no new frame.
  int framesPainted() const { return framesPainted_; }
  // How many repaints blitted the last frame again instead of rendering (tests).
  int framesReused() const { return framesReused_; }
  std::chrono::steady_clock::time_point lastFrameEnd() const { return lastFrameEnd_; }
  // grabFrame() written as PNG; false (and a logged error) when the file cannot be written.
  bool saveScreenshot(const QString& path);

  // A position in widget coordinates (Qt, logical pixels, top-left origin) as VTK display
  // coordinates (device pixels, bottom-left origin): what the interactor reports for it.
  QPoint toVtkDisplay(const QPointF& widgetPos) const;

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void onMakeCurrent(vtkObject* caller, unsigned long eventId, void* callData);
  void onIsCurrent(vtkObject* caller, unsigned long eventId, void* callData);
  void onRenderRequested(vtkObject* caller, unsigned long eventId, void* callData);
  void onCursorChanged(vtkObject* caller, unsigned long eventId, void* callData);
  void syncSize();
  // The latest modification time of everything a render draws: the renderers, their cameras,
  // lights and props (a prop's redraw time covers its property, mapper and mapper input).
  unsigned long long sceneStamp() const;
  void setModifiers(const QInputEvent* event);
  void setPosition(const QPointF& widgetPos, const QInputEvent* event, int repeatCount);
  void forwardButton(QMouseEvent* event, bool press, int repeatCount);
  void forwardKey(QKeyEvent* event, bool press);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkInteractorStyle> defaultStyle_;
  bool inPaint_ = false;
  int framesPainted_ = 0;
  int framesReused_ = 0;
  // The render is redone when asked for (requestRender, VTK's render requests, a grab, a new
  // context), when the scene changed since the last one, or when the size did.
  bool renderRequested_ = true;
  unsigned long long renderedStamp_ = 0;
  int renderedSize_[2] = {-1, -1};
  std::chrono::steady_clock::time_point lastFrameEnd_{};
  int wheelAccumulatorY_ = 0;
  int wheelAccumulatorX_ = 0;
};

}  // namespace meshwire::ui
