// Where a crease runs beside a traced path on a noisy scan (beyond paper 3.4.2): at every
// station along the path, a least-squares fit of a kinked height profile across it.
#pragma once

#include <span>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshwire::core {

// Lengths in mean edge lengths L. Measured on scan-part (docs/scan-accuracy.md, sixth round).
struct ProfileFitOptions {
  double alongEdges = 8.0;      // half-length of a station's window along the path
  double acrossEdges = 3.0;     // half-width of the window across it
  double maxShiftEdges = 1.0;   // the kink is looked for this far either side of the reference
  double referenceEdges = 4.8;  // the reference: the path's moving average over +- this
  double smoothEdges = 1.6;     // the fitted offsets' moving average, +- this
  int bandRings = 6;            // the vertices fitted and re-traced: rings of the path
  // The flanks' curvature asymmetry, shared by the whole path, is used where it explains the
  // heights by at least this much evidence (a chi-square statistic of one degree of freedom,
  // 3.84 at the 95% level); below it the profile is taken as symmetric. Infinity: never.
  double minAsymmetryEvidence = 4.0;
  double asymmetryAcrossEdges = 6.0;  // its window's half-width across (the band's, about)
  // A station whose window the path turns through by more than this keeps the first path.
  double maxWindowTurnDegrees = 60.0;
  // How far past the path's ends the end stations' windows reach. A band vertex past an end
  // is read in the end station's frame, a straight extrapolation that a curved crease leaves
  // by y^2 / 2R (0.6 L at 6 L past the end of a crease of radius 30 L), or the crease ends
  // there (a feature's end seed): on scan-part the end tenth's fitted crease lay up to 0.5 L
  // off with the band's full 6 rings past the ends.
  double pastEndEdges = 1.0;
};

// The crease found beside one path: the band of vertices around it with each one's distance
// across the reference curve to the fitted crease, and how strongly the profile kinks.
struct CreaseProfile {
  std::vector<VertexId> band;    // the path's vertices and their rings, path vertices first
  std::vector<double> distance;  // per band vertex, model units
  std::vector<Vec3> crease;      // per station: the fitted crease, on the reference's level
  int stations = 0;              // stations along the path, 0.4 L apart
  int fitted = 0;                // stations whose window held enough vertices to fit
  // Median over fitted stations of the F statistic of the kink: the residual the |x - c| term
  // takes out of a smooth quadratic profile, over the kinked fit's residual variance. About
  // 1-8 where there is no kink (a painted line, a smooth patch), tens on a crease.
  double medianKinkF = 0.0;
  // The shared asymmetry s of the model below (1 / L) and the evidence for it: 0 and its
  // evidence where the profile reads symmetric.
  double asymmetry = 0.0;
  double asymmetryEvidence = 0.0;
};

// The path (vertex ids, at least two) is resampled by arc length at 0.4 L and averaged into a
// smooth reference curve with a frame (tangent, surface normal, across). Each station fits
// h = a + b x + q x^2 + g y + k |u| + s u |u|, u = x - c, to the band vertices of its window
// (x across, y along, h along the normal), c searched on a 0.05 L grid within maxShiftEdges and
// refined by a parabola through the residuals; the offsets c are then averaged along the path.
// The model holds a crease of any bend and asymmetry (b + k and b - k are the flanks' slopes),
// rounded or sharp, on a gently curved base (q, g); fitting it over about a hundred vertices
// averages the height noise the per-edge curvature reads one ring at a time. The flanks'
// curvatures differ by 4 s (a crease between a flat and a rounded surface, a margin beside a
// crown): left out, that difference would shift c by about 1.5 s / k, a tenth of an edge on
// scan-part's channel. One station cannot tell s from c, so s is shared by the whole path:
// the value minimising the sum over stations of each station's best residual, read on the
// band's whole width (the flanks' curvature shows farther out, where c does not matter).

CreaseProfile fitCreaseProfile(const Mesh& mesh, std::span<const VertexId> path,
                               const ProfileFitOptions& options = {});

}  // namespace meshwire::core
