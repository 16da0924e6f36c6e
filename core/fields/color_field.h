// The scan-colour edge field of ALGORITHMS.md section 3 (beyond the paper): colour gradient
// magnitude in CIELAB, blurred like BAC (eq. 4), so painted lines attract the wrapping path.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

using Rgb = std::array<uint8_t, 3>;

// Per vertex: the largest CIELAB difference (Delta E 1976) to a one-ring neighbour per mean
// edge length of distance, blurred over two rings with Table 1's sigma (normalized blur) and
// normalised to [0, 1]. Two rings because a stroke 2 to 3 edges wide has its gradient on its
// two borders: the wider blur merges them into one ridge on the stroke's centre line.
// An all-one-colour mesh gives zeros. Throws InvalidArgument unless one colour per vertex.
std::vector<float> colorEdgeField(const Mesh& mesh, std::span<const Rgb> colors);

}  // namespace meshwire::core
