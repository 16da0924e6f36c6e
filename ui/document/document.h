// The editing session behind the window (paper Sec. 4's interactive tool): the loaded mesh, its
// fields, the tool settings and the feature list, with undo/redo. Qt-free; holds no algorithm.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"
#include "core/smooth/feature_spline.h"
#include "core/wrap/live_path.h"
#include "core/wrap/snapping.h"

namespace meshwire::core {
class TriangleClosestPoint;
}

namespace meshwire::ui {

using core::VertexId;

// What the user chose in the tools panel; the document applies it to every new hover.
struct ToolSettings {
  bool snap = true;
  core::SnapOptions snapOptions;
  core::WrapMethod method = core::WrapMethod::Livelane;
  std::optional<double> window;  // livelane wd, model units; unset: windowEdges * L
  double windowEdges = 8.0;
  core::SmoothMode smoothing = core::SmoothMode::None;
  std::optional<double> sampleSpacing;
  bool showTree = false;        // scissors shortest-path tree (paper Fig. 4a)
  bool showTrajectory = false;  // snapping trajectory polyline
};

// One feature line: seeds in order, segments[i] the path seed i -> seed i + 1 (both ends; a
// closed feature has one more, last seed -> first seed). Mesh vertex ids.
struct Feature {
  std::string name;
  std::array<uint8_t, 3> color{230, 57, 70};
  core::WrapMethod method = core::WrapMethod::Livelane;
  std::vector<core::Seed> seeds;
  std::vector<std::vector<VertexId>> segments;
  bool closed = false;
  bool finished = false;
  bool visible = true;

  // Segments joined, first seed first; a closed feature ends with its first seed again.
  std::vector<VertexId> path() const;
  // Indices into path() of every seed (closed: without the repeated first).
  std::vector<int> seedPositions() const;
  bool operator==(const Feature& other) const;
};

// What changed, for observers (the view redraws, panels refresh, autosave writes).
enum class Change { Mesh, Fields, Features, Live, Settings, Selection };

class Document {
 public:
  Document();
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // ---- mesh and fields ----
  // Takes the mesh; clears features, history and selection. Fields are not computed yet.
  void setMesh(core::LoadedMesh mesh);
  bool hasMesh() const { return mesh_ != nullptr; }
  const core::LoadedMesh& loadedMesh() const { return *mesh_; }
  const core::Mesh& mesh() const { return mesh_->mesh; }
  // The content hash recorded in sessions (FNV-1a 64 of the mesh file's bytes, hex); empty
  // when the file cannot be read.
  const std::string& meshHash() const { return meshHash_; }

  void setFieldOptions(const core::FieldOptions& options);
  const core::FieldOptions& fieldOptions() const { return fieldOptions_; }
  // Brings the fields up to date (may run on a worker thread: nothing else may touch the
  // document meanwhile; the GUI marks itself busy). Throws core::Cancelled when progress
  // returns false. A weight change recomputes the costs only (MeshFields does that).
  void updateFields(const core::ProgressCallback& progress = {});
  // Call on the GUI thread after updateFields returned (re-roots the live engine on the new
  // weights and notifies).
  void fieldsUpdated();
  bool fieldsReady() const { return fieldsReady_; }
  const core::FieldSet& fields() const { return *fieldSet_; }
  const core::MeshFields* meshFields() const { return meshFields_.get(); }

  // ---- tools ----
  void setToolSettings(const ToolSettings& settings);
  const ToolSettings& toolSettings() const { return tools_; }
  core::LivePathOptions livePathOptions() const;
  double windowRadius() const;

  // ---- hover and seeding (the interactor style calls these) ----
  struct Hover {
    VertexId picked = -1;
    VertexId cursor = -1;              // after snapping
    std::vector<VertexId> trajectory;  // snapping trajectory, picked first
    std::vector<VertexId> livePath;    // active seed -> cursor, empty if none
    int autoSeedsAdded = 0;            // livelane seeds committed by this hover
  };
  // The snapped cursor of a picked vertex (the vertex itself when snapping is off).
  core::SnapResult snap(VertexId picked) const;
  // Snaps, then updates the live path of the active feature. Returns the hover state.
  const Hover& hover(VertexId picked);
  const Hover& lastHover() const { return hover_; }
  void clearHover();

  // Left click: starts a feature at the cursor, or commits the live path (the cursor becomes a
  // user seed). False (with lastError()) when there is nothing to commit.
  bool placeSeed();
  bool undoLastSeed();   // Backspace; the only seed left: cancels the feature
  bool finishFeature();  // Enter
  bool closeFeature();   // C: closes the active (or else the selected) feature
  void cancelFeature();  // Esc
  bool moveSeed(int feature, int seed, VertexId vertex);
  std::optional<int> insertSeed(int feature, VertexId onPath);
  bool deleteSeed(int feature, int seed);
  // Routes every segment of a feature again between its seeds (automatic ones included) on
  // the current weights: after a weight change, committed features keep their old paths
  // until asked. Undoable; false (feature unchanged) when a segment has no path.
  bool rerouteFeature(int feature);

  // ---- feature list ----
  const std::vector<Feature>& features() const { return features_; }
  std::optional<int> activeFeature() const { return active_; }
  bool deleteFeature(int index);
  bool renameFeature(int index, const std::string& name);
  bool setFeatureColor(int index, std::array<uint8_t, 3> color);
  bool setFeatureVisible(int index, bool visible);
  double featureLength(int index) const;
  // The smoothed curve of a finished feature under the current smoothing (cached); nullopt
  // with smoothing off or on failure.
  std::optional<core::SmoothedCurve> smoothedCurve(int index) const;

  // Finds the seed (feature, index) at `vertex`, or the feature whose path contains it.
  std::optional<std::pair<int, int>> seedAt(VertexId vertex) const;
  std::optional<int> featureOnPath(VertexId vertex) const;

  // ---- region of a closed feature ----
  // Selects the triangles on `inside`'s side of the closed feature nearest to it that encloses
  // it; false (lastError) when none does.
  bool selectRegion(VertexId inside);
  const std::vector<int>& selectedRegion() const { return region_; }
  std::optional<int> regionFeature() const { return regionFeature_; }
  void clearRegion();

  // ---- undo ----
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

  // ---- files ----
  // VTP with every feature (raw path and, with smoothing on, the smoothed curve). Throws.
  void exportVtp(const std::string& path) const;
  // The selected region as its own VTP. Throws.
  void exportRegion(const std::string& path) const;
  // Replaces the feature list (session load, recovery), as one undoable edit.
  void setFeatures(std::vector<Feature> features);

  const std::string& lastError() const { return error_; }

  // Observers, called on every change (on the thread that made it).
  using Listener = std::function<void(Change)>;
  int addListener(Listener listener);
  void removeListener(int id);

  // A counter bumped by every feature edit (autosave and caches compare it).
  uint64_t revision() const { return revision_; }

 private:
  struct Snapshot {
    std::vector<Feature> features;
    std::optional<int> active;
  };
  void pushUndo();
  // Undo and redo: the current state goes onto `to`, the top of `from` becomes current.
  void restoreSnapshot(std::vector<Snapshot>& from, std::vector<Snapshot>& to);
  void notify(Change change);
  void featuresChanged();
  bool fail(const std::string& message);
  // The active feature's engine, rooted at its last seed (re-created when stale).
  core::LivePath* engine();
  void resetEngine();
  // Appends the engine's seeds and segments not yet in the active feature; returns how many.
  int absorb(const core::LivePath& live);
  // Path a -> b as the engine would route an edit (livelane: a's window if b is reached inside
  // it, else unrestricted).
  std::optional<std::vector<VertexId>> route(VertexId a, VertexId b, core::WrapMethod method);
  // Re-routes the segments i of `feature` for which which(i) holds; false on the first
  // segment without a path (the feature is then partly re-routed: callers work on a copy).
  bool routeSegments(Feature& feature, const std::function<bool(int)>& which);
  const core::TriangleClosestPoint& surface() const;
  std::string nextFeatureName() const;

  std::unique_ptr<core::LoadedMesh> mesh_;
  std::string meshHash_;
  core::FieldOptions fieldOptions_;
  std::unique_ptr<core::MeshFields> meshFields_;
  const core::FieldSet* fieldSet_ = nullptr;
  bool fieldsReady_ = false;
  ToolSettings tools_;

  std::vector<Feature> features_;
  std::optional<int> active_;
  std::unique_ptr<core::LivePath> engine_;
  VertexId engineRoot_ = -1;
  size_t absorbed_ = 1;  // engine seeds already copied into the active feature
  Hover hover_;

  std::vector<int> region_;
  std::optional<int> regionFeature_;

  std::vector<Snapshot> undo_, redo_;
  uint64_t revision_ = 0;
  std::string error_;

  struct SmoothCache {
    uint64_t revision = 0;
    core::SmoothMode mode = core::SmoothMode::None;
    std::optional<double> spacing;
    std::optional<core::SmoothedCurve> curve;
    bool valid = false;
  };
  mutable std::vector<SmoothCache> smoothCache_;
  mutable std::unique_ptr<core::TriangleClosestPoint> surface_;

  std::vector<std::pair<int, Listener>> listeners_;
  int nextListener_ = 1;
};

// The colour palette features cycle through.
std::array<uint8_t, 3> featurePaletteColor(int index);

}  // namespace meshwire::ui
