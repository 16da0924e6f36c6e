// The anchors `meshwire-cli bench` times beside each core stage: VTK's curvatures,
// VTK's and the Boost Graph Library's Dijkstra, and cell picking with and without a locator.
#pragma once

#include <vtkSmartPointer.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

class vtkPolyData;

namespace meshwire::cli {

// VTK's reader alone on a mesh file (vtkPLYReader; vtkSTLReader with its default merging;
// vtkXMLPolyDataReader), a new reader each call: the anchor of the load rows.
struct VtkReaderRun {
  double ms = 0.0;
  std::string anchor;  // the reader's class name
  int64_t points = 0;
};
VtkReaderRun timeVtkReader(const std::string& path);

// One vtkCurvatures run (mean or Gauss) on `data`, in ms; the filter is new every call.
double timeVtkCurvatures(vtkPolyData* data, bool mean);

// vtkDijkstraGraphGeodesicPath on edge lengths from `source`.
struct VtkDijkstraRun {
  double fullColdMs = 0.0;        // a new filter: adjacency build plus the full tree
  double fullWarmMs = 0.0;        // the same filter again: the full tree only
  double pointToPointMs = 0.0;    // warm, StopWhenEndReached on, source -> target
  double pathLength = 0.0;        // Euclidean length of the point-to-point path
  std::vector<double> distances;  // full-tree distances (only when asked for)
};
VtkDijkstraRun runVtkDijkstra(vtkPolyData* data, int64_t source, int64_t target,
                              bool wantDistances);

// The mesh's directed edges as a boost::compressed_sparse_row_graph (built once).
class BoostGraph {
 public:
  explicit BoostGraph(const core::Mesh& mesh);
  ~BoostGraph();
  BoostGraph(const BoostGraph&) = delete;
  BoostGraph& operator=(const BoostGraph&) = delete;

  // dijkstra_shortest_paths from `source` with per-directed-edge float weights (CSR order);
  // returns ms and leaves the distances in `distances`.
  double timeFullTree(std::span<const float> weights, core::VertexId source,
                      std::vector<float>& distances);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Picking: vtkCellPicker with a vtkStaticCellLocator built once, at the screen positions of
// random surface points in an offscreen render window; brute force = vtkCellPicker without a
// locator. Without a display the same rays are cast with vtkStaticCellLocator::IntersectWithLine
// and, as brute force, against every cell; `mode` says which ran.
struct PickOptions {
  int picks = 200;  // locator picks per repetition
  int repeat = 5;
  int brutePicks = 3;  // brute-force picks, once (each is O(triangles))
  uint32_t seed = 1;
  bool render = true;  // false: the ray-cast fallback even with a display
};
struct PickRun {
  std::string mode;                    // "vtkCellPicker-offscreen" or "ray-cast-no-display"
  std::vector<double> locatorMedians;  // per repetition, ms
  std::vector<double> bruteMs;         // per brute-force pick, ms
  double locatorBuildMs = 0.0;
  double firstRenderMs = 0.0;  // 0 in the fallback
  int picked = 0, total = 0;   // locator picks that hit a cell
  int sameCellAsTarget = 0;    // ... whose cell is the triangle the point was drawn on
  int bruteAgrees = 0;         // brute-force picks returning the locator's cell
};
PickRun runPickBench(vtkPolyData* data, const PickOptions& options);

}  // namespace meshwire::cli
