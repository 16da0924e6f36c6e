// The editing session behind the window (paper Sec. 4's interactive tool), composed of three
// parts a newcomer finds by name: MeshSession (mesh + fields), FeatureList (features, undo,
// redo) and SeedingController (hover, seeding and edits through core's feature editor). This
// facade adds the region selection, the export and change notification. Qt-free.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/feature/feature_tracer.h"
#include "core/measure/measured_curve.h"
#include "core/region/feature_region.h"
#include "core/smooth/feature_spline.h"
#include "ui/document/feature.h"
#include "ui/document/feature_list.h"
#include "ui/document/mesh_session.h"
#include "ui/document/seeding_controller.h"

namespace meshwire::ui {

// What changed, for observers (the view redraws, panels refresh, autosave writes).
enum class Change { Mesh, Fields, Features, Live, Settings, Selection };

class Document {
 public:
  using Hover = ui::Hover;

  Document();
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  MeshSession& session() { return session_; }
  const MeshSession& session() const { return session_; }
  const FeatureList& featureList() const { return features_; }
  SeedingController& seeding() { return seeding_; }
  const SeedingController& seeding() const { return seeding_; }

  // ---- mesh and fields (MeshSession) ----
  // Takes the mesh; clears features, history and selection. Fields are not computed yet.
  void setMesh(core::LoadedMesh mesh);
  bool hasMesh() const { return session_.hasMesh(); }
  const core::LoadedMesh& loadedMesh() const { return session_.loadedMesh(); }
  const core::Mesh& mesh() const { return session_.mesh(); }
  const std::string& meshHash() const { return session_.meshHash(); }
  void setFieldOptions(const core::FieldOptions& options);
  const core::FieldOptions& fieldOptions() const { return session_.fieldOptions(); }
  // Brings the fields up to date (may run on a worker thread: nothing else may touch the
  // document meanwhile; the GUI marks itself busy). Throws core::Cancelled when progress
  // returns false. A weight change recomputes the costs only (MeshFields does that).
  void updateFields(const core::ProgressCallback& progress = {});
  // Call on the GUI thread after updateFields returned (re-binds the editor and notifies).
  void fieldsUpdated();
  bool fieldsReady() const { return session_.fieldsReady(); }
  const core::FieldSet& fields() const { return session_.fields(); }
  const core::MeshFields* meshFields() const { return session_.meshFields(); }

  // ---- tools, hover and seeding (SeedingController) ----
  void setToolSettings(const ToolSettings& settings);
  const ToolSettings& toolSettings() const { return seeding_.toolSettings(); }
  core::LivePathOptions livePathOptions() const { return seeding_.livePathOptions(); }
  double windowRadius() const { return seeding_.windowRadius(); }
  core::SnapResult snap(VertexId picked) const { return seeding_.snap(picked); }
  const Hover& hover(VertexId picked);
  // A picked surface point (the view's pick): a click then puts the seed on this point, and
  // the committed curve passes through it exactly (SeedingController::hover).
  const Hover& hover(const core::SurfacePoint& picked);
  const Hover& lastHover() const { return seeding_.lastHover(); }
  void clearHover();
  // Left click: starts a feature at the cursor, or commits the live path (the cursor becomes a
  // user seed). False (with lastError()) when there is nothing to commit.
  bool placeSeed();
  bool undoLastSeed();   // Backspace; the only seed left: cancels the feature
  bool finishFeature();  // Enter
  bool closeFeature();   // C: closes the active feature
  void cancelFeature();  // Esc
  // `point`: the seed's exact surface point (a triangle with `vertex` as a corner), if any.
  bool moveSeed(int feature, int seed, VertexId vertex,
                std::optional<core::SurfacePoint> point = std::nullopt);
  std::optional<int> insertSeed(int feature, VertexId onPath,
                                std::optional<core::SurfacePoint> point = std::nullopt);
  bool deleteSeed(int feature, int seed);
  // Routes a feature (or every finished one) again between its seeds on the current
  // weights: after a weight change, committed features keep their paths until asked.
  bool rerouteFeature(int feature);
  bool rerouteAll();
  // A seed drag re-routes on every mouse move; the gesture is one undo step.
  bool beginSeedDrag(int feature, int seed);
  bool dragSeedTo(VertexId vertex, std::optional<core::SurfacePoint> point = std::nullopt);
  void endSeedDrag(bool cancel = false);

  // ---- feature list (FeatureList) ----
  const std::vector<Feature>& features() const { return features_.items(); }
  std::optional<int> activeFeature() const { return features_.active(); }
  bool deleteFeature(int index);
  bool renameFeature(int index, const std::string& name);
  bool setFeatureColor(int index, std::array<uint8_t, 3> color);
  bool setFeatureVisible(int index, bool visible);
  double featureLength(int index) const;
  // A feature's curve as `meshwire-cli trace` gives it for the same seeds and routes: the
  // refined curve (tools' refine on) and the smoothed one (smoothing on), through the same
  // core::FeatureTracer. Cached per feature until it, the fields or those tools change;
  // nullptr without fields, for a feature of one seed, or when post-processing failed.
  const core::TracedFeature* featureCurve(int index) const;
  // The smoothed curve of featureCurve (nullopt with smoothing off or on failure).
  std::optional<core::SmoothedCurve> smoothedCurve(int index) const;
  std::optional<std::pair<int, int>> seedAt(VertexId vertex) const {
    return features_.seedAt(vertex);
  }
  std::optional<int> featureOnPath(VertexId vertex) const {
    return features_.featureOnPath(vertex);
  }
  // A feature measured along its path (arc length, AC, BAC, turning), as `meshwire-cli
  // measure` reports it; nullopt without fields or for a feature of one seed.
  std::optional<core::MeasuredCurve> measureFeature(int index) const;
  // The measurement CSV of the given features (every one when empty). Throws IoError.
  void exportMeasurementCsv(const std::string& path, std::vector<int> features = {}) const;
  // Replaces the feature list (session load, recovery), as one undoable edit.
  void setFeatures(std::vector<Feature> features);

  // ---- region of a closed feature ----
  // Selects the triangles on `inside`'s side of the closed feature nearest to it that encloses
  // it; false (lastError) when none does.
  bool selectRegion(VertexId inside);
  const std::vector<int>& selectedRegion() const { return region_; }
  // What exportRegion writes: the region cut along the refined curve, or the edge-loop one.
  const core::FeatureRegion& selectedRegionCut() const { return regionCut_; }
  std::optional<int> regionFeature() const { return regionFeature_; }
  void clearRegion();

  // ---- undo ----
  bool canUndo() const { return features_.canUndo(); }
  bool canRedo() const { return features_.canRedo(); }
  bool undo();
  bool redo();

  // ---- files ----
  // VTP with every feature (raw path and, with smoothing on, the smoothed curve). Throws.
  void exportVtp(const std::string& path) const;
  // The selected region as its own VTP. Throws.
  void exportRegion(const std::string& path) const;

  const std::string& lastError() const { return error_; }

  // Observers, called on every change (on the thread that made it).
  using Listener = std::function<void(Change)>;
  int addListener(Listener listener);
  void removeListener(int id);

  // A counter bumped by every feature edit (autosave and caches compare it).
  uint64_t revision() const { return features_.revision(); }

 private:
  // Notifies Features when the list changed since `before`, and reports the seeding's error
  // otherwise; returns `ok`.
  bool finishEdit(uint64_t before, bool ok);
  bool fail(const std::string& message);
  void notify(Change change);

  MeshSession session_;
  FeatureList features_;
  SeedingController seeding_{session_, features_};

  std::vector<int> region_;        // mesh triangles (the highlight)
  core::FeatureRegion regionCut_;  // what the export writes
  std::optional<int> regionFeature_;
  std::string error_;

  // Drops every cached curve and the tracer (fields, mesh or curve tools changed).
  void forgetCurves();
  struct CurveCache {
    core::FeaturePath feature;  // what the curve was computed for
    std::optional<core::TracedFeature> curve;
    bool valid = false;
  };
  mutable std::vector<CurveCache> curveCache_;
  mutable std::unique_ptr<core::FeatureTracer> tracer_;

  std::vector<std::pair<int, Listener>> listeners_;
  int nextListener_ = 1;
};

}  // namespace meshwire::ui
