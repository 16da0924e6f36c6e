// Scan-like height field with curved creases, fissures and a painted stroke, analytic ground
// truth for every line: the noisy counterpart of the crease block (paper sections 3.2-3.4).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sample/sample_mesh.h"

namespace meshwire::core {

struct ScanPartOptions {
  int resolution = 200;  // grid cells along x; the part is 20 x 16 units, about 200 x 160 cells
  uint32_t seed = 1;     // jitter, triangulation diagonals and noise (deterministic)
  double noise = 0.0;    // standard deviation of the height noise, in mean edge lengths
};

enum class ScanFeatureKind { Convex, Concave, Painted };

// What a scorer needs beyond the polyline: the bend across the line (the angle between the
// two flanks' normals; 0 for the painted stroke), whether it is the weaker of the close
// pair, and the two seeds (the mesh vertices nearest the line's ends).
struct ScanFeatureInfo {
  ScanFeatureKind kind = ScanFeatureKind::Convex;
  double bendDegrees = 0.0;
  double roundingInL = 0.0;  // 0: a sharp crease; > 0: a fissure rounded over this radius
  bool weakOfClosePair = false;
  std::array<int, 2> seeds{};
};

struct ScanPart {
  SampleMesh sample;                  // features in the order of `info`
  std::vector<ScanFeatureInfo> info;  // one per feature
  double edgeLength = 0.0;            // mean edge length of the triangulation, before noise
};

// z = base(x, y) + sum_f s_f tan(bend_f / 2) F_f(d_f(x, y)) + noise, with d_f the distance in
// the plane to feature f's centre curve and F(d) = g - g^2 / (2 g(w)) for |d| < w (g(w) / 2
// beyond), g(d) = sqrt(d^2 + rho^2) - rho. F has slope +-1 at the line (a kink when rho = 0)
// and slope 0 at |d| = w (C1), so the bend at the line is exactly `bend` and the feature
// fades out over w. s = +1 for a concave crease (a valley), -1 for a convex ridge. The
// painted stroke changes colour only: RGB per vertex, a band 2 L wide on a smooth surface.
//
// The grid is jittered by up to a quarter cell and each cell's diagonal is chosen at random,
// so no feature runs along mesh edges. Noise is Gaussian along z. The ground-truth points
// lie on the noise-free surface. Throws InvalidArgument when resolution is outside
// [60, 2000] or noise is outside [0, 1].
ScanPart generateScanPart(const ScanPartOptions& options);

}  // namespace meshwire::core
