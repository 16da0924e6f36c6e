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

// How the colour gradient is spread over two rings (docs/scan-accuracy.md measures both).
// TwoPass (the default): two one-ring sums, combined so that every vertex of the closed
// two-ring weighs about alike (see color_field.cpp), no distances, no exp. GaussianTwoRing:
// the normalized BAC blur over the two-ring with Table 1's sigma (stamped BFS per vertex).
enum class ColorBlur { TwoPass, GaussianTwoRing };

// Per vertex: the largest CIELAB difference (Delta E 1976) to a one-ring neighbour per mean
// edge length of distance, blurred over two rings and normalised to [0, 1]. Two rings because
// a stroke 2 to 3 edges wide has its gradient on its two borders: the wider blur merges them
// into one ridge on the stroke's centre line.
// An all-one-colour mesh gives zeros. Throws InvalidArgument unless one colour per vertex.
std::vector<float> colorEdgeField(const Mesh& mesh, std::span<const Rgb> colors,
                                  ColorBlur blur = ColorBlur::TwoPass);

}  // namespace meshwire::core
