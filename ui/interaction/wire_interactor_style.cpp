// WireInteractorStyle: mouse and keys onto Document calls (paper Sec. 4's tool); a pick is a
// surface point (triangle + barycentric) and its nearest vertex (ARCHITECTURE.md, Picking).
#include "ui/interaction/wire_interactor_style.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <exception>

#include "ui/interaction/feature_scene.h"
#include "ui/view/cell_pick.h"

namespace meshwire::ui {

vtkStandardNewMacro(WireInteractorStyle);

namespace {
constexpr int kDragThresholdPx = 4;
}

WireInteractorStyle::WireInteractorStyle() = default;

std::string WireInteractorStyle::bindingsHtml() {
  return "<h3>Tracing</h3><table>"
         "<tr><td><b>Mouse move</b></td><td>snap the cursor (green marker) and follow it with "
         "the live path</td></tr>"
         "<tr><td><b>Left click</b></td><td>place a seed (the first click starts a "
         "feature)</td></tr>"
         "<tr><td><b>Left drag on a seed</b></td><td>move the seed (its two segments "
         "re-route)</td></tr>"
         "<tr><td><b>Left click on a finished path</b></td><td>insert a seed there (no feature "
         "in progress)</td></tr>"
         "<tr><td><b>Alt+Left click</b></td><td>select the region a closed feature encloses "
         "(File &gt; Export region)</td></tr>"
         "<tr><td><b>Enter</b></td><td>finish the open feature</td></tr>"
         "<tr><td><b>C</b></td><td>close the feature into a loop</td></tr>"
         "<tr><td><b>Backspace</b></td><td>remove the last seed</td></tr>"
         "<tr><td><b>Esc</b></td><td>cancel the feature in progress</td></tr>"
         "<tr><td><b>Ctrl+Z / Ctrl+Shift+Z</b></td><td>undo / redo</td></tr>"
         "</table><p>Livelane's automatic seeds are cyan, user seeds yellow; the translucent "
         "sphere is the livelane window.</p>"
         "<h3>Camera</h3><table>"
         "<tr><td><b>Right drag</b> / <b>wheel</b></td><td>zoom</td></tr>"
         "<tr><td><b>Middle drag</b> / <b>Shift+Left drag</b></td><td>pan</td></tr>"
         "<tr><td><b>Left drag</b> (not on a seed) / <b>Ctrl+Left drag</b></td><td>rotate</td></tr>"
         "<tr><td><b>Ctrl+Shift+Left drag</b></td><td>spin</td></tr>"
         "<tr><td><b>R</b></td><td>reset view</td></tr>"
         "</table>";
}

std::optional<WireInteractorStyle::Picked> WireInteractorStyle::pickSurface(int x, int y) {
  if (picker_ == nullptr || CurrentRenderer == nullptr) return std::nullopt;
  const auto hit = picker_->pick(x, y, CurrentRenderer);
  if (!hit || hit->vertexId < 0) return std::nullopt;
  Picked picked;
  picked.vertex = static_cast<VertexId>(hit->vertexId);
  if (document_ == nullptr || !document_->hasMesh()) return picked;
  // The shown mesh's cells are the core mesh's triangles (vtk::toPolyData keeps their order);
  // the weights go to the triangle's corners by id, so a reordered cell still maps right, and
  // a cell that is not that triangle gives no point (the pick's nearest vertex still does).
  const core::Mesh& mesh = document_->mesh();
  if (hit->cellId < 0 || hit->cellId >= mesh.triangleCount()) return picked;
  const core::Triangle& corners = mesh.triangle(static_cast<int>(hit->cellId));
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    int matched = -1;
    for (int j = 0; j < 3; ++j)
      if (hit->trianglePoints[static_cast<size_t>(j)] == corners[static_cast<size_t>(k)])
        matched = j;
    if (matched < 0) return picked;
    weights[k] = hit->barycentric[static_cast<size_t>(matched)];
  }
  try {
    picked.point = core::SurfacePoint::inTriangle(mesh, static_cast<int>(hit->cellId), weights);
    picked.vertex = picked.point->nearestCorner(mesh);  // as `trace --seed-points` takes it
  } catch (const std::exception&) {
    picked.point.reset();
  }
  return picked;
}

std::optional<VertexId> WireInteractorStyle::pickVertex(int x, int y) {
  const auto picked = pickSurface(x, y);
  if (!picked) return std::nullopt;
  return picked->vertex;
}

void WireInteractorStyle::render() {
  if (Interactor != nullptr) Interactor->Render();
}

VertexId WireInteractorStyle::hoverAt(int x, int y) {
  if (document_ == nullptr || !document_->hasMesh()) return -1;
  const auto start = std::chrono::steady_clock::now();
  FindPokedRenderer(x, y);
  const std::optional<Picked> picked = pickSurface(x, y);
  try {
    if (picked && picked->point) {
      document_->hover(*picked->point);
    } else if (picked) {
      document_->hover(picked->vertex);
    } else {
      document_->clearHover();
    }
    if (scene_ != nullptr) scene_->updateLive(*document_);
  } catch (const std::exception& e) {
    message_ = e.what();
    InvokeEvent(ActionFailedEvent, const_cast<char*>(message_.c_str()));
  }
  hoverTimes_.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  InvokeEvent(HoverEvent, nullptr);
  return picked ? picked->vertex : -1;
}

void WireInteractorStyle::OnMouseMove() {
  if (State != VTKIS_NONE) {
    Superclass::OnMouseMove();
    return;
  }
  const int* pos = Interactor->GetEventPosition();
  const bool moved = std::abs(pos[0] - pressX_) > kDragThresholdPx ||
                     std::abs(pos[1] - pressY_) > kDragThresholdPx;
  if (pressed_ && moved && !dragging_) {
    if (!grabbedSeed_) {
      // A left drag that did not grab a seed rotates the camera, as in every VTK viewer.
      pressed_ = false;
      GrabFocus(EventCallbackCommand);
      StartRotate();
      Superclass::OnMouseMove();
      return;
    }
    dragging_ = document_->beginSeedDrag(grabbedSeed_->first, grabbedSeed_->second);
    if (!dragging_) {
      pressed_ = false;
      report(false, SeedMovedEvent);
      return;
    }
  }
  hoverAt(pos[0], pos[1]);
  if (dragging_) {
    // The dragged seed follows the (snapped) cursor and its segments re-route at once.
    try {
      const Document::Hover& hover = document_->lastHover();
      if (hover.cursor >= 0)  // the scene redraws on the change
        document_->dragSeedTo(hover.cursor, hover.cursorPoint);
    } catch (const std::exception& e) {
      message_ = e.what();
      InvokeEvent(ActionFailedEvent, const_cast<char*>(message_.c_str()));
    }
  }
  render();
}

void WireInteractorStyle::OnLeftButtonDown() {
  // Modified drags are the camera's (pan, rotate, spin); plain left is the tool's.
  if (Interactor->GetShiftKey() != 0 || Interactor->GetControlKey() != 0) {
    const bool ctrl = Interactor->GetControlKey() != 0, shift = Interactor->GetShiftKey() != 0;
    FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
    if (CurrentRenderer == nullptr) return;
    GrabFocus(EventCallbackCommand);
    if (ctrl && shift)
      StartSpin();
    else if (shift)
      StartPan();
    else
      StartRotate();
    return;
  }
  if (document_ == nullptr || !document_->hasMesh()) return;
  const int* pos = Interactor->GetEventPosition();
  pressed_ = true;
  dragging_ = false;
  pressX_ = pos[0];
  pressY_ = pos[1];
  grabbedSeed_.reset();
  FindPokedRenderer(pos[0], pos[1]);
  if (const auto picked = pickSurface(pos[0], pos[1])) {
    // Grab the seed nearest to the picked point within about one edge (a seed at its own
    // surface point is measured there).
    const core::Mesh& mesh = document_->mesh();
    const core::Vec3 p = picked->point ? picked->point->position : mesh.point(picked->vertex);
    double best = 1.5 * mesh.meanEdgeLength();
    const auto& features = document_->features();
    for (int f = 0; f < static_cast<int>(features.size()); ++f) {
      if (!features[static_cast<size_t>(f)].visible) continue;
      const auto& seeds = features[static_cast<size_t>(f)].seeds;
      for (int s = 0; s < static_cast<int>(seeds.size()); ++s) {
        const core::Seed& seed = seeds[static_cast<size_t>(s)];
        const double d = ((seed.point ? seed.point->position : mesh.point(seed.vertex)) - p).norm();
        if (d <= best) {
          best = d;
          grabbedSeed_ = std::pair{f, s};
        }
      }
    }
  }
}

void WireInteractorStyle::OnLeftButtonUp() {
  if (State != VTKIS_NONE) {
    switch (State) {
      case VTKIS_PAN:
        EndPan();
        break;
      case VTKIS_SPIN:
        EndSpin();
        break;
      case VTKIS_ROTATE:
        EndRotate();
        break;
      default:
        break;
    }
    if (Interactor != nullptr) ReleaseFocus();
    return;
  }
  if (!pressed_ || document_ == nullptr) return;
  pressed_ = false;
  try {
    const int* pos = Interactor->GetEventPosition();
    if (dragging_ && grabbedSeed_) {
      dragging_ = false;
      hoverAt(pos[0], pos[1]);
      const Document::Hover& hover = document_->lastHover();
      const bool moved = hover.cursor < 0 || document_->dragSeedTo(hover.cursor, hover.cursorPoint);
      document_->endSeedDrag();
      report(moved, SeedMovedEvent);
      grabbedSeed_.reset();
      render();
      return;
    }
    grabbedSeed_.reset();
    if (Interactor->GetAltKey() != 0) {
      if (const auto picked = pickVertex(pos[0], pos[1]))
        report(document_->selectRegion(*picked), RegionSelectedEvent);
      render();
      return;
    }
    hoverAt(pos[0], pos[1]);
    const Document::Hover& hover = document_->lastHover();
    if (!document_->activeFeature() && hover.cursor >= 0) {
      // A click on a finished path inserts a seed there instead of starting a feature.
      for (VertexId v : {hover.picked, hover.cursor}) {
        if (v < 0 || document_->seedAt(v)) continue;
        if (const auto f = document_->featureOnPath(v)) {
          const auto point = v == hover.cursor ? hover.cursorPoint : hover.pickedPoint;
          report(document_->insertSeed(*f, v, point).has_value(), SeedInsertedEvent);
          render();
          return;
        }
      }
    }
    report(document_->placeSeed(), SeedPlacedEvent);
    hoverAt(pos[0], pos[1]);
  } catch (const std::exception& e) {
    message_ = e.what();
    InvokeEvent(ActionFailedEvent, const_cast<char*>(message_.c_str()));
  }
  render();
}

void WireInteractorStyle::report(bool ok, unsigned long event) {
  if (ok) {
    InvokeEvent(event, nullptr);
  } else {
    message_ = document_->lastError();
    InvokeEvent(ActionFailedEvent, const_cast<char*>(message_.c_str()));
  }
}

void WireInteractorStyle::OnKeyPress() {
  if (document_ == nullptr || Interactor == nullptr) return;
  const std::string key = Interactor->GetKeySym() != nullptr ? Interactor->GetKeySym() : "";
  // Ctrl combinations belong to the window's shortcuts (undo, redo, open, ...).
  if (Interactor->GetControlKey() != 0) return;
  try {
    if (key == "BackSpace") {
      report(document_->undoLastSeed(), SeedRemovedEvent);
    } else if (key == "Return" || key == "KP_Enter") {
      report(document_->finishFeature(), FeatureFinishedEvent);
    } else if (key == "c" || key == "C") {
      report(document_->closeFeature(), FeatureClosedEvent);
    } else if (key == "Escape") {
      if (document_->activeFeature()) {
        document_->cancelFeature();
        InvokeEvent(FeatureCancelledEvent, nullptr);
      } else {
        document_->clearRegion();
      }
    } else if (key == "r" || key == "R") {
      FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
      if (CurrentRenderer != nullptr) CurrentRenderer->ResetCamera();
    } else {
      return;
    }
    if (scene_ != nullptr) scene_->updateLive(*document_);
  } catch (const std::exception& e) {
    message_ = e.what();
    InvokeEvent(ActionFailedEvent, const_cast<char*>(message_.c_str()));
  }
  render();
}

// VTK's default character bindings (e/q quit, w/s wireframe, 3 stereo, ...) would fight the
// tool's keys; every key goes through OnKeyPress instead.
void WireInteractorStyle::OnChar() {}

}  // namespace meshwire::ui
