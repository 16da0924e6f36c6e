// A polyline resampled by arc length, so a distance averaged over its samples is the distance
// along the whole curve (how the accuracy tests score a curve), not at its corners only.
#pragma once

#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::test {

// Every point of `points` kept, each segment split evenly into pieces of `spacing` or less.
std::vector<core::Vec3> resampleByArcLength(const std::vector<core::Vec3>& points, double spacing);

}  // namespace meshwire::test
