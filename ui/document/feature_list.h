// The GUI's feature list with undo and redo: every edit is one snapshot of the list and of
// which feature is being traced. Qt-free; it holds no algorithm (core's editor routes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ui/document/feature.h"

namespace meshwire::ui {

class FeatureList {
 public:
  const std::vector<Feature>& items() const { return features_; }
  int size() const { return static_cast<int>(features_.size()); }
  bool valid(int index) const { return index >= 0 && index < size(); }
  const Feature& at(int index) const { return features_[static_cast<size_t>(index)]; }
  // The feature being traced (unfinished), if any.
  std::optional<int> active() const { return active_; }

  // Every change below bumps revision(); the ones named "edit" first push an undo snapshot.
  // A new mesh: no features, no history.
  void reset();
  // Appends a feature (edit) and returns its index; `makeActive` makes it the traced one.
  int add(Feature feature, bool makeActive);
  // Replaces feature `index` (edit), keeping its name, colour and visibility.
  void replacePath(int index, const core::FeaturePath& path);
  // Replaces feature `index` without an undo snapshot: the live steps of one gesture (a seed
  // drag) between its snapshot and its end.
  void replacePathQuietly(int index, const core::FeaturePath& path);
  void erase(int index);  // edit
  void setActive(std::optional<int> index) { active_ = index; }
  void rename(int index, const std::string& name);                // edit
  void setColor(int index, std::array<uint8_t, 3> color);         // edit
  void setVisible(int index, bool visible);                       // edit
  // Replaces the whole list (session load, recovery) as one edit; the last unfinished
  // feature becomes the active one.
  void replaceAll(std::vector<Feature> features);
  // An undo snapshot of the current state without a change yet (a gesture's start).
  void checkpoint();

  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  bool undo();
  bool redo();

  // "feature N" with the smallest N >= size() + 1 that no feature uses.
  std::string nextName() const;
  // The visible feature with a seed at `vertex` (feature, seed), or whose path contains it.
  std::optional<std::pair<int, int>> seedAt(VertexId vertex) const;
  std::optional<int> featureOnPath(VertexId vertex) const;

  uint64_t revision() const { return revision_; }

 private:
  struct Snapshot {
    std::vector<Feature> features;
    std::optional<int> active;
  };
  void restore(std::vector<Snapshot>& from, std::vector<Snapshot>& to);
  Feature& mutableAt(int index) { return features_[static_cast<size_t>(index)]; }

  std::vector<Feature> features_;
  std::optional<int> active_;
  std::vector<Snapshot> undo_, redo_;
  uint64_t revision_ = 0;
};

}  // namespace meshwire::ui
