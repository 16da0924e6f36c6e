// The default cost's edge and vertex terms on noisy scans, read against their neighbourhood's peak
// (beyond paper section 3.3): a crease band smoothed at the noise's scale keeps its profile.
#pragma once

#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

// Rings the local peak is read over. Wide enough to reach across the band the noise's
// smoothing spreads a crease over (2-4 passes), narrow enough that a weak wall 6 edges from
// a strong one keeps its own peak (measured on scan-part: 7 rings lose the weak wall at 15%
// noise, docs/scan-accuracy.md).
inline constexpr int kPeakRings = 4;

// Each directed edge's term over the largest term within `rings` rings of either endpoint,
// but never over less than `floorValue` (the term's 99th percentile), clamped at 1. The top
// of every crease band reads 1 at its crest only; where no term reaches the floor it is
// term / floorValue, the robust reading. Symmetric when `term` is. Needs 8 bytes a vertex.
void divideByLocalPeak(const Mesh& mesh, std::vector<float>& term, float floorValue, int rings);

// The same for a per-vertex term (the blurred curvature read at the noise's scale): each value
// over the largest within `rings` edges of its vertex, never over less than `floorValue`,
// clamped at 1. Needs 8 bytes a vertex.
void divideVerticesByLocalPeak(const Mesh& mesh, std::vector<float>& values, float floorValue,
                               int rings);

}  // namespace meshwire::core
