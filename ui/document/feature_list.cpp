// FeatureList: snapshots for undo/redo, bounded, and the list's lookups.
#include "ui/document/feature_list.h"

#include <algorithm>

namespace meshwire::ui {
namespace {

constexpr size_t kUndoLimit = 200;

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

void FeatureList::reset() {
  features_.clear();
  active_.reset();
  undo_.clear();
  redo_.clear();
  ++revision_;
}

void FeatureList::checkpoint() {
  undo_.push_back(Snapshot{features_, active_});
  if (undo_.size() > kUndoLimit) undo_.erase(undo_.begin());
  redo_.clear();
}

int FeatureList::add(Feature feature, bool makeActive) {
  checkpoint();
  features_.push_back(std::move(feature));
  if (makeActive) active_ = size() - 1;
  ++revision_;
  return size() - 1;
}

void FeatureList::replacePath(int index, const core::FeaturePath& path) {
  checkpoint();
  replacePathQuietly(index, path);
}

void FeatureList::replacePathQuietly(int index, const core::FeaturePath& path) {
  static_cast<core::FeaturePath&>(mutableAt(index)) = path;
  ++revision_;
}

void FeatureList::erase(int index) {
  checkpoint();
  features_.erase(features_.begin() + index);
  if (active_) {
    if (*active_ == index)
      active_.reset();
    else if (*active_ > index)
      --*active_;
  }
  ++revision_;
}

void FeatureList::rename(int index, const std::string& name) {
  if (at(index).name == name) return;
  checkpoint();
  mutableAt(index).name = name;
  ++revision_;
}

void FeatureList::setColor(int index, std::array<uint8_t, 3> color) {
  checkpoint();
  mutableAt(index).color = color;
  ++revision_;
}

void FeatureList::setVisible(int index, bool visible) {
  if (at(index).visible == visible) return;
  checkpoint();
  mutableAt(index).visible = visible;
  ++revision_;
}

void FeatureList::replaceAll(std::vector<Feature> features) {
  checkpoint();
  features_ = std::move(features);
  active_.reset();
  for (int i = 0; i < size(); ++i)
    if (!at(i).finished) active_ = i;
  ++revision_;
}

bool FeatureList::undo() {
  if (undo_.empty()) return false;
  restore(undo_, redo_);
  return true;
}

bool FeatureList::redo() {
  if (redo_.empty()) return false;
  restore(redo_, undo_);
  return true;
}

void FeatureList::restore(std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
  to.push_back(Snapshot{features_, active_});
  features_ = std::move(from.back().features);
  active_ = from.back().active;
  from.pop_back();
  ++revision_;
}

std::string FeatureList::nextName() const {
  for (int n = size() + 1;; ++n) {
    const std::string name = "feature " + std::to_string(n);
    if (std::none_of(features_.begin(), features_.end(),
                     [&](const Feature& f) { return f.name == name; }))
      return name;
  }
}

std::optional<std::pair<int, int>> FeatureList::seedAt(VertexId vertex) const {
  for (int f = 0; f < size(); ++f) {
    const Feature& feature = at(f);
    if (!feature.visible) continue;
    for (int s = 0; s < static_cast<int>(feature.seeds.size()); ++s)
      if (feature.seeds[static_cast<size_t>(s)].vertex == vertex) return std::pair{f, s};
  }
  return std::nullopt;
}

std::optional<int> FeatureList::featureOnPath(VertexId vertex) const {
  for (int f = 0; f < size(); ++f) {
    const Feature& feature = at(f);
    if (!feature.visible) continue;
    for (const auto& seg : feature.segments)
      if (std::find(seg.begin(), seg.end(), vertex) != seg.end()) return f;
  }
  return std::nullopt;
}

}  // namespace meshwire::ui
