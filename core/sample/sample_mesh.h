// A generated mesh with its analytic ground truth: named feature polylines (fissure
// centre-lines, crease lines) used to score the extraction methods of paper section 3.4.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// features[i] is named featureNames[i]; featureClosed[i] says whether it is a loop. A closed
// polyline does not repeat its first point at the end.
struct SampleMesh {
  MeshGeometry geometry;
  std::vector<std::string> featureNames;
  std::vector<Polyline> features;
  std::vector<bool> featureClosed;
  // RGB per vertex in [0, 255] when the sample is painted (written as COFF), else empty.
  std::vector<std::array<uint8_t, 3>> vertexColors;
};

}  // namespace meshwire::core
