// The figures `meshwire-cli info` prints (size, edges, boundary, components, mean edge length,
// bounding box, flipped faces), computed without the one-rings and tables of a full Mesh.
#pragma once

#include "core/mesh/mesh.h"
#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// Equal, bit for bit, to the same figures of Mesh(geometry) (mesh.h).
struct MeshSummary {
  int vertices = 0;
  int triangles = 0;
  int edges = 0;  // undirected
  int boundaryEdges = 0;
  int nonManifoldEdges = 0;
  int components = 0;  // with at least one triangle
  int isolatedVertices = 0;
  double meanEdgeLength = 0.0;
  BoundingBox bbox;
  int flippedFaces = 0;
  // True when the figures were read off a full Mesh (faces not consistently oriented as given).
  bool fromFullMesh = false;
};

MeshSummary summaryOf(const Mesh& mesh);

// The summary of Mesh(geometry), with the same checks and messages (InvalidMesh). When the
// faces as given are consistently oriented (no manifold edge run twice in one direction, what
// scanners and writers produce), one parallel pass over the vertex -> faces table gives every
// figure: no face is flipped, so the ring order (which fixes the mean edge length's rounding)
// is that of the faces as given. Otherwise it builds the full Mesh and reads it.
MeshSummary summarizeMesh(MeshGeometry geometry);

}  // namespace meshwire::core
