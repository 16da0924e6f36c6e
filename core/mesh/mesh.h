// Indexed triangle mesh with the topology every algorithm needs (paper section 3: the
// half-edge role): consistently oriented faces, CSR directed edges, CCW one-rings, components.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::core {

// Built once from raw geometry; immutable afterwards, so every field computed on it stays valid.
//
// Directed edges are stored in CSR order: the edges leaving vertex v are the ids
// [edgeBegin(v), edgeEnd(v)), edgeTarget(e) is the head. For a manifold interior vertex they
// follow the one-ring counter-clockwise; an open fan starts at its boundary; a vertex with
// several fans (non-manifold) lists fan after fan. Every field that lives on directed edges
// (wrapping weights W) is a std::vector indexed by EdgeId.
class Mesh {
 public:
  Mesh() = default;
  // Takes the geometry as given (no merging); faces are re-oriented consistently per component.
  // Throws InvalidMesh on an index out of range, a repeated index in a face, or a point that
  // is non-finite or beyond kMaxCoordinate (core/mesh/coordinate_check.h).
  explicit Mesh(MeshGeometry geometry);

  int vertexCount() const { return static_cast<int>(points_.size()); }
  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  int directedEdgeCount() const { return static_cast<int>(edgeTargets_.size()); }
  int undirectedEdgeCount() const { return directedEdgeCount() / 2; }

  const std::vector<Vec3>& points() const { return points_; }
  const Vec3& point(VertexId v) const { return points_[v]; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const Triangle& triangle(int f) const { return triangles_[f]; }

  // Directed edges (CSR).
  EdgeId edgeBegin(VertexId v) const { return edgeOffsets_[v]; }
  EdgeId edgeEnd(VertexId v) const { return edgeOffsets_[v + 1]; }
  VertexId edgeTarget(EdgeId e) const { return edgeTargets_[e]; }
  // Derived, not stored (memory: 24 bytes a vertex each at scan scale). The source is a binary
  // search in edgeOffsets, O(log n): a loop over all edges should walk the vertices instead.
  VertexId edgeSource(EdgeId e) const;
  // The directed edge v -> u for e = u -> v, or -1; O(log n + valence).
  EdgeId reverseEdge(EdgeId e) const { return findEdge(edgeTarget(e), edgeSource(e)); }
  // Number of triangles on the undirected edge: 1 boundary, 2 manifold, >2 non-manifold.
  int edgeFaceCount(EdgeId e) const { return edgeFaceCounts_[e]; }
  std::span<const VertexId> neighbors(VertexId v) const {
    return {edgeTargets_.data() + edgeOffsets_[v], edgeTargets_.data() + edgeOffsets_[v + 1]};
  }
  int valence(VertexId v) const { return edgeOffsets_[v + 1] - edgeOffsets_[v]; }
  // The directed edge u -> v, or -1 if they are not adjacent.
  EdgeId findEdge(VertexId u, VertexId v) const;
  const std::vector<int>& edgeOffsets() const { return edgeOffsets_; }
  const std::vector<VertexId>& edgeTargets() const { return edgeTargets_; }

  // Faces around a vertex in CCW order (fan after fan). ringFaceLinked(v, i) tells whether
  // ring face i and the next one (cyclically) share an edge at v, i.e. are consecutive in a fan.
  std::span<const int> ringFaces(VertexId v) const {
    return {ringFaces_.data() + ringOffsets_[v], ringFaces_.data() + ringOffsets_[v + 1]};
  }
  bool ringFaceLinked(VertexId v, int i) const { return ringLinked_[ringOffsets_[v] + i] != 0; }

  bool isBoundaryVertex(VertexId v) const { return vertexFlags_[v] & kBoundary; }
  bool isNonManifoldVertex(VertexId v) const { return vertexFlags_[v] & kNonManifold; }
  bool isIsolatedVertex(VertexId v) const { return valence(v) == 0; }

  // Connected components over edges; isolated vertices get their own component id too,
  // componentCount() counts only components with at least one triangle.
  int componentOf(VertexId v) const { return component_[v]; }
  int componentCount() const { return componentCount_; }
  // False where orientation could not be made consistent (Moebius-like or non-manifold parts).
  bool isComponentOrientable(int c) const { return componentOrientable_[c] != 0; }

  // Per-face and per-vertex geometry, computed on demand from the points (storing them cost
  // 88 bytes a vertex). Every call returns the same bits, so fields stay reproducible.
  Vec3 faceNormal(int f) const;         // unit, 0 if degenerate
  double faceArea(int f) const;         // half |(p1 - p0) x (p2 - p0)|
  Vec3 vertexNormal(VertexId v) const;  // area-weighted, unit; 0 for an isolated vertex

  // Indexable views for code that reads normals like arrays: view[i] computes the value.
  class FaceNormalView {
   public:
    explicit FaceNormalView(const Mesh& mesh) : mesh_(&mesh) {}
    Vec3 operator[](size_t f) const { return mesh_->faceNormal(static_cast<int>(f)); }
    size_t size() const { return static_cast<size_t>(mesh_->triangleCount()); }

   private:
    const Mesh* mesh_;
  };
  class VertexNormalView {
   public:
    explicit VertexNormalView(const Mesh& mesh) : mesh_(&mesh) {}
    Vec3 operator[](size_t v) const { return mesh_->vertexNormal(static_cast<VertexId>(v)); }
    size_t size() const { return static_cast<size_t>(mesh_->vertexCount()); }

   private:
    const Mesh* mesh_;
  };
  FaceNormalView faceNormals() const { return FaceNormalView(*this); }
  VertexNormalView vertexNormals() const { return VertexNormalView(*this); }

  double meanEdgeLength() const { return meanEdgeLength_; }
  const BoundingBox& bbox() const { return bbox_; }
  int boundaryEdgeCount() const { return boundaryEdges_; }
  int nonManifoldEdgeCount() const { return nonManifoldEdges_; }
  int isolatedVertexCount() const { return isolatedVertices_; }
  int flippedFaceCount() const { return flippedFaces_; }

 private:
  enum : uint8_t { kBoundary = 1, kNonManifold = 2 };
  void validate() const;
  void buildAcrossAndValences(const std::vector<int>& vfOffsets, const std::vector<int>& vfFaces,
                              std::vector<uint32_t>& across);
  // Returns per face whether its orientation patch is consistent.
  std::vector<uint8_t> orientFaces(const std::vector<uint32_t>& across);
  void buildRings(std::vector<int>&& vfOffsets, std::vector<int>&& vfFaces);
  void buildEdgeData();
  void buildComponents(const std::vector<uint8_t>& faceOrientable);
  void buildBoundingBox();

  std::vector<Vec3> points_;
  std::vector<Triangle> triangles_;
  std::vector<int> edgeOffsets_;
  std::vector<VertexId> edgeTargets_;
  std::vector<uint8_t> edgeFaceCounts_;
  std::vector<int> ringOffsets_;
  std::vector<int> ringFaces_;
  std::vector<uint8_t> ringLinked_;
  std::vector<uint8_t> vertexFlags_;
  std::vector<int> component_;
  std::vector<uint8_t> componentOrientable_;
  int componentCount_ = 0;
  double meanEdgeLength_ = 0.0;
  BoundingBox bbox_;
  int boundaryEdges_ = 0;
  int nonManifoldEdges_ = 0;
  int isolatedVertices_ = 0;
  int flippedFaces_ = 0;
};

// The checks of Mesh(MeshGeometry): throws InvalidMesh on the first non-finite or too large point
// (in id order), then on the first triangle with an index out of range or a repeated index.
void validateMeshArrays(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles);

}  // namespace meshwire::core
