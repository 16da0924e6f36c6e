// Hover and seeding for the GUI (paper 3.4 and Sec. 4): the cursor is snapped, the live path
// follows it, clicks and keys place, undo, finish and close seeds, and committed features are
// edited (move, insert, delete, re-route), every one of them by core's one feature editor
// (core::LivePath), whose trees are allocated once per mesh. Qt-free; it routes nothing itself.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/refine/path_refiner.h"
#include "core/retrace/profile_retrace.h"
#include "core/smooth/feature_spline.h"
#include "core/wrap/live_path.h"
#include "core/wrap/snapping.h"
#include "ui/document/feature_list.h"
#include "ui/document/mesh_session.h"

namespace meshwire::ui {

// What the user chose in the tools panel; it applies to every new hover.
struct ToolSettings {
  bool snap = true;
  core::SnapOptions snapOptions;
  core::WrapMethod method = core::WrapMethod::Livelane;
  std::optional<double> window;  // livelane wd, model units; unset: windowEdges * L
  double windowEdges = 8.0;
  core::SmoothMode smoothing = core::SmoothMode::None;
  // Refinement of committed features off the edge graph (ALGORITHMS.md section 8), as
  // `trace --refine` (default feature); the live segment stays the edge path.
  core::RefineMode refine = core::RefineMode::Feature;
  // The second pass, as `trace --retrace` (default auto): a feature is traced again along its
  // fitted crease when it is finished or closed, the whole feature as trace does it; an edit
  // of a finished feature re-traces the segments it routes again.
  core::RetraceMode retrace = core::RetraceMode::Auto;
  std::optional<double> sampleSpacing;
  bool showTree = false;         // scissors shortest-path tree (paper Fig. 4a)
  bool showTrajectory = false;   // snapping trajectory polyline
  bool colorLinesByBac = false;  // committed lines coloured by BAC along them
};

struct Hover {
  VertexId picked = -1;
  // The picked surface point (triangle + barycentric), when the pick gave one; `picked` is then
  // its nearest corner, where the graph search runs from and to.
  std::optional<core::SurfacePoint> pickedPoint;
  VertexId cursor = -1;  // after snapping
  // The exact point a click puts the seed on (the committed curve passes through it):
  // pickedPoint while snapping is off or left the cursor at its corner; with snapping and
  // refinement (core::snapsSeedPoints) the feature's point beside the snapped cursor vertex
  // (sub-vertex snap), so the seed stores where the curve starts rather than the click.
  std::optional<core::SurfacePoint> cursorPoint;
  std::vector<VertexId> trajectory;  // snapping trajectory, picked first
  std::vector<VertexId> livePath;    // active seed -> cursor, empty if none
  int autoSeedsAdded = 0;            // livelane seeds committed by this hover
};

class SeedingController {
 public:
  SeedingController(const MeshSession& session, FeatureList& features);
  ~SeedingController();

  // The mesh or its weights changed: the editor is made anew (new mesh) or re-bound.
  void meshChanged();
  void fieldsChanged();

  void setToolSettings(const ToolSettings& settings);
  const ToolSettings& toolSettings() const { return tools_; }
  core::LivePathOptions livePathOptions() const;
  double windowRadius() const;

  // The snapped cursor of a picked vertex (the vertex itself when snapping is off).
  core::SnapResult snap(VertexId picked) const;
  // Snaps, then updates the live path of the active feature (it ends at the cursor vertex:
  // the cheap part; the point joins the curve when a seed is placed). `featuresChanged` is set
  // when livelane committed automatic seeds.
  const Hover& hover(VertexId picked, bool* featuresChanged = nullptr);
  // The hover of a picked surface point: picked is its nearest corner (SurfacePoint::
  // nearestCorner, as `trace --seed-points` takes it); a point off the mesh is a miss.
  const Hover& hover(const core::SurfacePoint& picked, bool* featuresChanged = nullptr);
  const Hover& lastHover() const { return hover_; }
  void clearHover() { hover_ = {}; }
  // Keeps the cursor, drops the live path (after an edit that ends live tracing).
  void dropLivePath() { hover_.livePath.clear(); }

  // Each returns false with lastError() when nothing changed.
  bool placeSeed();
  bool undoLastSeed();
  bool finishFeature();
  bool closeFeature();
  bool cancelFeature();
  // `point`: the seed's exact surface point (a triangle with the vertex as a corner), if any.
  bool moveSeed(int feature, int seed, VertexId vertex,
                std::optional<core::SurfacePoint> point = std::nullopt);
  std::optional<int> insertSeed(int feature, VertexId onPath,
                                std::optional<core::SurfacePoint> point = std::nullopt);
  bool deleteSeed(int feature, int seed);
  bool rerouteFeature(int feature);
  // Re-routes every finished feature; false (with lastError naming them) for those that
  // have no path on the current weights (they keep their old route).
  bool rerouteAll();
  // A seed drag: beginDrag records one undo snapshot, dragTo re-routes live on every mouse
  // move, endDrag closes the gesture (cancel: back to where it began).
  bool beginDrag(int feature, int seed);
  bool dragTo(VertexId vertex, std::optional<core::SurfacePoint> point = std::nullopt);
  void endDrag(bool cancel = false);
  std::optional<std::pair<int, int>> dragging() const { return drag_; }

  // The whole shortest-path tree from `root` (paper Fig. 4a), for display.
  const core::ShortestPathTree* fullTree(VertexId root);
  // Repeated vertices of the last routed feature where no simple route existed.
  const std::vector<VertexId>& lastRepeats() const { return repeats_; }
  const std::string& lastError() const { return error_; }

 private:
  bool fail(const std::string& message);
  const Hover& hoverWith(VertexId picked, std::optional<core::SurfacePoint> point,
                         bool* featuresChanged);
  // The last hover again (the editor's live path went stale), with its surface point.
  void rehover() { hoverWith(hover_.picked, hover_.pickedPoint, nullptr); }
  // The editor with feature `index` loaded (reloaded only if the list changed meanwhile).
  core::LivePath* editorFor(int index);
  // Copies the editor's feature into the list (with an undo snapshot unless `quietly`). A
  // finished feature is re-traced along its fitted crease first when `retrace` and the tools
  // ask for it: all of it when this store finishes it, else the segments not in `before` (the
  // state whose segments were re-traced: the stored one, or the one a drag started from; a
  // drag's moves skip it and the release stores the re-traced feature). The editor then holds
  // the stored feature, so later edits (insert a seed on the drawn path) see the segments drawn.
  void store(int index, bool quietly = false, bool retrace = true,
             const core::FeaturePath* before = nullptr);

  const MeshSession& session_;
  FeatureList& features_;
  ToolSettings tools_;
  std::unique_ptr<core::LivePath> editor_;
  int loaded_ = -1;              // the list index the editor holds
  uint64_t loadedRevision_ = 0;  // the list revision it was loaded or stored at
  Hover hover_;
  std::optional<std::pair<int, int>> drag_;
  core::FeaturePath dragStart_;  // the dragged feature as it was before the drag
  std::vector<VertexId> repeats_;
  std::string error_;
};

}  // namespace meshwire::ui
