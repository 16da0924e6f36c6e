// A feature line as the GUI lists it: core's one feature value (seeds, segments, closed,
// method) plus what only the GUI has, a name, a colour and visibility (paper Sec. 4's tool).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/wrap/feature_path.h"

namespace meshwire::ui {

using core::VertexId;

// The core fields are inherited, so the GUI reads feature.seeds like core does, and hands the
// feature to core (the editor, the export) as the FeaturePath it is, without a conversion.
struct Feature : core::FeaturePath {
  std::string name;
  std::array<uint8_t, 3> color{230, 57, 70};
  bool visible = true;

  const core::FeaturePath& core() const { return *this; }
  bool operator==(const Feature& other) const = default;
};

// The colour palette features cycle through.
std::array<uint8_t, 3> featurePaletteColor(int index);

}  // namespace meshwire::ui
