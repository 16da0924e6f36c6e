// Blurred approximate curvature BAC(v) of paper section 3.2.1 (eq. 4, Table 1): a Gaussian
// over the n-ring, in MeshWire's normalised reading or exactly as printed.
#pragma once

#include "core/fields/field_options.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace meshwire::core {

// Table 1: sigma by the neighbourhood size k (the paper's values unless a table is given).
double tableSigma(int k, const SigmaTable& table = kPaperSigmaTable);

// BAC from AC. `normalized`: weights exp(-d^2 / 2 (sigma L)^2) over ring + v, divided by their
// sum, then rescaled to [0, 1]. `paper`: eq. 4 verbatim (ring without v, sigma in model units,
// 1/(sqrt(2 pi) sigma) factor, no normalisation). `none`: a copy.
std::vector<float> blurCurvature(const Mesh& mesh, const std::vector<float>& ac,
                                 const BlurOptions& options);

}  // namespace meshwire::core
