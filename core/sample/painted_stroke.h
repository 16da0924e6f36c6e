// A painted stroke on any mesh, for timing the scan-colour term of ALGORITHMS.md section 3
// where no painted scan is at hand (`meshwire-cli bench --colors`).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

// Per vertex RGB: a band 2 L wide (|x - centre x| <= L, L the mean edge length) of a blue
// paint across a beige surface, with every channel of every vertex jittered by up to
// +-`jitter` (seeded), as a scanner's texture is: no vertex has a zero colour gradient, so a
// timing of the colour field cannot profit from flat colour.
std::vector<std::array<uint8_t, 3>> paintPlaneStroke(const Mesh& mesh, uint32_t seed = 1,
                                                     int jitter = 6);

}  // namespace meshwire::core
