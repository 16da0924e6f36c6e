// SeedingController: the GUI's gestures mapped onto core's feature editor, one call each.
#include "ui/document/seeding_controller.h"

#include "core/feature/feature_tracer.h"
#include "core/refine/cost_density.h"
#include "core/refine/surface_snap.h"

namespace meshwire::ui {

SeedingController::SeedingController(const MeshSession& session, FeatureList& features)
    : session_(session), features_(features) {}

SeedingController::~SeedingController() = default;

bool SeedingController::fail(const std::string& message) {
  error_ = message;
  return false;
}

void SeedingController::meshChanged() {
  editor_.reset();
  loaded_ = -1;
  hover_ = {};
  drag_.reset();
  repeats_.clear();
}

void SeedingController::fieldsChanged() {
  // Committed features keep their routes until asked (Re-route); the live tree is re-costed.
  if (editor_ && session_.fieldsReady()) editor_->rebindWeights(session_.fields().weight);
}

void SeedingController::setToolSettings(const ToolSettings& settings) {
  const bool windowChanged =
      settings.window != tools_.window || settings.windowEdges != tools_.windowEdges;
  tools_ = settings;
  if (editor_ && windowChanged) editor_->setWindow(tools_.window, tools_.windowEdges);
}

core::LivePathOptions SeedingController::livePathOptions() const {
  core::LivePathOptions options;
  options.method = tools_.method;
  options.window = tools_.window;
  options.windowEdges = tools_.windowEdges;
  return options;
}

double SeedingController::windowRadius() const {
  return session_.hasMesh() ? livePathOptions().windowRadius(session_.mesh()) : 0.0;
}

core::SnapResult SeedingController::snap(VertexId picked) const {
  if (!session_.fieldsReady() || !tools_.snap || picked < 0 ||
      picked >= session_.mesh().vertexCount()) {
    core::SnapResult none;
    none.start = none.end = picked;
    none.trajectory = {picked};
    return none;
  }
  // keepFeatureSign: every later seed of a feature snaps with its first seed's kind, as
  // FeatureTracer does for trace --snap --snap-keep-sign (the first seed is stored snapped).
  int sign = 0;
  if (tools_.snapOptions.keepFeatureSign && tools_.method != core::WrapMethod::Livelane) {
    const std::optional<int> active = features_.active();
    if (active && features_.valid(*active) && !features_.at(*active).seeds.empty())
      sign = core::curvatureSign(session_.mesh(), features_.at(*active).seeds.front().vertex);
  }
  return core::snapVertex(session_.mesh(), session_.fields(), picked, tools_.snapOptions, sign);
}

core::LivePath* SeedingController::editorFor(int index) {
  if (!session_.fieldsReady()) return nullptr;
  if (!editor_)
    editor_ = std::make_unique<core::LivePath>(session_.mesh(), session_.fields().weight,
                                               livePathOptions());
  if (index < 0) return editor_.get();
  if (loaded_ != index || loadedRevision_ != features_.revision()) {
    editor_->load(features_.at(index).core());
    loaded_ = index;
    loadedRevision_ = features_.revision();
  }
  return editor_.get();
}

void SeedingController::store(int index, bool quietly, bool retrace,
                              const core::FeaturePath* before) {
  // While a feature is drawn its committed segments are the first pass (livelane's automatic
  // seeds are still being placed from the live path); finishing it re-traces every run, as
  // `trace` does on the whole feature, so the GUI's feature equals the CLI's.
  const core::FeaturePath& edited = editor_->feature();
  if (retrace && edited.finished && tools_.retrace != core::RetraceMode::Off) {
    const core::FeaturePath& done = before ? *before : features_.at(index).core();
    core::RetraceOptions options;
    options.mode = tools_.retrace;
    const std::vector<std::vector<VertexId>> none;
    core::FeaturePath retraced = core::retraceFeature(session_.mesh(), edited, options,
                                                      done.finished ? done.segments : none);
    if (!(retraced == edited)) editor_->load(std::move(retraced));
  }
  if (quietly)
    features_.replacePathQuietly(index, editor_->feature());
  else
    features_.replacePath(index, editor_->feature());
  loaded_ = index;
  loadedRevision_ = features_.revision();
  repeats_ = editor_->feature().repeatedVertices();
}

const Hover& SeedingController::hover(VertexId picked, bool* featuresChanged) {
  return hoverWith(picked, std::nullopt, featuresChanged);
}

const Hover& SeedingController::hover(const core::SurfacePoint& picked, bool* featuresChanged) {
  if (!session_.hasMesh() || picked.triangle < 0 ||
      picked.triangle >= session_.mesh().triangleCount())
    return hoverWith(-1, std::nullopt, featuresChanged);
  return hoverWith(picked.nearestCorner(session_.mesh()), picked, featuresChanged);
}

const Hover& SeedingController::hoverWith(VertexId picked, std::optional<core::SurfacePoint> point,
                                          bool* featuresChanged) {
  if (featuresChanged) *featuresChanged = false;
  hover_ = {};
  hover_.picked = picked;
  hover_.cursor = picked;
  if (!session_.hasMesh() || picked < 0 || picked >= session_.mesh().vertexCount()) {
    hover_.cursor = -1;
    return hover_;
  }
  if (point && core::seedPointFits(session_.mesh(), picked, *point)) hover_.pickedPoint = point;
  const core::SnapResult snapped = snap(picked);
  hover_.cursor = snapped.end;
  hover_.trajectory = snapped.trajectory;
  if (hover_.pickedPoint &&
      core::snapsSeedPoints(tools_.snap && session_.fieldsReady(), tools_.method, tools_.refine)) {
    // The seed goes on the feature beside the snapped vertex, where the refined curve starts
    // (the same rule and point as trace --seed-points --snap).
    const auto density =
        core::makeCostDensity(session_.mesh(), session_.fields(), session_.fieldOptions().cost);
    hover_.cursorPoint = core::snapToDensityMinimum(session_.mesh(), *density, hover_.cursor);
  } else if (hover_.cursor == picked) {
    hover_.cursorPoint = hover_.pickedPoint;
  }
  const std::optional<int> active = features_.active();
  if (!active) return hover_;
  core::LivePath* editor = editorFor(*active);
  if (editor == nullptr || !editor->active()) return hover_;
  const uint64_t commits = editor->commitCount();
  const size_t seeds = editor->seeds().size();
  auto path = editor->hover(hover_.cursor);
  // Livelane commits automatic seeds while the cursor runs ahead: they join the feature.
  if (editor->commitCount() != commits) {
    store(*active);
    hover_.autoSeedsAdded =
        std::max(0, static_cast<int>(editor->seeds().size()) - static_cast<int>(seeds));
    if (featuresChanged) *featuresChanged = true;
  }
  if (path) hover_.livePath = *path;
  return hover_;
}

bool SeedingController::placeSeed() {
  if (!session_.hasMesh()) return fail("no mesh loaded");
  if (!session_.fieldsReady()) return fail("the fields are still being computed");
  const VertexId cursor = hover_.cursor;
  if (cursor < 0) return fail("no vertex under the cursor");
  const std::optional<int> active = features_.active();
  if (!active) {
    Feature feature;
    feature.name = features_.nextName();
    feature.color = featurePaletteColor(features_.size());
    feature.method = tools_.method;
    feature.seeds.push_back(core::Seed{cursor, core::SeedKind::User, hover_.cursorPoint});
    const int index = features_.add(std::move(feature), true);
    editorFor(index);
    return true;
  }
  core::LivePath* editor = editorFor(*active);
  if (editor == nullptr || !editor->active()) return fail("the active feature cannot be extended");
  if (editor->livePath().empty() || editor->livePath().back() != cursor) {
    rehover();
    editor = editorFor(*active);
  }
  if (!editor->commit(hover_.cursorPoint)) return fail(editor->reasonText());
  store(*active);
  hover_.livePath.clear();
  return true;
}

bool SeedingController::undoLastSeed() {
  const std::optional<int> active = features_.active();
  if (!active) return fail("no feature in progress");
  hover_.livePath.clear();
  if (features_.at(*active).seeds.size() <= 1) {
    features_.erase(*active);
    loaded_ = -1;
    return true;
  }
  core::LivePath* editor = editorFor(*active);
  if (editor == nullptr) return fail("the fields are still being computed");
  if (!editor->undoLastSeed()) return fail(editor->reasonText());
  store(*active);
  return true;
}

bool SeedingController::finishFeature() {
  const std::optional<int> active = features_.active();
  if (!active) return fail("no feature in progress");
  const int index = *active;
  core::LivePath* editor = editorFor(index);
  if (editor == nullptr) return fail("the fields are still being computed");
  // Enter ends the feature at the cursor: the live path to it is committed first.
  if (hover_.livePath.size() >= 2 &&
      (editor->livePath().empty() || editor->livePath().back() != hover_.cursor)) {
    rehover();
    editor = editorFor(index);
  }
  // The end's exact point only when the cursor is the end (a live path to it, or on it).
  const bool atCursor = !editor->livePath().empty() && editor->livePath().back() == hover_.cursor;
  editor->finish(atCursor ? hover_.cursorPoint : std::nullopt);
  hover_.livePath.clear();
  if (editor->seeds().size() < 2) {
    features_.erase(index);
    loaded_ = -1;
    return fail("a feature needs at least two seeds");
  }
  store(index);
  features_.setActive(std::nullopt);
  return true;
}

bool SeedingController::closeFeature() {
  const std::optional<int> active = features_.active();
  if (!active) return fail("no feature in progress to close");
  const int index = *active;
  core::LivePath* editor = editorFor(index);
  if (editor == nullptr) return fail("the fields are still being computed");
  // C at the cursor commits the live path to it first, unless it is the first seed.
  if (hover_.livePath.size() >= 2 && hover_.cursor != editor->seeds().front().vertex) {
    if (editor->livePath().empty() || editor->livePath().back() != hover_.cursor) {
      rehover();
      editor = editorFor(index);
    }
    if (editor->commit(hover_.cursorPoint)) store(index);
  }
  hover_.livePath.clear();
  if (editor->seeds().size() < 2) return fail("closing a loop needs at least two seeds");
  if (!editor->closeLoop()) return fail("no path back to the first seed");
  store(index);
  features_.setActive(std::nullopt);
  return true;
}

bool SeedingController::cancelFeature() {
  const std::optional<int> active = features_.active();
  if (!active) return false;
  features_.erase(*active);
  loaded_ = -1;
  hover_.livePath.clear();
  return true;
}

bool SeedingController::moveSeed(int feature, int seed, VertexId vertex,
                                 std::optional<core::SurfacePoint> point) {
  if (!features_.valid(feature)) return fail("no such feature");
  const Feature& f = features_.at(feature);
  if (seed < 0 || seed >= static_cast<int>(f.seeds.size())) return fail("no such seed");
  if (!session_.hasMesh() || vertex < 0 || vertex >= session_.mesh().vertexCount())
    return fail("vertex out of range");
  const core::Seed& old = f.seeds[static_cast<size_t>(seed)];
  if (old == core::Seed{vertex, old.kind, point}) return true;  // not moved
  if (point && !core::seedPointFits(session_.mesh(), vertex, *point))
    return fail("the seed point is not on a triangle of the seed vertex");
  core::LivePath* editor = editorFor(feature);
  if (editor == nullptr) return fail("the fields are still being computed");
  if (!editor->moveSeed(seed, vertex, point)) return fail("no path to the moved seed");
  store(feature);
  return true;
}

std::optional<int> SeedingController::insertSeed(int feature, VertexId onPath,
                                                 std::optional<core::SurfacePoint> point) {
  if (!features_.valid(feature)) {
    fail("no such feature");
    return std::nullopt;
  }
  core::LivePath* editor = editorFor(feature);
  if (editor == nullptr) {
    fail("the fields are still being computed");
    return std::nullopt;
  }
  const auto at = editor->insertSeed(onPath, point);
  if (!at) {
    fail(editor->reasonText());
    return std::nullopt;
  }
  store(feature);
  return at;
}

bool SeedingController::deleteSeed(int feature, int seed) {
  if (!features_.valid(feature)) return fail("no such feature");
  const int n = static_cast<int>(features_.at(feature).seeds.size());
  if (seed < 0 || seed >= n) return fail("no such seed");
  if (n <= 2) {
    features_.erase(feature);
    loaded_ = -1;
    return true;
  }
  core::LivePath* editor = editorFor(feature);
  if (editor == nullptr) return fail("the fields are still being computed");
  if (!editor->deleteSeed(seed)) return fail("no path between the neighbouring seeds");
  store(feature);
  return true;
}

bool SeedingController::rerouteFeature(int feature) {
  if (!features_.valid(feature)) return fail("no such feature");
  if (!session_.fieldsReady()) return fail("the fields are not ready");
  if (features_.active() == feature) return fail("finish the feature in progress first");
  core::LivePath* editor = editorFor(feature);
  if (!editor->reroute())
    return fail("no path between two seeds of '" + features_.at(feature).name + "'");
  if (editor->feature() == features_.at(feature).core()) return true;  // nothing moved
  store(feature);
  return true;
}

bool SeedingController::rerouteAll() {
  if (!session_.fieldsReady()) return fail("the fields are not ready");
  std::string failed;
  bool checkpointed = false;
  for (int f = 0; f < features_.size(); ++f) {
    if (features_.active() == f) continue;
    core::LivePath* editor = editorFor(f);
    if (!editor->reroute()) {
      failed += (failed.empty() ? "'" : ", '") + features_.at(f).name + "'";
      continue;
    }
    if (editor->feature() == features_.at(f).core()) continue;
    if (!checkpointed) features_.checkpoint();  // one undo step for the whole list
    checkpointed = true;
    store(f, true);
  }
  if (!failed.empty()) return fail("no path between the seeds of " + failed);
  return true;
}

bool SeedingController::beginDrag(int feature, int seed) {
  if (!features_.valid(feature)) return fail("no such feature");
  if (seed < 0 || seed >= static_cast<int>(features_.at(feature).seeds.size()))
    return fail("no such seed");
  if (!session_.fieldsReady()) return fail("the fields are still being computed");
  features_.checkpoint();
  drag_ = std::pair{feature, seed};
  dragStart_ = features_.at(feature).core();
  return true;
}

bool SeedingController::dragTo(VertexId vertex, std::optional<core::SurfacePoint> point) {
  if (!drag_) return fail("no seed is being dragged");
  const auto [feature, seed] = *drag_;
  if (!session_.hasMesh() || vertex < 0 || vertex >= session_.mesh().vertexCount())
    return fail("vertex out of range");
  if (point && !core::seedPointFits(session_.mesh(), vertex, *point)) point.reset();
  const core::Seed& old = features_.at(feature).seeds[static_cast<size_t>(seed)];
  if (old == core::Seed{vertex, old.kind, point}) return true;
  core::LivePath* editor = editorFor(feature);
  if (!editor->dragSeed(seed, vertex, point)) return fail("no path to the moved seed");
  store(feature, true, false);
  return true;
}

void SeedingController::endDrag(bool cancel) {
  if (!drag_) return;
  const auto [feature, seed] = *drag_;
  drag_.reset();
  if (cancel) {
    features_.undo();
    return;
  }
  // The release routes exactly as a move would (dragSeed's routes from the fixed ends may
  // differ where shortest paths tie), so a dragged feature equals one placed there.
  if (!features_.valid(feature)) return;
  core::LivePath* editor = editorFor(feature);
  if (editor == nullptr || seed >= static_cast<int>(editor->seeds().size())) return;
  const core::FeaturePath dragged = editor->feature();
  const core::Seed& at = dragged.seeds[static_cast<size_t>(seed)];
  // Stored even when the routes equal the drag's: the moves were stored without re-tracing.
  if (editor->moveSeed(seed, at.vertex, at.point)) store(feature, true, true, &dragStart_);
}

const core::ShortestPathTree* SeedingController::fullTree(VertexId root) {
  core::LivePath* editor = editorFor(-1);
  if (editor == nullptr || !session_.hasMesh() || root < 0 || root >= session_.mesh().vertexCount())
    return nullptr;
  return &editor->fullTree(root);
}

}  // namespace meshwire::ui
