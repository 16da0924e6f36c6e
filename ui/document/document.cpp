#include "ui/document/document.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "core/feature/feature_tracer.h"
#include "core/mesh/errors.h"
#include "core/region/region_cut.h"
#include "core/smooth/closest_point.h"
#include "vtkfilters/feature_export.h"
#include "vtkfilters/region_export.h"
#include "vtkfilters/traced_feature_export.h"

namespace meshwire::ui {

namespace {

constexpr size_t kUndoLimit = 200;

std::string fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  uint64_t h = 1469598103934665603ULL;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<uint8_t>(buffer[static_cast<size_t>(i)]);
      h *= 1099511628211ULL;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace

std::array<uint8_t, 3> featurePaletteColor(int index) {
  // Colours absent from the blue-to-red curvature map, so lines stand out on it.
  static const std::array<std::array<uint8_t, 3>, 8> palette{{{255, 0, 255},
                                                              {255, 255, 255},
                                                              {255, 140, 0},
                                                              {150, 60, 255},
                                                              {255, 110, 199},
                                                              {20, 20, 20},
                                                              {0, 255, 200},
                                                              {255, 230, 0}}};
  return palette[static_cast<size_t>(index) % palette.size()];
}

std::vector<VertexId> Feature::path() const {
  std::vector<VertexId> out;
  if (seeds.empty()) return out;
  out.push_back(seeds.front().vertex);
  for (const auto& segment : segments)
    for (VertexId v : segment)
      if (out.back() != v) out.push_back(v);
  return out;
}

bool Feature::operator==(const Feature& o) const {
  auto sameSeeds = [](const std::vector<core::Seed>& a, const std::vector<core::Seed>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const core::Seed& x, const core::Seed& y) {
                        return x.vertex == y.vertex && x.kind == y.kind;
                      });
  };
  return name == o.name && color == o.color && method == o.method && sameSeeds(seeds, o.seeds) &&
         segments == o.segments && closed == o.closed && finished == o.finished &&
         visible == o.visible;
}

std::vector<int> Feature::seedPositions() const {
  std::vector<int> positions;
  if (seeds.empty()) return positions;
  positions.push_back(0);
  int at = 0;
  for (const auto& segment : segments) {
    if (segment.size() < 2) continue;
    at += static_cast<int>(segment.size()) - 1;
    positions.push_back(at);
  }
  if (closed && positions.size() > 1) positions.pop_back();
  return positions;
}

Document::Document() = default;
Document::~Document() = default;

void Document::setMesh(core::LoadedMesh mesh) {
  engine_.reset();
  meshFields_.reset();
  surface_.reset();
  fieldSet_ = nullptr;
  fieldsReady_ = false;
  meshHash_ = fileHash(mesh.path);
  mesh_ = std::make_unique<core::LoadedMesh>(std::move(mesh));
  meshFields_ = std::make_unique<core::MeshFields>(mesh_->mesh, fieldOptions_);
  features_.clear();
  active_.reset();
  undo_.clear();
  redo_.clear();
  region_.clear();
  regionFeature_.reset();
  smoothCache_.clear();
  hover_ = {};
  ++revision_;
  notify(Change::Mesh);
}

void Document::setFieldOptions(const core::FieldOptions& options) {
  fieldOptions_ = options;
  if (meshFields_) {
    meshFields_->setOptions(options);
    fieldsReady_ = false;
    engine_.reset();
  }
  notify(Change::Settings);
}

void Document::updateFields(const core::ProgressCallback& progress) {
  if (!meshFields_) return;
  fieldsReady_ = false;
  engine_.reset();
  fieldSet_ = &meshFields_->update(progress);
}

void Document::fieldsUpdated() {
  if (!meshFields_ || fieldSet_ == nullptr) return;
  fieldsReady_ = true;
  engine_.reset();
  smoothCache_.clear();
  notify(Change::Fields);
}

void Document::setToolSettings(const ToolSettings& settings) {
  const bool engineStale =
      settings.window != tools_.window || settings.windowEdges != tools_.windowEdges;
  const bool smoothStale =
      settings.smoothing != tools_.smoothing || settings.sampleSpacing != tools_.sampleSpacing;
  tools_ = settings;
  if (engineStale) engine_.reset();
  if (smoothStale) smoothCache_.clear();
  notify(Change::Settings);
}

core::LivePathOptions Document::livePathOptions() const {
  core::LivePathOptions options;
  options.method = tools_.method;
  options.window = tools_.window;
  options.windowEdges = tools_.windowEdges;
  return options;
}

double Document::windowRadius() const {
  return mesh_ ? livePathOptions().windowRadius(mesh_->mesh) : 0.0;
}

core::SnapResult Document::snap(VertexId picked) const {
  if (!fieldsReady_ || !tools_.snap || picked < 0 || picked >= mesh().vertexCount()) {
    core::SnapResult none;
    none.start = none.end = picked;
    none.trajectory = {picked};
    return none;
  }
  core::SnapOptions options = tools_.snapOptions;
  options.wd = fieldOptions_.cost.wd;
  return core::snapVertex(mesh(), *fieldSet_, picked, options);
}

core::LivePath* Document::engine() {
  if (!active_ || !fieldsReady_) return nullptr;
  Feature& feature = features_[static_cast<size_t>(*active_)];
  if (feature.finished || feature.seeds.empty()) return nullptr;
  const VertexId root = feature.seeds.back().vertex;
  if (engine_ && engineRoot_ == root && engine_->method() == feature.method) return engine_.get();
  core::LivePathOptions options = livePathOptions();
  options.method = feature.method;
  engine_ = std::make_unique<core::LivePath>(mesh(), fieldSet_->weight, options);
  engine_->start(root);
  engineRoot_ = root;
  absorbed_ = 1;
  return engine_.get();
}

void Document::resetEngine() { engine_.reset(); }

const Document::Hover& Document::hover(VertexId picked) {
  hover_ = {};
  hover_.picked = picked;
  hover_.cursor = picked;
  if (!mesh_ || picked < 0 || picked >= mesh().vertexCount()) {
    hover_.cursor = -1;
    notify(Change::Live);
    return hover_;
  }
  const core::SnapResult snapped = snap(picked);
  hover_.cursor = snapped.end;
  hover_.trajectory = snapped.trajectory;
  if (core::LivePath* live = engine()) {
    auto path = live->hover(hover_.cursor);
    // Livelane commits automatic seeds while the cursor runs ahead: they join the feature.
    if (live->seeds().size() > absorbed_) {
      pushUndo();
      hover_.autoSeedsAdded = absorb(*live);
      featuresChanged();
    }
    if (path) hover_.livePath = *path;
  }
  notify(Change::Live);
  return hover_;
}

void Document::clearHover() {
  hover_ = {};
  notify(Change::Live);
}

bool Document::fail(const std::string& message) {
  error_ = message;
  return false;
}

std::string Document::nextFeatureName() const {
  int n = static_cast<int>(features_.size()) + 1;
  for (;; ++n) {
    const std::string name = "feature " + std::to_string(n);
    if (std::none_of(features_.begin(), features_.end(),
                     [&](const Feature& f) { return f.name == name; }))
      return name;
  }
}

bool Document::placeSeed() {
  if (!mesh_) return fail("no mesh loaded");
  if (!fieldsReady_) return fail("the fields are still being computed");
  const VertexId cursor = hover_.cursor;
  if (cursor < 0) return fail("no vertex under the cursor");
  if (!active_) {
    pushUndo();
    Feature feature;
    feature.name = nextFeatureName();
    feature.color = featurePaletteColor(static_cast<int>(features_.size()));
    feature.method = tools_.method;
    feature.seeds.push_back(core::Seed{cursor, core::SeedKind::User});
    features_.push_back(std::move(feature));
    active_ = static_cast<int>(features_.size()) - 1;
    engine_.reset();
    featuresChanged();
    return true;
  }
  core::LivePath* live = engine();
  if (live == nullptr) return fail("the active feature cannot be extended");
  if (live->livePath().empty() || live->livePath().back() != cursor) {
    hover(hover_.picked);
    live = engine();
    if (live == nullptr) return fail("the active feature cannot be extended");
  }
  if (!live->commit()) return fail(live->reasonText());
  pushUndo();
  absorb(*live);
  hover_.livePath.clear();
  featuresChanged();
  return true;
}

int Document::absorb(const core::LivePath& live) {
  Feature& feature = features_[static_cast<size_t>(*active_)];
  int added = 0;
  for (size_t i = absorbed_; i < live.seeds().size(); ++i, ++added) {
    feature.seeds.push_back(live.seeds()[i]);
    feature.segments.push_back(live.segments()[i - 1]);
  }
  absorbed_ = live.seeds().size();
  engineRoot_ = feature.seeds.back().vertex;
  return added;
}

bool Document::undoLastSeed() {
  if (!active_) return fail("no feature in progress");
  pushUndo();
  Feature& feature = features_[static_cast<size_t>(*active_)];
  if (feature.seeds.size() <= 1) {
    features_.erase(features_.begin() + *active_);
    active_.reset();
  } else {
    feature.seeds.pop_back();
    feature.segments.pop_back();
  }
  engine_.reset();
  hover_.livePath.clear();
  featuresChanged();
  return true;
}

bool Document::finishFeature() {
  if (!active_) return fail("no feature in progress");
  // Commit the live path first (Enter ends the feature at the cursor).
  if (hover_.livePath.size() >= 2) placeSeed();
  pushUndo();
  Feature& feature = features_[static_cast<size_t>(*active_)];
  const bool tooShort = feature.seeds.size() < 2;
  if (tooShort) {
    features_.erase(features_.begin() + *active_);
  } else {
    feature.finished = true;
    feature.seeds.back().kind = core::SeedKind::User;
  }
  active_.reset();
  engine_.reset();
  hover_.livePath.clear();
  featuresChanged();
  return tooShort ? fail("a feature needs at least two seeds") : true;
}

std::optional<std::vector<VertexId>> Document::route(VertexId a, VertexId b,
                                                     core::WrapMethod method) {
  if (!fieldsReady_) return std::nullopt;
  if (a == b) return std::vector<VertexId>{a};
  if (mesh().componentOf(a) != mesh().componentOf(b)) return std::nullopt;
  core::LivePathOptions options = livePathOptions();
  if (method == core::WrapMethod::Livelane) {
    options.method = core::WrapMethod::Livelane;
    core::LivePath lane(mesh(), fieldSet_->weight, options);
    lane.start(a);
    auto path = lane.hover(b);
    // Reached inside a's window without automatic seeds: the windowed route.
    if (path && lane.seeds().size() == 1) return path;
  }
  options.method = core::WrapMethod::Livewire;
  core::LivePath wire(mesh(), fieldSet_->weight, options);
  wire.start(a);
  return wire.hover(b);
}

bool Document::closeFeature() {
  std::optional<int> target = active_;
  if (!target) return fail("no feature in progress to close");
  if (hover_.livePath.size() >= 2 &&
      hover_.cursor != features_[static_cast<size_t>(*target)].seeds.front().vertex)
    placeSeed();
  Feature feature = features_[static_cast<size_t>(*target)];
  if (feature.seeds.size() < 2) return fail("closing a loop needs at least two seeds");
  auto path = route(feature.seeds.back().vertex, feature.seeds.front().vertex, feature.method);
  if (!path) return fail("no path back to the first seed");
  pushUndo();
  feature.segments.push_back(std::move(*path));
  feature.closed = true;
  feature.finished = true;
  features_[static_cast<size_t>(*target)] = std::move(feature);
  active_.reset();
  engine_.reset();
  hover_.livePath.clear();
  featuresChanged();
  return true;
}

void Document::cancelFeature() {
  if (!active_) return;
  pushUndo();
  features_.erase(features_.begin() + *active_);
  active_.reset();
  engine_.reset();
  hover_.livePath.clear();
  featuresChanged();
}

bool Document::moveSeed(int featureIndex, int seedIndex, VertexId vertex) {
  if (featureIndex < 0 || featureIndex >= static_cast<int>(features_.size()))
    return fail("no such feature");
  Feature feature = features_[static_cast<size_t>(featureIndex)];
  const int n = static_cast<int>(feature.seeds.size());
  if (seedIndex < 0 || seedIndex >= n) return fail("no such seed");
  if (vertex < 0 || vertex >= mesh().vertexCount()) return fail("vertex out of range");
  if (feature.seeds[static_cast<size_t>(seedIndex)].vertex == vertex) return true;
  feature.seeds[static_cast<size_t>(seedIndex)] = core::Seed{vertex, core::SeedKind::User};
  const bool routed =
      routeSegments(feature, [&](int i) { return i == seedIndex || (i + 1) % n == seedIndex; });
  if (!routed) return fail("no path to the moved seed");
  pushUndo();
  features_[static_cast<size_t>(featureIndex)] = std::move(feature);
  engine_.reset();
  featuresChanged();
  return true;
}

bool Document::routeSegments(Feature& feature, const std::function<bool(int)>& which) {
  const int n = static_cast<int>(feature.seeds.size());
  for (int i = 0; i < static_cast<int>(feature.segments.size()); ++i) {
    if (!which(i)) continue;
    auto path = route(feature.seeds[static_cast<size_t>(i)].vertex,
                      feature.seeds[static_cast<size_t>((i + 1) % n)].vertex, feature.method);
    if (!path) return false;
    feature.segments[static_cast<size_t>(i)] = std::move(*path);
  }
  return true;
}

bool Document::rerouteFeature(int featureIndex) {
  if (featureIndex < 0 || featureIndex >= static_cast<int>(features_.size()))
    return fail("no such feature");
  if (!fieldsReady_) return fail("the fields are not ready");
  if (active_ == featureIndex) return fail("finish the feature in progress first");
  Feature feature = features_[static_cast<size_t>(featureIndex)];
  if (!routeSegments(feature, [](int) { return true; }))
    return fail("no path between two seeds of '" + feature.name + "'");
  if (feature == features_[static_cast<size_t>(featureIndex)]) return true;  // nothing moved
  pushUndo();
  features_[static_cast<size_t>(featureIndex)] = std::move(feature);
  featuresChanged();
  return true;
}

std::optional<int> Document::insertSeed(int featureIndex, VertexId onPath) {
  if (featureIndex < 0 || featureIndex >= static_cast<int>(features_.size())) {
    fail("no such feature");
    return std::nullopt;
  }
  Feature feature = features_[static_cast<size_t>(featureIndex)];
  const int n = static_cast<int>(feature.seeds.size());
  for (const core::Seed& s : feature.seeds)
    if (s.vertex == onPath) {
      fail("the vertex already is a seed");
      return std::nullopt;
    }
  for (int i = 0; i < static_cast<int>(feature.segments.size()); ++i) {
    const auto& seg = feature.segments[static_cast<size_t>(i)];
    for (size_t k = 1; k + 1 < seg.size(); ++k) {
      if (seg[k] != onPath) continue;
      std::vector<VertexId> head(seg.begin(), seg.begin() + static_cast<long>(k) + 1);
      std::vector<VertexId> tail(seg.begin() + static_cast<long>(k), seg.end());
      feature.segments[static_cast<size_t>(i)] = std::move(head);
      feature.segments.insert(feature.segments.begin() + i + 1, std::move(tail));
      const int at = std::min(i + 1, n);
      feature.seeds.insert(feature.seeds.begin() + at, core::Seed{onPath, core::SeedKind::User});
      pushUndo();
      features_[static_cast<size_t>(featureIndex)] = std::move(feature);
      engine_.reset();
      featuresChanged();
      return at;
    }
  }
  fail("the vertex is not inside a committed segment");
  return std::nullopt;
}

bool Document::deleteSeed(int featureIndex, int seedIndex) {
  if (featureIndex < 0 || featureIndex >= static_cast<int>(features_.size()))
    return fail("no such feature");
  Feature feature = features_[static_cast<size_t>(featureIndex)];
  const int n = static_cast<int>(feature.seeds.size());
  if (seedIndex < 0 || seedIndex >= n) return fail("no such seed");
  if (n <= 2) return deleteFeature(featureIndex);
  if (!feature.closed && (seedIndex == 0 || seedIndex == n - 1)) {
    feature.segments.erase(seedIndex == 0 ? feature.segments.begin() : feature.segments.end() - 1);
  } else {
    const int prev = (seedIndex - 1 + n) % n, next = (seedIndex + 1) % n;
    auto path = route(feature.seeds[static_cast<size_t>(prev)].vertex,
                      feature.seeds[static_cast<size_t>(next)].vertex, feature.method);
    if (!path) return fail("no path between the neighbouring seeds");
    if (seedIndex == 0) {
      feature.segments.erase(feature.segments.begin());
      feature.segments.back() = std::move(*path);
    } else {
      feature.segments.erase(feature.segments.begin() + seedIndex);
      feature.segments[static_cast<size_t>(seedIndex - 1)] = std::move(*path);
    }
  }
  feature.seeds.erase(feature.seeds.begin() + seedIndex);
  pushUndo();
  features_[static_cast<size_t>(featureIndex)] = std::move(feature);
  engine_.reset();
  featuresChanged();
  return true;
}

bool Document::deleteFeature(int index) {
  if (index < 0 || index >= static_cast<int>(features_.size())) return fail("no such feature");
  pushUndo();
  features_.erase(features_.begin() + index);
  if (active_) {
    if (*active_ == index)
      active_.reset();
    else if (*active_ > index)
      --*active_;
  }
  engine_.reset();
  clearRegion();
  featuresChanged();
  return true;
}

bool Document::renameFeature(int index, const std::string& name) {
  if (index < 0 || index >= static_cast<int>(features_.size())) return fail("no such feature");
  if (features_[static_cast<size_t>(index)].name == name) return true;
  pushUndo();
  features_[static_cast<size_t>(index)].name = name;
  featuresChanged();
  return true;
}

bool Document::setFeatureColor(int index, std::array<uint8_t, 3> color) {
  if (index < 0 || index >= static_cast<int>(features_.size())) return fail("no such feature");
  pushUndo();
  features_[static_cast<size_t>(index)].color = color;
  featuresChanged();
  return true;
}

bool Document::setFeatureVisible(int index, bool visible) {
  if (index < 0 || index >= static_cast<int>(features_.size())) return fail("no such feature");
  if (features_[static_cast<size_t>(index)].visible == visible) return true;
  pushUndo();
  features_[static_cast<size_t>(index)].visible = visible;
  featuresChanged();
  return true;
}

double Document::featureLength(int index) const {
  if (!mesh_ || index < 0 || index >= static_cast<int>(features_.size())) return 0.0;
  const auto path = features_[static_cast<size_t>(index)].path();
  return core::pathLength(mesh(), path);
}

const core::TriangleClosestPoint& Document::surface() const {
  if (!surface_) surface_ = std::make_unique<core::TriangleClosestPoint>(mesh());
  return *surface_;
}

std::optional<core::SmoothedCurve> Document::smoothedCurve(int index) const {
  if (!mesh_ || tools_.smoothing == core::SmoothMode::None || index < 0 ||
      index >= static_cast<int>(features_.size()))
    return std::nullopt;
  const Feature& feature = features_[static_cast<size_t>(index)];
  if (feature.seeds.size() < 2) return std::nullopt;
  smoothCache_.resize(features_.size());
  SmoothCache& cache = smoothCache_[static_cast<size_t>(index)];
  if (cache.valid && cache.revision == revision_ && cache.mode == tools_.smoothing &&
      cache.spacing == tools_.sampleSpacing)
    return cache.curve;
  cache = {};
  cache.revision = revision_;
  cache.mode = tools_.smoothing;
  cache.spacing = tools_.sampleSpacing;
  cache.valid = true;
  try {
    core::SmoothOptions options;
    options.mode = tools_.smoothing;
    options.sampleSpacing = tools_.sampleSpacing;
    cache.curve = core::smoothFeature(mesh(), surface(), feature.path(), feature.seedPositions(),
                                      feature.closed, options);
  } catch (const std::exception&) {
    cache.curve.reset();
  }
  return cache.curve;
}

std::optional<std::pair<int, int>> Document::seedAt(VertexId vertex) const {
  for (int f = 0; f < static_cast<int>(features_.size()); ++f) {
    const Feature& feature = features_[static_cast<size_t>(f)];
    if (!feature.visible) continue;
    for (int s = 0; s < static_cast<int>(feature.seeds.size()); ++s)
      if (feature.seeds[static_cast<size_t>(s)].vertex == vertex) return std::pair{f, s};
  }
  return std::nullopt;
}

std::optional<int> Document::featureOnPath(VertexId vertex) const {
  for (int f = 0; f < static_cast<int>(features_.size()); ++f) {
    const Feature& feature = features_[static_cast<size_t>(f)];
    if (!feature.visible) continue;
    for (const auto& seg : feature.segments)
      if (std::find(seg.begin(), seg.end(), vertex) != seg.end()) return f;
  }
  return std::nullopt;
}

bool Document::selectRegion(VertexId inside) {
  std::optional<int> best;
  std::vector<int> bestTriangles;
  for (int f = 0; f < static_cast<int>(features_.size()); ++f) {
    const Feature& feature = features_[static_cast<size_t>(f)];
    if (!feature.closed || !feature.visible) continue;
    try {
      core::RegionResult r = core::regionInside(mesh(), feature.path(), inside);
      // The loop that encloses the click most tightly.
      if (r.ok() && (!best || r.triangles.size() < bestTriangles.size())) {
        best = f;
        bestTriangles = std::move(r.triangles);
      }
    } catch (const std::exception&) {
    }
  }
  if (!best) return fail("the click is not inside a closed feature");
  region_ = std::move(bestTriangles);
  regionFeature_ = best;
  notify(Change::Selection);
  return true;
}

void Document::clearRegion() {
  if (region_.empty() && !regionFeature_) return;
  region_.clear();
  regionFeature_.reset();
  notify(Change::Selection);
}

void Document::pushUndo() {
  undo_.push_back(Snapshot{features_, active_});
  if (undo_.size() > kUndoLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

bool Document::undo() {
  if (undo_.empty()) return fail("nothing to undo");
  restoreSnapshot(undo_, redo_);
  return true;
}

bool Document::redo() {
  if (redo_.empty()) return fail("nothing to redo");
  restoreSnapshot(redo_, undo_);
  return true;
}

void Document::restoreSnapshot(std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
  to.push_back(Snapshot{features_, active_});
  features_ = std::move(from.back().features);
  active_ = from.back().active;
  from.pop_back();
  engine_.reset();
  hover_.livePath.clear();
  clearRegion();
  featuresChanged();
}

void Document::setFeatures(std::vector<Feature> features) {
  pushUndo();
  features_ = std::move(features);
  active_.reset();
  for (int i = 0; i < static_cast<int>(features_.size()); ++i)
    if (!features_[static_cast<size_t>(i)].finished) active_ = i;
  engine_.reset();
  clearRegion();
  featuresChanged();
}

void Document::exportVtp(const std::string& path) const {
  if (!mesh_ || !fieldsReady_) throw core::InvalidArgument("no mesh with fields to export");
  std::vector<vtk::ExportFeature> exported;
  for (int i = 0; i < static_cast<int>(features_.size()); ++i) {
    const Feature& feature = features_[static_cast<size_t>(i)];
    if (feature.seeds.size() < 2) continue;
    core::TracedFeature traced;
    traced.method = feature.method;
    traced.trace.found = true;
    traced.trace.vertexPath = feature.path();
    traced.trace.segments = feature.segments;
    traced.trace.closed = feature.closed;
    traced.seedPositions = feature.seedPositions();
    for (size_t s = 0; s < traced.seedPositions.size() && s < feature.seeds.size(); ++s)
      traced.seedKinds.push_back(feature.seeds[s].kind == core::SeedKind::Automatic ? 2 : 1);
    traced.smoothed = smoothedCurve(i);
    exported.push_back(vtk::toExportFeature(traced));
  }
  vtk::ExportParameters parameters;
  parameters.fields = fieldOptions_;
  parameters.window = tools_.window;
  parameters.windowEdges = tools_.windowEdges;
  parameters.smooth = core::smoothModeName(tools_.smoothing);
  vtk::writeFeatureExport(path, *mesh_, *fieldSet_, exported, parameters);
}

void Document::exportRegion(const std::string& path) const {
  if (!mesh_ || region_.empty()) throw core::InvalidArgument("no region selected");
  vtk::writeRegion(path, *mesh_, region_);
}

void Document::featuresChanged() {
  ++revision_;
  notify(Change::Features);
}

int Document::addListener(Listener listener) {
  listeners_.emplace_back(nextListener_, std::move(listener));
  return nextListener_++;
}

void Document::removeListener(int id) {
  std::erase_if(listeners_, [id](const auto& entry) { return entry.first == id; });
}

void Document::notify(Change change) {
  const auto listeners = listeners_;
  for (const auto& [id, listener] : listeners) listener(change);
}

}  // namespace meshwire::ui
