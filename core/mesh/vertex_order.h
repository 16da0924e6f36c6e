// Cache-friendly vertex numbering: vertices sorted along a Morton (Z-order) curve of their
// positions, so graph neighbours sit near each other in memory (wrapping, paper 3.4.2, is
// bound by memory latency on scan-sized meshes).
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// newOfOld[old] = new id. Deterministic: ties by old id.
std::vector<int> mortonOrder(const std::vector<Vec3>& points);

// Exactly coincident points (equal coordinates, -0 == +0) merged and the distinct ones
// numbered along the Morton curve, in one sort: equal points have equal keys, so they meet in
// the sorted order. The numbering is that of mortonOrder on the points merged in order of first
// appearance (ties by the smallest index), and each vertex keeps its smallest point index.
struct MergedOrder {
  std::vector<int> vertexOfPoint;           // per input point: its vertex
  std::vector<int64_t> firstPointOfVertex;  // per vertex: the smallest input index merged in
  std::vector<Vec3> points;                 // per vertex
};
MergedOrder mergeInMortonOrder(const std::vector<Vec3>& points);

// Sorts triangles by their smallest vertex, ties in input order (what applyVertexOrder does
// after renumbering), in linear time.
void sortTrianglesBySmallestVertex(std::vector<Triangle>& triangles, int vertexCount);

// Renumbers the geometry's vertices by newOfOld and sorts its triangles by their first new
// vertex, keeping each triangle's orientation.
void applyVertexOrder(MeshGeometry& geometry, const std::vector<int>& newOfOld);

}  // namespace meshwire::core
