// The scale at which a scan's curvature is read (beyond paper section 3.2): the mesh's own
// height noise, estimated from its one-rings, sets how far face normals are averaged.
#pragma once

#include <span>

#include "core/mesh/large_array.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

// The height noise in mean edge lengths: the median over vertices of |n_v . (p_v - mean of
// N(v))| / L (Gaussian noise of sigma L reads about 0.7 sigma), counted only where that
// offset's sign flips between neighbours more often than a coin would: independent noise
// anticorrelates neighbours (57% of edges flip on scan-part at 5-15%), curvature and creases
// correlate them (CGAL's CAD parts 1-24%, cow 31%, b9_mesh 48%), though coarse cylinders and
// crease-heavy rings give medians up to 0.47 L that are no noise at all. The median is
// weighed by clamp((flips - 0.5) / 0.05, 0, 1). Reads about 4096 vertices and their rings;
// `faceNormals` (faceNormalArray(mesh)) is read if given; without it the ring's face
// normals are computed as it goes, the same bits.
double estimateNoise(const Mesh& mesh, std::span<const Vec3> faceNormals = {});

// Noise (as estimateNoise reads it, in L) that one smoothing pass takes out, for the scaled
// modes (measured on scan-part: one per 1.5% blurs close features together at no gain).
inline constexpr double kNoisePerPass = 0.03;
// The same for `peak`: each pass also widens a crease's band, which its local peak keeps
// readable only so far. Along the whole path on scan-part (seeds 1-4) one pass per 4.5% keeps
// the worst line at 0.29 / 0.34 / 0.44 L at 5 / 10 / 15% noise, against 0.33 / 0.36 / 0.42 L
// with one per 3%; one per 7% lets the noise through at 15% (docs/scan-accuracy.md).
inline constexpr double kPeakNoisePerPass = 0.045;

// Smoothing passes for a noise level: none below 1% of L (clean CAD, subdivided scans: the
// weights stay those of the unscaled modes bit for bit), then one per `noisePerPass`, at most
// 10.
int smoothingPasses(double noise, double noisePerPass = kNoisePerPass);

// Face normals averaged `passes` times through the vertices (face -> area-weighted vertex
// normal -> mean of the three corners), renormalised. Each pass widens the scale by about
// one ring while a crease's total bend is kept, so noise drops as the faces averaged grow.
HugePageVector<Vec3> smoothFaceNormals(const Mesh& mesh, std::span<const Vec3> faceNormals,
                                       int passes);

}  // namespace meshwire::core
