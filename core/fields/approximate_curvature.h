// Approximate curvature AC(v) of paper section 3.2: eq. 1 (face normals), eq. 2-3 (circles
// on edges, MeshWire's tangent-circle reading and the paper's midpoint reading), mean, Gauss.
#pragma once

#include "core/fields/field_options.h"
#include "core/mesh/mesh.h"

#include <vector>

namespace meshwire::core {

// Raw per-vertex values before normalisation: `normal` in [0, 2]; `circle` and
// `circle-paper` in 1/model units; `mean` and `gauss` signed, exactly as vtkCurvatures.
std::vector<double> rawCurvature(const Mesh& mesh, CurvatureKind kind);

// AC(v) = |raw(v)| / max |raw| (an all-zero field stays zero), as float for the fields.
std::vector<float> approximateCurvature(const Mesh& mesh, CurvatureKind kind);

// Dihedral term of an edge, 1 - f_i . f_j for its two faces (eq. 1 restricted to one edge);
// 0 on boundary edges, the largest pair value on non-manifold edges. Per directed edge.
std::vector<float> edgeDihedralTerm(const Mesh& mesh);

}  // namespace meshwire::core
