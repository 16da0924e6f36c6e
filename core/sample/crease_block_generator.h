// CAD-like closed block with sharp creases and one rounded (filleted) edge: ground truth for
// crease extraction (paper section 3.4 on CAD models; fandisk-like), creases known exactly.
#pragma once

#include <cstdint>

#include "core/sample/sample_mesh.h"

namespace meshwire::core {

struct CreaseBlockOptions {
  int resolution = 40;  // cells along the longest side (x); other sides get the same spacing
  uint32_t seed = 1;    // jitters vertices within their face (never off the surface)
  // Shifts every row of the side strip along x by its own random offset (up to 0.45 cells), so
  // the strip's triangles are sheared by varying amounts and meet the creases at angles other
  // than the grid's. The creases stay on mesh edges: a piecewise-linear surface can only bend
  // along edges, and a triangle across a true crease would cut its corner off.
  bool irregular = false;
};

// The block [0, length] x [0, depth] x [0, height] whose top-front edge (y = 0, z = height,
// along x) is rounded by a quarter-cylinder fillet of filletRadius; every other edge is sharp.
struct CreaseBlockShape {
  static constexpr double length = 10.0;
  static constexpr double depth = 6.0;
  static constexpr double height = 4.0;
  static constexpr double filletRadius = 1.5;
};

// A watertight, outward-oriented triangulation: the profile (y, z) polygon with the fillet
// arc, extruded along x as a strip of quads, capped at x = 0 and x = length by an L-shaped
// grid plus the fillet's quarter disc as concentric rings.
//
// Counts, with h = length / resolution and n(len, least) = max(least, round(len / h)):
// nRad = n(r, 1), nTop = n(depth - r, 1), nLeft = n(height - r, 1), nArc = n(pi r / 2, 2);
// nA = nRad + nTop, nB = nLeft + nRad, profile vertices M = nA + nB + nTop + nArc + nLeft,
// ring k = 1..nRad of the quarter disc has m_k = round(nArc k / nRad) segments (m_nRad = nArc).
// Each cap has C = (nA + 1)(nLeft + 1) + (nTop + 1) nRad + sum_k (m_k - 1) vertices, I = C - M
// of them inside; the mesh has M (resolution + 1) + 2 I vertices and
// 2 M resolution + 2 (2 I + M - 2) triangles.
//
// Features, every point a mesh vertex and every consecutive pair a mesh edge:
//   "sharp-bottom-front" (y = 0, z = 0), "sharp-bottom-back" (y = depth, z = 0),
//   "sharp-top-back" (y = depth, z = height): straight 90-degree creases along x;
//   "sharp-end-x0", "sharp-end-x1": closed 90-degree crease loops around the end caps
//   (they follow the fillet arc);
//   "fillet-tangent-top" (z = height, y = r), "fillet-tangent-front" (y = 0, z = height - r):
//   the fillet's tangent lines, NOT creases (the surface is G1 there). Only names starting
//   with "sharp-" are creases.
// Throws InvalidArgument when resolution is outside [4, 2000].
SampleMesh generateCreaseBlock(const CreaseBlockOptions& options);

}  // namespace meshwire::core
