// Approximate curvature AC(v) of paper section 3.2: eq. 1 (face normals), eq. 2-3 (circles
// on edges, MeshWire's tangent-circle reading and the paper's midpoint reading), mean, Gauss.
#pragma once

#include <span>
#include <vector>

#include "core/fields/field_options.h"
#include "core/mesh/large_array.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

// Unit face normals (Mesh::faceNormal of every face, computed in parallel). The mesh keeps
// none resident, and the default fields need none: only the smoothed normals of a noisy scan
// (noise_scale.h) start from this array.
HugePageVector<Vec3> faceNormalArray(const Mesh& mesh);

// The functions below read face normals from `faceNormals` (faceNormalArray(mesh), or the
// smoothed ones) when given, and otherwise compute each ring's own as they go (Mesh::
// faceNormal): the same bits either way, without the array's 48 bytes a vertex.

// Raw per-vertex values before normalisation: `normal` in [0, 2]; `circle` and
// `circle-paper` in 1/model units; `mean` and `gauss` signed, exactly as vtkCurvatures.
std::vector<double> rawCurvature(const Mesh& mesh, CurvatureKind kind,
                                 std::span<const Vec3> faceNormals = {});

// AC(v) = |raw(v)| / max |raw| (an all-zero field stays zero), as float for the fields.
std::vector<float> approximateCurvature(const Mesh& mesh, CurvatureKind kind,
                                        std::span<const Vec3> faceNormals = {});

// Dihedral term of an edge, 1 - f_i . f_j for its two faces (eq. 1 restricted to one edge);
// 0 on boundary edges, the largest pair value on non-manifold edges. Per directed edge.
std::vector<float> edgeDihedralTerm(const Mesh& mesh, std::span<const Vec3> faceNormals = {});

}  // namespace meshwire::core
