// Feature-cost refinement of a graph path into a polyline crossing triangles (ALGORITHMS.md
// section 8, beyond paper 3.4.2): a Steiner-point graph in a band of triangles around the
// edge path, Dijkstra in it, then a weighted straightening of every crossing point.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/surface_point.h"
#include "core/refine/cost_density.h"

namespace meshwire::core {

enum class RefineMode { None, Feature };
std::string toString(RefineMode mode);           // "none", "feature"
RefineMode parseRefineMode(const std::string&);  // throws InvalidArgument

// The method (Lanthier, Maheshwari & Sack, Algorithmica 30, 2001; Aleksandrov, Lanthier,
// Maheshwari & Sack, SWAT 1998): k evenly spaced Steiner points on every edge of the band, a
// graph joining every two points of a triangle by the straight piece between them, weighted
// by the integral of rho along it. Snapping each crossing of the band's optimal curve to its
// nearest Steiner point changes the cost by at most rho_max l_max / (k + 1) per crossing, so
// the graph's shortest path is within N rho_max l_max / (k + 1) of the optimum over curves
// that are straight inside each triangle (N crossings, l_max the longest band edge). The
// straightening then slides every crossing along its edge to minimise its two pieces
// (projected Newton, Brent sweeps where Newton finds no descent; convex for rho constant per
// triangle, where its fixed point satisfies Snell's law at every crossing, the optimality
// condition of Mitchell & Papadimitriou's weighted region problem, JACM 38, 1991). Each move
// never raises the cost.
struct RefineOptions {
  RefineMode mode = RefineMode::Feature;
  int steinerPoints = 3;  // k per band edge; k -> 2k + 1 nests the point sets
  // Gauss-Legendre points per piece in the graph search (1: midpoint rule, 3x cheaper; the
  // straightening always uses 3). graphCost is measured with the search's own rule.
  int graphQuadrature = 1;
  // Band: the triangles around the path's vertices (1), or also around their neighbours (2).
  int bandRings = 1;
  int maxSweeps = 8;
  // A sweep that lowers the cost by less than this fraction ends the straightening.
  double tolerance = 1e-5;
  // Rounds of leaving vertices (each followed by a straightening) stop when a round gains
  // less than this fraction, or after maxRounds.
  double roundTolerance = 1e-6;
  int maxRounds = 1;
};

// A refined curve, first seed first; a closed curve ends with its first point again.
struct RefinedCurve {
  std::vector<SurfacePoint> points;
  std::vector<int> meshVertex;     // the vertex a point sits on, -1 for points off vertices
  std::vector<int> seedPositions;  // indices into points of the seeds (segment joints)
  double cost = 0.0;               // integral of rho along the curve
  double graphCost = 0.0;          // the Steiner graph's path, before straightening
  double edgePathCost = 0.0;       // the edge path (with the joins to its seeds) under rho
  double length = 0.0;             // model units
  int sweeps = 0;                  // straightening sweeps (the largest over the segments)
  bool closed = false;
  std::vector<Vec3> positions() const;
};

// Reusable scratch (hash maps, heaps, patches) for many segments on one mesh: the GUI refines
// on every commit, the CLI every segment of every feature. Not thread-safe.
class PathRefiner {
 public:
  PathRefiner(const Mesh& mesh, const CostDensity& density, RefineOptions options = {});

  // `path`: the graph path (consecutive vertices adjacent). `start` and `end`: the exact ends,
  // each a vertex of the path's end or a point in a triangle touching it. The result starts
  // exactly at `start` and ends exactly at `end`; its seedPositions are {0, last}.
  // Throws InvalidArgument on an empty path, ids out of range or ends off the band.
  RefinedCurve refine(std::span<const VertexId> path, const SurfacePoint& start,
                      const SurfacePoint& end);
  // The integral of rho along a polyline of surface points, consecutive points sharing a
  // triangle (what refine() reports as cost; tests use it on hand-made curves).
  double curveCost(const std::vector<SurfacePoint>& points);

  const RefineOptions& options() const { return options_; }

 private:
  struct Node {
    int kind;   // 0 vertex, 1 Steiner point on an edge, 2 free (a seed inside a triangle)
    int index;  // local vertex, local edge or free slot
    double s;   // Steiner: parameter from the edge's lower-id vertex
  };
  // Band (refine_band.cpp).
  void buildBand(std::span<const VertexId> path, const SurfacePoint& start,
                 const SurfacePoint& end);
  int localVertex(VertexId v) const;
  int localTriangle(int t) const;
  int localEdge(VertexId a, VertexId b) const;  // -1 if not a band edge
  int addTriangle(int t);
  int ensureTriangle(int t);
  // Steiner graph and its search (steiner_search.cpp).
  Node steinerNode(int edge, int j) const;
  int steinerId(int edge, int j) const;
  int freeId(int slot) const;
  Node nodeOfId(int id) const;
  Eigen::Vector3d baryIn(const Node& node, int localTri) const;
  const DensityPatch& patch(int localTri);
  double piece(int localTri, const Node& a, const Node& b);
  int nodeOfPoint(const SurfacePoint& p, int slot);
  std::vector<int> shortestNodePath(int source, int target, std::vector<int>& pieceTriangles);
  // Straightening (straightening.cpp) and leaving vertices (vertex_release.cpp).
  void affineBary(const Node& x, int localTri, Eigen::Vector3d& b0, Eigen::Vector3d& db) const;
  double straightenWithRounds(std::vector<Node>& nodes, std::vector<int>& tris, int& sweeps);
  double straighten(std::vector<Node>& nodes, const std::vector<int>& tris, int& sweeps);
  double newtonStep(std::vector<Node>& nodes, const std::vector<int>& tris, double cost);
  double coordinateSweep(std::vector<Node>& nodes, const std::vector<int>& tris, bool forward);
  bool releaseVertices(std::vector<Node>& nodes, std::vector<int>& tris);
  double pathCost(const std::vector<Node>& nodes, const std::vector<int>& tris);
  SurfacePoint surfacePointOf(const Node& node) const;
  void edgePathNodes(std::span<const VertexId> path, int source, int target,
                     std::vector<Node>& nodes, std::vector<int>& tris) const;

  const Mesh& mesh_;
  const CostDensity& density_;
  RefineOptions options_;
  double inverseL_ = 1.0;
  // Band (local ids): triangles, vertices, edges (lower id first), CSR incidences.
  std::vector<int> triangles_;
  std::unordered_map<int, int> triangleIndex_;
  std::vector<VertexId> vertices_;
  std::unordered_map<VertexId, int> vertexIndex_;
  std::vector<std::array<VertexId, 2>> edges_;
  std::unordered_map<uint64_t, int> edgeIndex_;
  std::vector<std::array<int, 3>> triangleEdges_;  // local edge opposite corner k
  std::vector<int> vertexTriOffsets_, vertexTris_, edgeTriOffsets_, edgeTris_, vFill_, eFill_;
  // Steiner tables of the searched band: per triangle 3 + 3k node ids, weights, positions.
  int searchVertices_ = 0, searchSteiner_ = 0;
  std::vector<int> triNodes_;
  std::vector<Eigen::Vector3d> triNodeBary_;
  std::vector<Vec3> triNodePos_;
  std::vector<DensityPatch> patches_;
  std::vector<uint8_t> patchReady_;
  SurfacePoint free_[2];
  int freeTriangle_[2] = {-1, -1};
  bool freeUsed_[2] = {false, false};
  // Dijkstra state over nodes.
  std::vector<double> dist_;
  std::vector<int> parent_, parentTri_;
  std::vector<uint8_t> done_;
  std::vector<std::pair<double, int>> heap_;  // the search's frontier, kept between searches
};

// A whole feature: segments[i] runs from seeds[i] to seeds[i + 1] (closed: the last one back
// to seeds[0]); a seed that is a vertex is SurfacePoint::atVertex. Joined at the seeds.
RefinedCurve refineFeature(const Mesh& mesh, const CostDensity& density,
                           const std::vector<std::vector<VertexId>>& segments,
                           const std::vector<SurfacePoint>& seeds, bool closed,
                           const RefineOptions& options = {});

}  // namespace meshwire::core
