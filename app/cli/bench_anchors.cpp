// Anchors of the benchmark: VTK's and Boost's implementations of what the core stages do,
// timed on the same mesh in the same process so that every ratio is taken within one run.
#include "bench_anchors.h"

#include <vtkActor.h>
#include <vtkAlgorithm.h>
#include <vtkCellPicker.h>
#include <vtkCurvatures.h>
#include <vtkDijkstraGraphGeodesicPath.h>
#include <vtkDoubleArray.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkStaticCellLocator.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Core>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <utility>

#include "bench_stats.h"
#include "cli_support.h"
#include "core/io/file_checks.h"

namespace meshwire::cli {

VtkReaderRun timeVtkReader(const std::string& path) {
  const std::string ext = core::io::lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".ply") {
    reader = vtkSmartPointer<vtkPLYReader>::New();
    vtkPLYReader::SafeDownCast(reader)->SetFileName(path.c_str());
  } else if (ext == ".stl") {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->MergingOn();  // its default, stated: the merge is what the contract's STL ids need
    stl->SetFileName(path.c_str());
    reader = stl;
  } else if (ext == ".vtp") {
    reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    vtkXMLPolyDataReader::SafeDownCast(reader)->SetFileName(path.c_str());
  } else {
    throw std::runtime_error("bench: no VTK reader anchor for " + path);
  }
  VtkReaderRun run;
  Stopwatch clock;
  reader->Update();
  run.ms = clock.ms();
  run.anchor = reader->GetClassName();
  auto* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  run.points = output ? output->GetNumberOfPoints() : 0;
  return run;
}

double timeVtkCurvatures(vtkPolyData* data, bool mean) {
  vtkNew<vtkCurvatures> curvatures;
  curvatures->SetInputData(data);
  if (mean)
    curvatures->SetCurvatureTypeToMean();
  else
    curvatures->SetCurvatureTypeToGaussian();
  Stopwatch clock;
  curvatures->Update();
  return clock.ms();
}

VtkDijkstraRun runVtkDijkstra(vtkPolyData* data, int64_t source, int64_t target,
                              bool wantDistances) {
  VtkDijkstraRun run;
  vtkNew<vtkDijkstraGraphGeodesicPath> dijkstra;
  dijkstra->SetInputData(data);
  dijkstra->SetStartVertex(source);
  dijkstra->SetEndVertex(target);
  dijkstra->StopWhenEndReachedOff();  // the search runs until the heap is empty: a full tree
  Stopwatch clock;
  dijkstra->Update();
  run.fullColdMs = clock.ms();
  // The adjacency is cached against the input's MTime, so a re-execution reuses it.
  dijkstra->Modified();
  clock.restart();
  dijkstra->Update();
  run.fullWarmMs = clock.ms();
  if (wantDistances) {
    vtkNew<vtkDoubleArray> weights;
    dijkstra->GetCumulativeWeights(weights);
    run.distances.resize(static_cast<size_t>(weights->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < weights->GetNumberOfTuples(); ++i)
      run.distances[static_cast<size_t>(i)] = weights->GetValue(i);
  }
  dijkstra->StopWhenEndReachedOn();
  clock.restart();
  dijkstra->Update();
  run.pointToPointMs = clock.ms();
  vtkIdList* path = dijkstra->GetIdList();
  for (vtkIdType i = 1; i < path->GetNumberOfIds(); ++i) {
    double a[3], b[3];
    data->GetPoint(path->GetId(i - 1), a);
    data->GetPoint(path->GetId(i), b);
    run.pathLength += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
  }
  return run;
}

// 32-bit vertex and edge indices, as the core uses: the fairest textbook competitor.
using CsrGraph =
    boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                       boost::no_property, uint32_t, uint32_t>;

struct BoostGraph::Impl {
  CsrGraph graph;
  std::vector<uint32_t> predecessors;
};

BoostGraph::BoostGraph(const core::Mesh& mesh) : impl_(std::make_unique<Impl>()) {
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(static_cast<size_t>(mesh.directedEdgeCount()));
  for (core::VertexId v = 0; v < mesh.vertexCount(); ++v)
    for (core::EdgeId e = mesh.edgeBegin(v); e < mesh.edgeEnd(v); ++e)
      edges.emplace_back(static_cast<uint32_t>(v), static_cast<uint32_t>(mesh.edgeTarget(e)));
  // Sorted by source with each vertex's edges in CSR order, so BGL's edge index is the core's
  // EdgeId and the same weight array serves both.
  impl_->graph = CsrGraph(boost::edges_are_sorted, edges.begin(), edges.end(),
                          static_cast<uint32_t>(mesh.vertexCount()));
  impl_->predecessors.resize(static_cast<size_t>(mesh.vertexCount()));
}

BoostGraph::~BoostGraph() = default;

double BoostGraph::timeFullTree(std::span<const float> weights, core::VertexId source,
                                std::vector<float>& distances) {
  const CsrGraph& g = impl_->graph;
  distances.assign(impl_->predecessors.size(), 0.0f);
  auto vertexIndex = boost::get(boost::vertex_index, g);
  auto weightMap =
      boost::make_iterator_property_map(weights.data(), boost::get(boost::edge_index, g));
  Stopwatch clock;
  boost::dijkstra_shortest_paths(
      g, static_cast<uint32_t>(source),
      boost::predecessor_map(
          boost::make_iterator_property_map(impl_->predecessors.data(), vertexIndex))
          .distance_map(boost::make_iterator_property_map(distances.data(), vertexIndex))
          .weight_map(weightMap));
  return clock.ms();
}

namespace {

struct SurfaceSample {
  vtkIdType cell;
  Eigen::Vector3d point;
};

std::vector<SurfaceSample> randomSurfacePoints(vtkPolyData* data, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<vtkIdType> pickCell(0, data->GetNumberOfCells() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SurfaceSample> samples;
  for (int i = 0; i < count; ++i) {
    const vtkIdType cell = pickCell(rng);
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    data->GetCellPoints(cell, n, ids);
    double r1 = unit(rng), r2 = unit(rng);
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) data->GetPoint(ids[k], p[k].data());
    samples.push_back({cell, p[0] + r1 * (p[1] - p[0]) + r2 * (p[2] - p[0])});
  }
  return samples;
}

// The interior of a cell's projection, not its edge: picks near an edge may land on the
// neighbour, which is not a wrong pick.
void countPicks(PickRun& run, bool picked, vtkIdType got, vtkIdType wanted) {
  ++run.total;
  if (picked) ++run.picked;
  if (picked && got == wanted) ++run.sameCellAsTarget;
}

PickRun pickRendered(vtkPolyData* data, const PickOptions& options) {
  PickRun run;
  run.mode = "vtkCellPicker-offscreen";
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  Stopwatch clock;
  window->Render();
  run.firstRenderMs = clock.ms();

  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(data);
  clock.restart();
  locator->BuildLocator();
  run.locatorBuildMs = clock.ms();
  vtkNew<vtkCellPicker> picker;
  picker->AddLocator(locator);

  auto display = [&](const Eigen::Vector3d& p) {
    renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return std::pair<double, double>(d[0], d[1]);
  };
  std::vector<std::pair<double, double>> firstScreens;
  std::vector<vtkIdType> firstCells;
  for (int rep = 0; rep < options.repeat; ++rep) {
    const auto samples = randomSurfacePoints(data, options.picks, options.seed + 1000u * rep);
    std::vector<double> ms;
    for (const SurfaceSample& s : samples) {
      const auto [x, y] = display(s.point);
      clock.restart();
      const bool picked = picker->Pick(x, y, 0.0, renderer) != 0;
      ms.push_back(clock.ms());
      countPicks(run, picked, picker->GetCellId(), s.cell);
      if (rep == 0 && static_cast<int>(firstScreens.size()) < options.brutePicks) {
        firstScreens.emplace_back(x, y);
        firstCells.push_back(picked ? picker->GetCellId() : -1);
      }
    }
    run.locatorMedians.push_back(median(ms));
  }
  vtkNew<vtkCellPicker> brute;  // no locator: every cell is intersected with the ray
  for (size_t i = 0; i < firstScreens.size(); ++i) {
    clock.restart();
    const bool picked = brute->Pick(firstScreens[i].first, firstScreens[i].second, 0.0, renderer);
    run.bruteMs.push_back(clock.ms());
    if ((picked ? brute->GetCellId() : -1) == firstCells[i]) ++run.bruteAgrees;
  }
  return run;
}

PickRun pickRayCast(vtkPolyData* data, const PickOptions& options) {
  PickRun run;
  run.mode = "ray-cast-no-display";
  double b[6];
  data->GetBounds(b);
  const Eigen::Vector3d lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double diagonal = (hi - lo).norm();
  const Eigen::Vector3d eye =
      centre + 2.0 * diagonal * Eigen::Vector3d(0.3, 0.4, 0.866).normalized();
  const double tolerance = 1e-9 * diagonal;
  auto rayEnd = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - eye;
    return Eigen::Vector3d(eye + d * ((d.norm() + diagonal) / d.norm()));
  };

  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(data);
  Stopwatch clock;
  locator->BuildLocator();
  run.locatorBuildMs = clock.ms();
  vtkNew<vtkGenericCell> cell;
  std::vector<Eigen::Vector3d> firstEnds;
  std::vector<vtkIdType> firstCells;
  for (int rep = 0; rep < options.repeat; ++rep) {
    const auto samples = randomSurfacePoints(data, options.picks, options.seed + 1000u * rep);
    std::vector<double> ms;
    for (const SurfaceSample& s : samples) {
      const Eigen::Vector3d end = rayEnd(s.point);
      double t = 0, x[3], pcoords[3];
      int subId = 0;
      vtkIdType cellId = -1;
      clock.restart();
      const bool picked = locator->IntersectWithLine(eye.data(), end.data(), tolerance, t, x,
                                                     pcoords, subId, cellId, cell) != 0;
      ms.push_back(clock.ms());
      countPicks(run, picked, cellId, s.cell);
      if (rep == 0 && static_cast<int>(firstEnds.size()) < options.brutePicks) {
        firstEnds.push_back(end);
        firstCells.push_back(picked ? cellId : -1);
      }
    }
    run.locatorMedians.push_back(median(ms));
  }
  for (size_t i = 0; i < firstEnds.size(); ++i) {
    clock.restart();
    double best = std::numeric_limits<double>::infinity();
    vtkIdType bestCell = -1;
    for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
      data->GetCell(c, cell);
      double t = 0, x[3], pcoords[3];
      int subId = 0;
      if (cell->IntersectWithLine(eye.data(), firstEnds[i].data(), tolerance, t, x, pcoords,
                                  subId) &&
          t < best) {
        best = t;
        bestCell = c;
      }
    }
    run.bruteMs.push_back(clock.ms());
    if (bestCell == firstCells[i]) ++run.bruteAgrees;
  }
  return run;
}

}  // namespace

PickRun runPickBench(vtkPolyData* data, const PickOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const bool haveDisplay = display != nullptr && *display != '\0';
  if (options.render && haveDisplay) return pickRendered(data, options);
  return pickRayCast(data, options);
}

}  // namespace meshwire::cli
