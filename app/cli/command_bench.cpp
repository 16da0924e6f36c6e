// `meshwire-cli bench MESH`: times every stage of the pipeline (paper 3.2-3.4: fields, wrapping,
// snapping, picking) against its VTK/Boost anchor in the same process (docs/benchmarks.md).
#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>

#include "app/cli_common/sibling_executable.h"
#include "bench_anchors.h"
#include "bench_stats.h"
#include "cli_support.h"
#include "core/fields/mesh_fields.h"
#include "core/io/file_checks.h"
#include "core/mesh/parallel_for.h"
#include "core/refine/path_refiner.h"
#include "core/sample/painted_stroke.h"
#include "core/wrap/live_path.h"
#include "core/wrap/shortest_path_tree.h"
#include "core/wrap/snapping.h"
#include "vtkfilters/polydata_convert.h"

namespace meshwire::cli {
namespace {

struct BenchArgs {
  std::string path;
  FieldArgs fields;
  int repeat = 5;
  uint32_t seed = 1;
  int snaps = 1000;
  int picks = 200;
  int brutePicks = 3;
  int minMoves = 200;
  bool noRender = false;
  bool noTrace = false;
  // A generated painted stroke (core/sample/painted_stroke.h): a `fields_colors` row, the
  // fields with the colour term on, beside the same run's vtkCurvatures.
  bool colors = false;
  // Hidden: files timed by the load rows (`info` as a whole process against VTK's reader).
  std::vector<std::string> loadFiles;
  bool loadOnly = false;  // hidden: only the load rows (quick checks of a reader change)
  // Hidden: the benchmark mesh generator of scripts/bench.
  std::optional<int> subdivide;
  std::string write;
};

// Per-repetition values of every figure, kept in the JSON so the medians can be checked.
struct Samples {
  nlohmann::json runs = nlohmann::json::object();
  double add(const std::string& key, const std::vector<double>& values) {
    runs[key] = values;
    return median(values);
  }
};

// The cursor walk of the CLI contract: far-apart a and b (from a seeded random vertex, the
// Euclidean-farthest vertex of its component, then the farthest from that), the length-only
// path between them, walked back and forth until it has at least `minMoves` steps.
struct Walk {
  core::VertexId a = -1, b = -1;
  std::vector<core::VertexId> path;    // a .. b
  std::vector<core::VertexId> cursor;  // a, then one vertex a step
  double length = 0.0;
  float lengthDistance = 0.0f;
};

std::vector<float> lengthWeights(const core::Mesh& mesh) {
  // By vertex, not by edge: the mesh derives an edge's source by binary search.
  std::vector<float> w(static_cast<size_t>(mesh.directedEdgeCount()));
  for (core::VertexId u = 0; u < mesh.vertexCount(); ++u)
    for (core::EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e)
      w[e] = static_cast<float>((mesh.point(mesh.edgeTarget(e)) - mesh.point(u)).norm());
  return w;
}

core::VertexId farthestInComponent(const core::Mesh& mesh, core::VertexId from) {
  core::VertexId best = from;
  double bestDistance = -1.0;
  for (core::VertexId v = 0; v < mesh.vertexCount(); ++v) {
    if (mesh.componentOf(v) != mesh.componentOf(from)) continue;
    const double d = (mesh.point(v) - mesh.point(from)).squaredNorm();
    if (d > bestDistance) bestDistance = d, best = v;
  }
  return best;
}

Walk chooseWalk(const core::Mesh& mesh, std::span<const float> lengths, uint32_t seed,
                int minMoves) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<core::VertexId> any(0, mesh.vertexCount() - 1);
  core::VertexId r = any(rng);
  for (int tries = 0; mesh.isIsolatedVertex(r) && tries < 1000; ++tries) r = any(rng);
  if (mesh.isIsolatedVertex(r)) throw CliError(kBadMesh, "bench: no vertex with an edge found");
  Walk walk;
  walk.a = farthestInComponent(mesh, r);
  walk.b = farthestInComponent(mesh, walk.a);
  core::ShortestPathTree tree(mesh);
  tree.reset(lengths, walk.a);
  tree.growUntilSettled(walk.b);
  walk.path = tree.pathTo(walk.b);
  walk.lengthDistance = tree.distance(walk.b);
  walk.length = core::pathLength(mesh, walk.path);
  if (walk.path.size() < 2) throw CliError(kBadMesh, "bench: the cursor walk has no edge");
  walk.cursor = walk.path;
  bool backwards = true;
  while (static_cast<int>(walk.cursor.size()) < minMoves + 1) {
    if (backwards)
      walk.cursor.insert(walk.cursor.end(), walk.path.rbegin() + 1, walk.path.rend());
    else
      walk.cursor.insert(walk.cursor.end(), walk.path.begin() + 1, walk.path.end());
    backwards = !backwards;
  }
  return walk;
}

// Times every hover of one walk with a fresh LivePath; returns the per-hover ms.
std::vector<double> timeWalk(const core::Mesh& mesh, std::span<const float> weights,
                             const core::LivePathOptions& options, const Walk& walk, int& failures,
                             size_t& autoSeeds) {
  core::LivePath live(mesh, weights, options);
  live.start(walk.cursor.front());
  std::vector<double> ms;
  ms.reserve(walk.cursor.size());
  Stopwatch clock;
  for (size_t i = 1; i < walk.cursor.size(); ++i) {
    clock.restart();
    const bool found = live.hover(walk.cursor[i]).has_value();
    ms.push_back(clock.ms());
    if (!found) ++failures;
  }
  autoSeeds = live.seeds().size() - 1;
  return ms;
}

double maxRelativeDifference(std::span<const float> core, std::span<const double> other,
                             double scale) {
  double worst = 0.0;
  for (size_t v = 0; v < core.size() && v < other.size(); ++v) {
    if (!std::isfinite(core[v]) || other[v] < 0 || other[v] > 1e300) continue;
    worst = std::max(worst, std::abs(core[v] - other[v]) / std::max(other[v], scale));
  }
  return worst;
}

nlohmann::json runGenerator(const BenchArgs& args) {
  if (*args.subdivide < 0 || *args.subdivide > 6) throw CliError(kUsage, "--subdivide takes 0..6");
  if (args.write.empty()) throw CliError(kUsage, "--subdivide needs --write OUT.vtp");
  Stopwatch clock;
  vtkSmartPointer<vtkPolyData> data;
  {
    const core::LoadedMesh loaded = loadMesh(args.path);
    data = vtk::toPolyData(loaded.mesh);
  }
  const double loadMs = clock.ms();
  clock.restart();
  if (*args.subdivide > 0) {
    vtkNew<vtkLoopSubdivisionFilter> loop;
    loop->SetInputData(data);
    loop->SetNumberOfSubdivisions(*args.subdivide);
    loop->Update();
    data = loop->GetOutput();
  }
  const double subdivideMs = clock.ms();
  clock.restart();
  writeOutput(args.write, [&] {
    // The load rows time each format a scanner writes: binary PLY and STL beside the VTP.
    const std::string ext = core::io::lowerExtension(args.write);
    if (ext == ".ply") {
      vtkNew<vtkPLYWriter> writer;
      writer->SetFileName(args.write.c_str());
      writer->SetInputData(data);
      writer->SetFileTypeToBinary();
      if (writer->Write() != 1) throw std::runtime_error("vtkPLYWriter failed");
    } else if (ext == ".stl") {
      vtkNew<vtkSTLWriter> writer;
      writer->SetFileName(args.write.c_str());
      writer->SetInputData(data);
      writer->SetFileTypeToBinary();
      if (writer->Write() != 1) throw std::runtime_error("vtkSTLWriter failed");
    } else {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetFileName(args.write.c_str());
      writer->SetInputData(data);
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      writer->SetCompressorTypeToNone();  // the bench times loading, not decompression
      writer->SetHeaderTypeToUInt64();
      if (writer->Write() != 1) throw std::runtime_error("vtkXMLPolyDataWriter failed");
    }
  });
  return {{"schema", 1},
          {"vertices", data->GetNumberOfPoints()},
          {"triangles", data->GetNumberOfPolys()},
          {"subdivisions", *args.subdivide},
          {"written", args.write},
          {"timings_ms", {{"load", loadMs}, {"subdivide", subdivideMs}, {"write", clock.ms()}}}};
}

// The meshwire-cli users run (the launcher, app/cli_launcher), beside this binary or in its
// install: the rows below time whole processes of it, launcher start and any exec included.
std::string userCli() {
  const std::vector<std::string> candidates = launcherExecutableCandidates();
  const std::string path = firstExecutable(candidates);
  if (path.empty()) {
    std::string looked;
    for (const std::string& c : candidates) looked += (looked.empty() ? "" : " and ") + c;
    throw CliError(1, "bench: cannot find meshwire-cli to time (looked for " + looked + ")");
  }
  return path;
}

// Load rows: `meshwire-cli info FILE` as a whole process (the helper spawns it) against VTK's
// reader alone in this process, alternated so both see the same machine. In-process VTK
// readers raise this process's peak, so they run after the core peak was taken.
nlohmann::json runLoadRows(const BenchArgs& args, ChildSpawner& spawner, Samples& samples, int n) {
  nlohmann::json loadRows = nlohmann::json::array();
  const std::string cli = args.loadFiles.empty() ? "" : userCli();
  for (const std::string& file : args.loadFiles) {
    std::vector<double> info, reader;
    VtkReaderRun anchor;
    for (int i = 0; i < n; ++i) {
      warmPageCache(file);  // both timed reads start from a warm cache, as the issue measures
      const ChildRun run = spawner.run({cli, "info", file});
      if (run.exitCode != 0)
        throw CliError(
            1, "bench: meshwire-cli info " + file + " exited with " + std::to_string(run.exitCode));
      info.push_back(run.wallMs);
      warmPageCache(file);
      anchor = timeVtkReader(file);
      reader.push_back(anchor.ms);
    }
    const std::string key = "load_" + core::io::lowerExtension(file).substr(1);
    nlohmann::json row = {{"file", file},
                          {"format", core::io::lowerExtension(file).substr(1)},
                          {"info_process_ms", samples.add(key + "_info", info)},
                          {"anchor", anchor.anchor},
                          {"anchor_ms", samples.add(key + "_" + anchor.anchor, reader)},
                          {"anchor_points", anchor.points}};
    row["ratio"] = row["anchor_ms"].get<double>() > 0
                       ? row["info_process_ms"].get<double>() / row["anchor_ms"].get<double>()
                       : 0.0;
    loadRows.push_back(row);
  }
  return loadRows;
}

nlohmann::json runBench(const BenchArgs& args) {
  if (args.subdivide || !args.write.empty()) {
    if (!args.subdivide) throw CliError(kUsage, "--write needs --subdivide N");
    return runGenerator(args);
  }
  if (args.repeat < 1) throw CliError(kUsage, "--repeat must be at least 1");
  if (args.snaps < 1 || args.picks < 1 || args.brutePicks < 0 || args.minMoves < 1)
    throw CliError(kUsage, "--snaps, --picks and --min-moves must be positive");
  const core::FieldOptions fieldOptions = args.fields.toOptions();
  // Forked while this process holds no mesh, so the trace's peak is its own.
  std::optional<ChildSpawner> spawner;
  if (!args.noTrace || !args.loadFiles.empty()) spawner.emplace();
  if (args.loadOnly) {
    if (args.loadFiles.empty()) throw CliError(kUsage, "--load-only needs --load-files");
    Samples samples;
    const nlohmann::json rows = runLoadRows(args, *spawner, samples, args.repeat);
    return {{"schema", 1}, {"load_formats", rows}, {"runs_ms", samples.runs}};
  }

  const int64_t baselineRss = currentRssBytes();
  Samples samples;
  nlohmann::json timings, anchors, ratios, memory, checks;
  const int n = args.repeat;

  // Load: one mesh alive at a time, so the peak is that of a single load.
  std::optional<core::LoadedMesh> loaded;
  std::vector<double> ms;
  for (int i = 0; i < n; ++i) {
    loaded.reset();
    Stopwatch clock;
    loaded.emplace(loadMesh(args.path));
    ms.push_back(clock.ms());
  }
  timings["load"] = samples.add("load", ms);
  const core::Mesh& mesh = loaded->mesh;
  memory["after_load_rss_bytes"] = currentRssBytes();

  // Fields with the default options (AC normal + blur + cost); one MeshFields alive at a time.
  std::optional<core::MeshFields> fields;
  ms.clear();
  for (int i = 0; i < n; ++i) {
    fields.reset();
    Stopwatch clock;
    fields.emplace(mesh, fieldOptions);
    if (fieldOptions.cost.colorWeight > 0.0) fields->setVertexColors(loaded->vertexColors);
    fields->update();
    ms.push_back(clock.ms());
  }
  timings["fields"] = samples.add("fields", ms);
  // The colour term at the given weight (1 if none), on the mesh's own stroke.
  core::FieldOptions colorOptions = fieldOptions;
  if (!(colorOptions.cost.colorWeight > 0.0)) colorOptions.cost.colorWeight = 1.0;
  const std::vector<std::array<uint8_t, 3>> stroke =
      args.colors ? core::paintPlaneStroke(mesh, args.seed) : std::vector<std::array<uint8_t, 3>>{};
  if (args.colors) {
    ms.clear();
    for (int i = 0; i < n; ++i) {
      fields.reset();
      Stopwatch clock;
      fields.emplace(mesh, colorOptions);
      fields->setVertexColors(stroke);
      fields->update();
      ms.push_back(clock.ms());
    }
    timings["fields_colors"] = samples.add("fields_colors", ms);
    fields.reset();
    fields.emplace(mesh, fieldOptions);
    if (fieldOptions.cost.colorWeight > 0.0) fields->setVertexColors(loaded->vertexColors);
  }
  const core::FieldSet& set = fields->update();
  const std::span<const float> weights(set.weight);

  const std::vector<float> lengths = lengthWeights(mesh);
  const Walk walk = chooseWalk(mesh, lengths, args.seed, args.minMoves);

  // Full shortest-path tree from the walk's first vertex (the trees allocate once, as the GUI's).
  core::ShortestPathTree tree(mesh);
  ms.clear();
  for (int i = 0; i < n; ++i) {
    Stopwatch clock;
    tree.reset(weights, walk.a);
    tree.growAll();
    ms.push_back(clock.ms());
  }
  timings["full_tree"] = samples.add("full_tree", ms);

  // Livewire on-the-fly hovers and livelane updates along the walk.
  auto walkFigures = [&](core::LivePathOptions options, const std::string& key) {
    std::vector<double> medians, p90s, maxima, totals;
    int failures = 0;
    size_t autoSeeds = 0;
    for (int i = 0; i < n; ++i) {
      const std::vector<double> hovers =
          timeWalk(mesh, weights, options, walk, failures, autoSeeds);
      medians.push_back(median(hovers));
      p90s.push_back(quantile(hovers, 0.9));
      maxima.push_back(quantile(hovers, 1.0));
      totals.push_back(std::accumulate(hovers.begin(), hovers.end(), 0.0));
    }
    timings[key + "_median"] = samples.add(key + "_median", medians);
    timings[key + "_p90"] = samples.add(key + "_p90", p90s);
    timings[key + "_max"] = samples.add(key + "_max", maxima);
    // The whole walk: the stage's work, whose growth with n is what n log n bounds (the
    // median hover changes regime: on small meshes most moves need no growth at all).
    timings[key + "_walk_total"] = samples.add(key + "_walk_total", totals);
    checks[key + "_no_path"] = failures / n;
    checks[key + "_auto_seeds"] = autoSeeds;
  };
  core::LivePathOptions livewire;
  livewire.method = core::WrapMethod::Livewire;
  walkFigures(livewire, "livewire_hover");
  core::LivePathOptions livelane;
  livelane.method = core::WrapMethod::Livelane;
  livelane.window = args.fields.windowRadius(mesh);
  walkFigures(livelane, "livelane_update");

  // Snapping from random vertices.
  std::vector<double> snapMedians, snapMoves;
  for (int i = 0; i < n; ++i) {
    std::mt19937 rng(args.seed + 7919u * static_cast<uint32_t>(i));
    std::uniform_int_distribution<core::VertexId> any(0, mesh.vertexCount() - 1);
    std::vector<double> snaps;
    double moves = 0;
    for (int k = 0; k < args.snaps; ++k) {
      const core::VertexId start = any(rng);
      Stopwatch clock;
      const core::SnapResult result = core::snapVertex(mesh, set, start);
      snaps.push_back(clock.ms());
      moves += result.moves;
    }
    snapMedians.push_back(median(snaps));
    snapMoves.push_back(moves / args.snaps);
  }
  timings["snap_median"] = samples.add("snap_median", snapMedians);
  checks["snap_mean_moves"] = median(snapMoves);

  // Refinement (ALGORITHMS.md section 8) of the first 200 edges of the walk's path with the
  // default density: local work, so its time must not grow with the mesh.
  {
    const size_t count = std::min<size_t>(walk.path.size(), 201);
    const std::vector<core::VertexId> first(walk.path.begin(), walk.path.begin() + count);
    const auto density = core::makeCostDensity(mesh, set, fieldOptions.cost);
    core::PathRefiner refiner(mesh, *density);
    std::vector<double> refineMs;
    double gain = 0.0;
    for (int i = 0; i < n; ++i) {
      Stopwatch clock;
      const core::RefinedCurve curve =
          refiner.refine(first, core::SurfacePoint::atVertex(mesh, first.front()),
                         core::SurfacePoint::atVertex(mesh, first.back()));
      refineMs.push_back(clock.ms());
      gain = curve.edgePathCost > 0 ? curve.cost / curve.edgePathCost : 1.0;
    }
    timings["refine_200_edges"] = samples.add("refine_200_edges", refineMs);
    checks["refine_edges"] = count - 1;
    checks["refine_cost_over_edge_path"] = gain;
  }

  // Memory of the core part: the whole process so far (loading included), no VTK copy yet.
  const int64_t corePeak = peakRssBytes();
  memory["baseline_rss_bytes"] = baselineRss;
  memory["core_peak_rss_bytes"] = corePeak;
  memory["core_attributable_bytes_per_vertex"] =
      static_cast<double>(corePeak - baselineRss) / mesh.vertexCount();

  nlohmann::json out = {{"schema", 1},
                        {"mesh", args.path},
                        {"vertices", mesh.vertexCount()},
                        {"triangles", mesh.triangleCount()},
                        {"repeat", n},
                        {"threads", core::workerCount()},
                        {"peak_rss_bytes", corePeak},
                        {"bytes_per_vertex", static_cast<double>(corePeak) / mesh.vertexCount()}};
  out["walk"] = {{"start", loaded->toFileId(walk.a)},
                 {"end", loaded->toFileId(walk.b)},
                 {"path_vertices", walk.path.size()},
                 {"cursor_moves", walk.cursor.size() - 1},
                 {"length", walk.length},
                 {"livelane_window", *livelane.window}};

  // The whole process of `meshwire-cli trace --method scissors` between the walk's ends, as a
  // user runs it: the launcher, which execs meshwire-cli-full (the same process, so wait4's
  // peak is the trace's).
  if (spawner && !args.noTrace) {
    const ChildRun trace =
        spawner->run({userCli(), "trace", args.path, "--method", "scissors", "--seeds",
                      std::to_string(loaded->toFileId(walk.a)) + "," +
                          std::to_string(loaded->toFileId(walk.b))});
    if (trace.exitCode != 0)
      throw CliError(1, "bench: meshwire-cli trace exited with " + std::to_string(trace.exitCode));
    out["trace_scissors_peak_rss_bytes"] = trace.maxRssBytes;
    out["trace_scissors_bytes_per_vertex"] =
        static_cast<double>(trace.maxRssBytes) / mesh.vertexCount();
    timings["trace_scissors_wall"] = trace.wallMs;
    memory["trace_spawner_rss_bytes"] = spawner->helperRssBytes();
  }

  const nlohmann::json loadRows =
      spawner ? runLoadRows(args, *spawner, samples, n) : nlohmann::json::array();
  spawner.reset();

  // Anchors. From here on the peak is the anchors' (the mesh and fields stay resident).
  const bool peakReset = resetPeakRss();
  std::vector<float> coreDistances(static_cast<size_t>(mesh.vertexCount()));
  for (core::VertexId v = 0; v < mesh.vertexCount(); ++v) coreDistances[v] = tree.distance(v);
  {
    BoostGraph graph(mesh);
    std::vector<float> boostDistances;
    ms.clear();
    for (int i = 0; i < n; ++i) ms.push_back(graph.timeFullTree(weights, walk.a, boostDistances));
    anchors["boost_dijkstra_full"] = samples.add("boost_dijkstra_full", ms);
    double worst = 0.0;
    for (size_t v = 0; v < coreDistances.size(); ++v)
      if (std::isfinite(coreDistances[v]))
        worst = std::max(worst, std::abs(double(coreDistances[v]) - boostDistances[v]) /
                                    std::max<double>(boostDistances[v], set.maxCost));
    checks["boost_vs_core_distance_max_rel_diff"] = worst;
  }
  {
    Stopwatch clock;
    vtkSmartPointer<vtkPolyData> data = vtk::toPolyData(mesh);
    timings["vtk_copy"] = clock.ms();
    // The target ratios pair each anchor run with a core run just before it: this machine's
    // speed drifts by a third over the tens of seconds between a stage's own runs and its
    // anchor's, and a ratio of medians taken that far apart measured the drift. The core run
    // timed is the second of two, warm as the anchor's runs are warm from each other.
    std::vector<double> fieldsBeside, colorsBeside;
    auto timeFields = [&](const core::FieldOptions& options,
                          const std::vector<std::array<uint8_t, 3>>& colors) {
      core::MeshFields paired(mesh, options);
      if (options.cost.colorWeight > 0.0) paired.setVertexColors(colors);
      Stopwatch clock;
      paired.update();
      return clock.ms();
    };
    ms.clear();
    for (int i = 0; i < n; ++i) {
      timeFields(fieldOptions, loaded->vertexColors);
      fieldsBeside.push_back(timeFields(fieldOptions, loaded->vertexColors));
      if (args.colors) {
        timeFields(colorOptions, stroke);
        colorsBeside.push_back(timeFields(colorOptions, stroke));
      }
      ms.push_back(timeVtkCurvatures(data, true));
    }
    anchors["vtkCurvatures_mean"] = samples.add("vtkCurvatures_mean", ms);
    timings["fields_beside_vtk"] = samples.add("fields_beside_vtk", fieldsBeside);
    if (args.colors)
      timings["fields_colors_beside_vtk"] = samples.add("fields_colors_beside_vtk", colorsBeside);
    ms.clear();
    std::vector<double> fieldsBesideGauss;
    for (int i = 0; i < n; ++i) {
      timeFields(fieldOptions, loaded->vertexColors);
      fieldsBesideGauss.push_back(timeFields(fieldOptions, loaded->vertexColors));
      ms.push_back(timeVtkCurvatures(data, false));
    }
    anchors["vtkCurvatures_gauss"] = samples.add("vtkCurvatures_gauss", ms);
    timings["fields_beside_gauss"] = samples.add("fields_beside_gauss", fieldsBesideGauss);

    // VTK weighs edges by length: compare its tree with the core's length-only tree.
    std::vector<double> cold, warm, pointToPoint, treeBeside;
    const int coldRuns = std::min(n, 3);  // each cold run rebuilds VTK's std::map adjacency
    double vtkPathLength = 0.0;
    for (int i = 0; i < coldRuns; ++i) {
      const bool first = i == 0;
      for (int warmUp = 0; warmUp < 2; ++warmUp) {  // VTK's warm run follows its cold one
        Stopwatch clock;
        tree.reset(weights, walk.a);
        tree.growAll();
        if (warmUp == 1) treeBeside.push_back(clock.ms());
      }
      VtkDijkstraRun run = runVtkDijkstra(data, walk.a, walk.b, first);
      cold.push_back(run.fullColdMs);
      warm.push_back(run.fullWarmMs);
      pointToPoint.push_back(run.pointToPointMs);
      vtkPathLength = run.pathLength;
      if (first) {
        core::ShortestPathTree lengthTree(mesh);
        lengthTree.reset(lengths, walk.a);
        lengthTree.growAll();
        std::vector<float> d(static_cast<size_t>(mesh.vertexCount()));
        for (core::VertexId v = 0; v < mesh.vertexCount(); ++v) d[v] = lengthTree.distance(v);
        checks["vtk_vs_core_length_tree_max_rel_diff"] =
            maxRelativeDifference(d, run.distances, mesh.meanEdgeLength());
      }
    }
    anchors["vtkDijkstra_full"] = samples.add("vtkDijkstra_full", warm);
    timings["full_tree_beside_vtk"] = samples.add("full_tree_beside_vtk", treeBeside);
    anchors["vtkDijkstra_full_cold"] = samples.add("vtkDijkstra_full_cold", cold);
    anchors["vtkDijkstra_point_to_point"] = samples.add("vtkDijkstra_point_to_point", pointToPoint);
    checks["vtk_point_to_point_length"] = vtkPathLength;
    checks["core_length_path_length"] = walk.length;

    PickOptions pickOptions;
    pickOptions.picks = args.picks;
    pickOptions.repeat = n;
    pickOptions.brutePicks = args.brutePicks;
    pickOptions.seed = args.seed;
    pickOptions.render = !args.noRender;
    const PickRun pick = runPickBench(data, pickOptions);
    timings["pick_median"] = samples.add("pick_median", pick.locatorMedians);
    timings["pick_locator_build"] = pick.locatorBuildMs;
    timings["first_render"] = pick.firstRenderMs;
    if (!pick.bruteMs.empty())
      anchors["pick_bruteforce"] = samples.add("pick_bruteforce", pick.bruteMs);
    out["pick_mode"] = pick.mode;
    checks["picks_hit"] = pick.picked;
    checks["picks_total"] = pick.total;
    checks["picks_on_target_cell"] = pick.sameCellAsTarget;
    checks["bruteforce_picks_agreeing"] = pick.bruteAgrees;
  }
  memory["anchors_peak_rss_bytes"] = peakReset ? peakRssBytes() : 0;
  memory["process_peak_rss_bytes"] = std::max<int64_t>(corePeak, peakRssBytes());
  memory["peak_reset_supported"] = peakReset;

  auto ratio = [&](const nlohmann::json& a, const nlohmann::json& b) {
    return b.get<double>() > 0 ? a.get<double>() / b.get<double>() : 0.0;
  };
  ratios["fields_vs_vtkCurvatures_mean"] =
      ratio(timings["fields_beside_vtk"], anchors["vtkCurvatures_mean"]);
  ratios["fields_vs_vtkCurvatures_gauss"] =
      ratio(timings["fields_beside_gauss"], anchors["vtkCurvatures_gauss"]);
  if (timings.contains("fields_colors"))
    ratios["fields_colors_vs_vtkCurvatures_mean"] =
        ratio(timings["fields_colors_beside_vtk"], anchors["vtkCurvatures_mean"]);
  ratios["full_tree_vs_vtkDijkstra"] =
      ratio(timings["full_tree_beside_vtk"], anchors["vtkDijkstra_full"]);
  ratios["full_tree_vs_vtkDijkstra_cold"] =
      ratio(timings["full_tree_beside_vtk"], anchors["vtkDijkstra_full_cold"]);
  ratios["full_tree_vs_boost"] = ratio(timings["full_tree"], anchors["boost_dijkstra_full"]);
  if (anchors.contains("pick_bruteforce"))
    ratios["pick_vs_bruteforce"] = ratio(timings["pick_median"], anchors["pick_bruteforce"]);

  out["timings_ms"] = timings;
  out["anchors_ms"] = anchors;
  out["ratios"] = ratios;
  out["memory"] = memory;
  out["checks"] = checks;
  out["load_formats"] = loadRows;
  out["runs_ms"] = samples.runs;
  return out;
}

}  // namespace

void registerBench(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("bench", "time every stage against its VTK/Boost anchor");
  auto args = std::make_shared<BenchArgs>();
  command->add_option("MESH", args->path, "mesh file")->required();
  command->add_option("--repeat", args->repeat, "repetitions; each figure is their median")
      ->capture_default_str();
  command->add_option("--seed", args->seed, "seed of the random walk ends, snaps and picks")
      ->capture_default_str();
  command->add_option("--snaps", args->snaps, "snaps per repetition")->capture_default_str();
  command->add_option("--picks", args->picks, "locator picks per repetition")
      ->capture_default_str();
  command->add_option("--brute-picks", args->brutePicks, "brute-force picks (once)")
      ->capture_default_str();
  command->add_option("--min-moves", args->minMoves, "cursor moves per walk at least")
      ->capture_default_str();
  command->add_flag("--no-render", args->noRender, "pick by ray casting even with a display");
  command->add_flag("--no-trace", args->noTrace, "skip the peak memory of a scissors trace");
  command->add_flag("--colors", args->colors,
                    "also time the fields with the colour term on a generated painted stroke");
  command->add_option("--load-files", args->loadFiles, "load rows: files timed against VTK")
      ->delimiter(',')
      ->group("");
  command->add_flag("--load-only", args->loadOnly, "only the load rows")->group("");
  // The mesh generator of scripts/bench: Loop-subdivide MESH N times and write a VTP.
  command->add_option("--subdivide", args->subdivide, "generator: Loop subdivisions")->group("");
  command->add_option("--write", args->write, "generator: output VTP")->group("");
  args->fields.addTo(*command);
  command->callback([&runner, args] { runner = [args] { return runBench(*args); }; });
}

}  // namespace meshwire::cli
