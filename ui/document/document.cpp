// Document: the three parts wired together, plus region, export and notifications.
#include "ui/document/document.h"

#include <algorithm>

#include "core/feature/feature_tracer.h"
#include "core/mesh/errors.h"
#include "core/region/feature_region.h"
#include "vtkfilters/feature_export.h"
#include "vtkfilters/region_export.h"
#include "vtkfilters/traced_feature_export.h"

namespace meshwire::ui {

Document::Document() = default;
Document::~Document() = default;

bool Document::fail(const std::string& message) {
  error_ = message;
  return false;
}

bool Document::finishEdit(uint64_t before, bool ok) {
  if (!ok) error_ = seeding_.lastError();
  if (features_.revision() != before) notify(Change::Features);
  return ok;
}

void Document::setMesh(core::LoadedMesh mesh) {
  seeding_.meshChanged();
  session_.setMesh(std::move(mesh));
  features_.reset();
  region_.clear();
  regionCut_ = {};
  regionFeature_.reset();
  forgetCurves();
  notify(Change::Mesh);
}

void Document::setFieldOptions(const core::FieldOptions& options) {
  session_.setFieldOptions(options);
  notify(Change::Settings);
}

void Document::updateFields(const core::ProgressCallback& progress) {
  session_.updateFields(progress);
}

void Document::fieldsUpdated() {
  if (!session_.publishFields()) return;
  seeding_.fieldsChanged();
  forgetCurves();
  notify(Change::Fields);
}

void Document::setToolSettings(const ToolSettings& settings) {
  const ToolSettings& old = seeding_.toolSettings();
  // The tools the curves are post-processed with (snapping moves refined seeds too).
  const bool curvesStale = settings.smoothing != old.smoothing ||
                           settings.sampleSpacing != old.sampleSpacing ||
                           settings.refine != old.refine || settings.snap != old.snap ||
                           !(settings.snapOptions == old.snapOptions);
  seeding_.setToolSettings(settings);
  if (curvesStale) forgetCurves();
  notify(Change::Settings);
}

const Document::Hover& Document::hover(VertexId picked) {
  bool changed = false;
  const Hover& h = seeding_.hover(picked, &changed);
  if (changed) notify(Change::Features);
  notify(Change::Live);
  return h;
}

const Document::Hover& Document::hover(const core::SurfacePoint& picked) {
  bool changed = false;
  const Hover& h = seeding_.hover(picked, &changed);
  if (changed) notify(Change::Features);
  notify(Change::Live);
  return h;
}

void Document::clearHover() {
  seeding_.clearHover();
  notify(Change::Live);
}

bool Document::placeSeed() {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.placeSeed());
}

bool Document::undoLastSeed() {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.undoLastSeed());
}

bool Document::finishFeature() {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.finishFeature());
}

bool Document::closeFeature() {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.closeFeature());
}

void Document::cancelFeature() {
  const uint64_t before = revision();
  finishEdit(before, seeding_.cancelFeature());
}

bool Document::moveSeed(int feature, int seed, VertexId vertex,
                        std::optional<core::SurfacePoint> point) {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.moveSeed(feature, seed, vertex, std::move(point)));
}

std::optional<int> Document::insertSeed(int feature, VertexId onPath,
                                        std::optional<core::SurfacePoint> point) {
  const uint64_t before = revision();
  const auto at = seeding_.insertSeed(feature, onPath, std::move(point));
  finishEdit(before, at.has_value());
  return at;
}

bool Document::deleteSeed(int feature, int seed) {
  const uint64_t before = revision();
  const int count = features_.size();
  const bool ok = seeding_.deleteSeed(feature, seed);
  if (features_.size() != count) clearRegion();  // two seeds: the feature went
  return finishEdit(before, ok);
}

bool Document::rerouteFeature(int feature) {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.rerouteFeature(feature));
}

bool Document::rerouteAll() {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.rerouteAll());
}

bool Document::beginSeedDrag(int feature, int seed) {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.beginDrag(feature, seed));
}

bool Document::dragSeedTo(VertexId vertex, std::optional<core::SurfacePoint> point) {
  const uint64_t before = revision();
  return finishEdit(before, seeding_.dragTo(vertex, std::move(point)));
}

void Document::endSeedDrag(bool cancel) {
  const uint64_t before = revision();
  seeding_.endDrag(cancel);
  finishEdit(before, true);
}

bool Document::deleteFeature(int index) {
  if (!features_.valid(index)) return fail("no such feature");
  features_.erase(index);
  clearRegion();
  notify(Change::Features);
  return true;
}

bool Document::renameFeature(int index, const std::string& name) {
  if (!features_.valid(index)) return fail("no such feature");
  const uint64_t before = revision();
  features_.rename(index, name);
  return finishEdit(before, true);
}

bool Document::setFeatureColor(int index, std::array<uint8_t, 3> color) {
  if (!features_.valid(index)) return fail("no such feature");
  features_.setColor(index, color);
  notify(Change::Features);
  return true;
}

bool Document::setFeatureVisible(int index, bool visible) {
  if (!features_.valid(index)) return fail("no such feature");
  const uint64_t before = revision();
  features_.setVisible(index, visible);
  return finishEdit(before, true);
}

double Document::featureLength(int index) const {
  if (!hasMesh() || !features_.valid(index)) return 0.0;
  return core::pathLength(mesh(), features_.at(index).path());
}

void Document::forgetCurves() {
  curveCache_.clear();
  tracer_.reset();
}

const core::TracedFeature* Document::featureCurve(int index) const {
  if (!hasMesh() || !fieldsReady() || !features_.valid(index)) return nullptr;
  const Feature& feature = features_.at(index);
  if (feature.seeds.size() < 2) return nullptr;
  curveCache_.resize(features_.items().size());
  CurveCache& cache = curveCache_[static_cast<size_t>(index)];
  // Keyed by the feature itself: an edit of one feature keeps every other curve.
  if (cache.valid && cache.feature == feature.core()) return cache.curve ? &*cache.curve : nullptr;
  if (!tracer_) {
    const ToolSettings& tools = seeding_.toolSettings();
    core::FeatureRequest request;
    request.snap = tools.snap;
    request.snapOptions = tools.snapOptions;
    request.smooth.mode = tools.smoothing;
    request.smooth.sampleSpacing = tools.sampleSpacing;
    request.refine.mode = tools.refine;
    request.cost = fieldOptions().cost;
    // The session's closest-point hierarchy, built only if a smoothed curve asks for it.
    tracer_ = std::make_unique<core::FeatureTracer>(
        mesh(), fields(), request,
        [this]() -> const core::TriangleClosestPoint& { return session_.surface(); });
  }
  cache.feature = feature.core();
  cache.valid = true;
  try {
    cache.curve = tracer_->curveOf(feature.core());
  } catch (const std::exception&) {
    cache.curve.reset();  // drawn and exported as its edge path
  }
  return cache.curve ? &*cache.curve : nullptr;
}

std::optional<core::SmoothedCurve> Document::smoothedCurve(int index) const {
  const core::TracedFeature* curve = featureCurve(index);
  return curve ? curve->smoothed : std::nullopt;
}

std::optional<core::MeasuredCurve> Document::measureFeature(int index) const {
  if (!hasMesh() || !fieldsReady() || !features_.valid(index)) return std::nullopt;
  const Feature& feature = features_.at(index);
  if (feature.seeds.size() < 2) return std::nullopt;
  return core::measureVertexPath(mesh(), fields(), feature.path(), feature.closed, index,
                                 loadedMesh().fileIdOfVertex);
}

void Document::exportMeasurementCsv(const std::string& path, std::vector<int> which) const {
  if (which.empty())
    for (int i = 0; i < features_.size(); ++i) which.push_back(i);
  std::vector<core::MeasuredCurve> curves;
  for (int i : which)
    if (auto m = measureFeature(i)) curves.push_back(std::move(*m));
  if (curves.empty()) throw core::InvalidArgument("no feature to measure");
  core::writeMeasurementCsv(path, curves);
}

void Document::setFeatures(std::vector<Feature> features) {
  seeding_.clearHover();
  features_.replaceAll(std::move(features));
  clearRegion();
  notify(Change::Features);
}

bool Document::selectRegion(VertexId inside) {
  std::optional<int> best;
  core::FeatureRegion bestRegion;
  for (int f = 0; f < features_.size(); ++f) {
    const Feature& feature = features_.at(f);
    if (!feature.closed || !feature.visible) continue;
    try {
      // The CLI's --region-out function, along the refined curve when there is one (the
      // region's boundary is then the curve itself), else the edge loop.
      const core::TracedFeature* curve = featureCurve(f);
      const std::vector<core::SurfacePoint>* refined =
          curve && curve->refined ? &curve->refined->points : nullptr;
      core::FeatureRegion r = core::featureRegion(mesh(), feature.path(), refined, inside);
      // The loop that encloses the click most tightly.
      if (r.ok() && (!best || r.triangleCount() < bestRegion.triangleCount())) {
        best = f;
        bestRegion = std::move(r);
      }
    } catch (const std::exception&) {
    }
  }
  if (!best) return fail("the click is not inside a closed feature");
  // The highlight shows mesh triangles: those the region's triangles lie in.
  std::vector<int> triangles = bestRegion.triangles;
  if (bestRegion.cut) {
    triangles = bestRegion.cut->sourceTriangle;
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  }
  region_ = std::move(triangles);
  regionCut_ = std::move(bestRegion);
  regionFeature_ = best;
  notify(Change::Selection);
  return true;
}

void Document::clearRegion() {
  if (region_.empty() && !regionFeature_) return;
  region_.clear();
  regionCut_ = {};
  regionFeature_.reset();
  notify(Change::Selection);
}

bool Document::undo() {
  if (!features_.undo()) return fail("nothing to undo");
  seeding_.dropLivePath();
  clearRegion();
  notify(Change::Features);
  return true;
}

bool Document::redo() {
  if (!features_.redo()) return fail("nothing to redo");
  seeding_.dropLivePath();
  clearRegion();
  notify(Change::Features);
  return true;
}

void Document::exportVtp(const std::string& path) const {
  if (!hasMesh() || !fieldsReady()) throw core::InvalidArgument("no mesh with fields to export");
  std::vector<vtk::ExportFeature> exported;
  for (int i = 0; i < features_.size(); ++i) {
    const Feature& feature = features_.at(i);
    if (feature.seeds.size() < 2) continue;
    const core::TracedFeature* curve = featureCurve(i);
    exported.push_back(
        vtk::toExportFeature(curve ? *curve : core::tracedFeatureOf(mesh(), feature.core())));
  }
  const ToolSettings& tools = seeding_.toolSettings();
  vtk::ExportParameters parameters;
  parameters.fields = fieldOptions();
  parameters.window = tools.window;
  parameters.windowEdges = tools.windowEdges;
  parameters.smooth = core::smoothModeName(tools.smoothing);
  parameters.refine = core::toString(tools.refine);
  parameters.retrace = core::toString(tools.retrace);
  vtk::writeFeatureExport(path, loadedMesh(), fields(), exported, parameters);
}

void Document::exportRegion(const std::string& path) const {
  if (!hasMesh() || region_.empty()) throw core::InvalidArgument("no region selected");
  vtk::writeRegion(path, loadedMesh(), regionCut_);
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
