// The interactor style of the tracing tool (paper Sec. 3.4 and 4): mouse moves snap the cursor
// and update the live path, clicks place and edit seeds, keys finish, close, undo or cancel.
// It turns input into calls on the Document and fires events; it holds no Qt type.
#pragma once

#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>

#include <optional>
#include <string>
#include <vector>

#include "ui/document/document.h"

namespace meshwire::ui {

class FeatureScene;
class SurfacePicker;

// Custom events, one enum from vtkCommand::UserEvent (STYLE.md). callData: see each.
enum WireEvent : unsigned long {
  HoverEvent = vtkCommand::UserEvent + 1,  // nothing; read Document::lastHover()
  SeedPlacedEvent,                         // nothing
  FeatureFinishedEvent,
  FeatureClosedEvent,
  FeatureCancelledEvent,
  SeedMovedEvent,
  SeedInsertedEvent,
  SeedRemovedEvent,
  RegionSelectedEvent,
  ActionFailedEvent,  // const char*: the message
};

// Bindings (also in bindingsHtml()): left click seeds, left drag on a seed moves it, left click
// on a committed path (no feature in progress) inserts a seed, Alt+left click selects the
// region a closed feature encloses; middle/right/wheel and Ctrl/Shift+left drive the camera.
class WireInteractorStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static WireInteractorStyle* New();
  vtkTypeMacro(WireInteractorStyle, vtkInteractorStyleTrackballCamera)

      WireInteractorStyle(const WireInteractorStyle&) = delete;
  WireInteractorStyle& operator=(const WireInteractorStyle&) = delete;

  void setDocument(Document* document) { document_ = document; }
  void setPicker(SurfacePicker* picker) { picker_ = picker; }
  void setScene(FeatureScene* scene) { scene_ = scene; }

  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnKeyPress() override;
  void OnChar() override;

  // A hover at display position (x, y): pick, snap, live path, scene update. Returns the
  // picked vertex (-1 on a miss). What OnMouseMove does; the benchmark calls it directly.
  VertexId hoverAt(int x, int y);
  // Milliseconds of every hover since the last clear: mouse-move event to updated path
  // geometry, render excluded.
  const std::vector<double>& hoverTimesMs() const { return hoverTimes_; }
  void clearHoverTimes() { hoverTimes_.clear(); }

  const std::string& lastMessage() const { return message_; }

  // Help > Bindings text.
  static std::string bindingsHtml();

 protected:
  WireInteractorStyle();
  ~WireInteractorStyle() override = default;

 private:
  // The pick at (x, y): the surface point (triangle + barycentric on the core mesh) when the
  // picked cell is that triangle, and its nearest corner; empty on a miss.
  struct Picked {
    VertexId vertex = -1;
    std::optional<core::SurfacePoint> point;
  };
  std::optional<Picked> pickSurface(int x, int y);
  std::optional<VertexId> pickVertex(int x, int y);
  void report(bool ok, unsigned long event);
  void render();

  Document* document_ = nullptr;
  SurfacePicker* picker_ = nullptr;
  FeatureScene* scene_ = nullptr;
  bool pressed_ = false;
  bool dragging_ = false;
  int pressX_ = 0, pressY_ = 0;
  std::optional<std::pair<int, int>> grabbedSeed_;
  std::vector<double> hoverTimes_;
  std::string message_;
};

}  // namespace meshwire::ui
