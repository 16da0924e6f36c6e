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
// none resident; a field update computes them once and hands them to every stage below.
HugePageVector<Vec3> faceNormalArray(const Mesh& mesh);

// The functions below read face normals from `faceNormals` (faceNormalArray(mesh)) when
// given and compute them for the call otherwise; the results are the same bits either way.

// Raw per-vertex values before normalisation: `normal` in [0, 2]; `circle` and
// `circle-paper` in 1/model units; `mean` and `gauss` signed, exactly as vtkCurvatures.
std::vector<double> rawCurvature(const Mesh& mesh, CurvatureKind kind,
                                 std::span<const Vec3> faceNormals = {});

// AC(v) = |raw(v)| / max |raw| (an all-zero field stays zero), as float for the fields.
std::vector<float> approximateCurvature(const Mesh& mesh, CurvatureKind kind,
                                        std::span<const Vec3> faceNormals = {});

// Whether a curvature kind reads face normals (and so profits from faceNormalArray).
bool curvatureReadsFaceNormals(CurvatureKind kind);

// Dihedral term of an edge, 1 - f_i . f_j for its two faces (eq. 1 restricted to one edge);
// 0 on boundary edges, the largest pair value on non-manifold edges. Per directed edge.
std::vector<float> edgeDihedralTerm(const Mesh& mesh, std::span<const Vec3> faceNormals = {});

}  // namespace meshwire::core
