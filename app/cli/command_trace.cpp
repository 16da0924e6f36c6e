// `meshwire-cli trace MESH --seeds A,B,...`: geometric wrapping (paper 3.4.2: scissors,
// livewire, livelane), spline post-processing (3.4.3), VTP export and region cut-out.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli_support.h"
#include "core/feature/feature_tracer.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/errors.h"
#include "core/mesh/surface_point.h"
#include "core/region/feature_region.h"
#include "snap_args.h"
#include "vtkfilters/feature_export.h"
#include "vtkfilters/region_export.h"
#include "vtkfilters/traced_feature_export.h"

namespace meshwire::cli {
namespace {

struct TraceArgs {
  std::string path;
  std::vector<std::string> seedGroups;
  std::vector<std::string> seedPointGroups;
  std::string refine = "feature";
  std::string retrace = "auto";
  std::string cursor;
  std::string method = "livewire";
  bool closed = false;
  bool snap = false;
  bool snapKeepSign = false;
  SnapArgs snapArgs;
  std::string smooth = "none";
  std::optional<double> sampleSpacing;
  std::string out;
  std::string meshOut;
  std::string regionOut;
  std::optional<long long> inside;
  FieldArgs fields;
};

std::vector<long long> parseIds(const std::string& text, const std::string& option) {
  std::vector<long long> ids;
  std::stringstream stream(text);
  std::string token;
  while (std::getline(stream, token, ',')) {
    try {
      size_t used = 0;
      ids.push_back(std::stoll(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      throw CliError(kUsage, option + ": '" + token + "' is not a vertex id");
    }
  }
  return ids;
}

// --seed-points as core parses it; a bad token is a usage error naming it.
std::vector<core::SurfacePoint> parseSeedPoints(const core::Mesh& mesh, const std::string& text) {
  try {
    return core::parseSurfacePoints(mesh, text);
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, std::string("--seed-points: ") + e.what());
  }
}

nlohmann::json refinedJson(const core::RefinedCurve& curve) {
  nlohmann::json points = nlohmann::json::array();
  for (const core::SurfacePoint& p : curve.points)
    points.push_back({{"triangle", p.triangle},
                      {"barycentric", {p.barycentric[0], p.barycentric[1], p.barycentric[2]}},
                      {"position", {p.position.x(), p.position.y(), p.position.z()}}});
  return points;
}

nlohmann::json featureJson(const core::LoadedMesh& loaded, const core::TracedFeature& feature) {
  nlohmann::json out = {{"vertex_path", toFileIds(loaded, feature.trace.vertexPath)},
                        {"length", feature.trace.length},
                        {"seeds", toFileIds(loaded, feature.trace.seeds)},
                        {"auto_seeds", toFileIds(loaded, feature.trace.autoSeeds)},
                        {"closed", feature.trace.closed},
                        {"method", core::toString(feature.method)}};
  // Where no simple route existed (a dead end, a strip too narrow) the repeat is reported.
  if (!feature.trace.repeatedVertices.empty())
    out["repeated_vertices"] = toFileIds(loaded, feature.trace.repeatedVertices);
  if (!feature.snappedFrom.empty()) out["snapped_from"] = toFileIds(loaded, feature.snappedFrom);
  if (feature.refined) {
    out["refined_length"] = feature.refined->length;
    out["refined_cost"] = feature.refined->cost;
    out["edge_path_cost"] = feature.refined->edgePathCost;
    out["refined_points"] = refinedJson(*feature.refined);
  }
  if (feature.smoothed) {
    out["smoothed_length"] = feature.smoothed->length;
    out["smoothed_points"] = feature.smoothed->points.size();
  }
  out["timings_ms"] = {{"trace", feature.traceMs}, {"smooth", feature.smoothMs}};
  if (feature.refined) out["timings_ms"]["refine"] = feature.refineMs;
  return out;
}

nlohmann::json runTrace(const TraceArgs& args) {
  core::FeatureRequest request;
  const core::FieldOptions fieldOptions = args.fields.toOptions();
  try {
    request.method = core::parseWrapMethod(args.method);
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, e.what());
  }
  const auto smoothMode = core::parseSmoothMode(args.smooth);
  if (!smoothMode) throw CliError(kUsage, "--smooth must be none, bspline or seed-spline");
  request.smooth.mode = *smoothMode;
  if (args.sampleSpacing && !(*args.sampleSpacing > 0))
    throw CliError(kUsage, "--sample-spacing must be positive");
  request.smooth.sampleSpacing = args.sampleSpacing;
  request.closed = args.closed;
  request.snap = args.snap;
  request.snapOptions = args.snapArgs.toOptions();
  request.snapOptions.keepFeatureSign = args.snapKeepSign;
  try {
    request.refine.mode = core::parseRefineMode(args.refine);
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, e.what());
  }
  request.cost = fieldOptions.cost;
  try {
    request.retrace.mode = core::parseRetraceMode(args.retrace);
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, std::string("--retrace: ") + e.what());
  }
  if (!args.cursor.empty()) {
    if (request.method != core::WrapMethod::Livelane)
      throw CliError(kUsage, "--cursor is for --method livelane");
    if (!args.seedGroups.empty() || !args.seedPointGroups.empty())
      throw CliError(kUsage, "give either --cursor or --seeds");
  } else if (args.seedGroups.empty() && args.seedPointGroups.empty()) {
    throw CliError(kUsage, "trace needs --seeds A,B[,C...] (or --cursor for livelane)");
  }
  if (!args.regionOut.empty() && !args.inside)
    throw CliError(kUsage, "--region-out needs --inside V");
  if (args.inside && args.regionOut.empty()) throw CliError(kUsage, "--inside needs --region-out");

  Stopwatch clock;
  const core::LoadedMesh loaded = loadMesh(args.path);
  const double loadMs = clock.ms();
  std::vector<std::vector<core::VertexId>> groups;
  if (!args.cursor.empty()) {
    groups.push_back(toVertices(loaded, parseIds(args.cursor, "--cursor"), "--cursor vertex"));
    request.cursorMode = true;
  }
  for (const std::string& group : args.seedGroups)
    groups.push_back(toVertices(loaded, parseIds(group, "--seeds"), "--seeds vertex"));
  // Surface-point groups follow the vertex groups; with --refine none a point is its triangle's
  // nearest corner, as before refinement existed.
  std::vector<std::vector<core::SurfacePoint>> pointGroups;
  for (const std::string& group : args.seedPointGroups) {
    pointGroups.push_back(parseSeedPoints(loaded.mesh, group));
    std::vector<core::VertexId> corners;
    for (const auto& p : pointGroups.back()) corners.push_back(p.nearestCorner(loaded.mesh));
    groups.push_back(std::move(corners));
  }
  const size_t firstPointGroup = groups.size() - pointGroups.size();
  for (const auto& group : groups) {
    if (group.size() < 2)
      throw CliError(kUsage, request.cursorMode ? "--cursor needs at least two vertices"
                                                : "--seeds needs at least two vertices");
    // A usage error rather than "no path": the ids themselves make the loop impossible.
    if (request.closed && std::all_of(group.begin(), group.end(),
                                      [&](core::VertexId v) { return v == group.front(); }))
      throw CliError(kUsage, "--closed needs at least two distinct vertices");
  }
  std::optional<core::VertexId> inside;
  if (args.inside) inside = toVertex(loaded, *args.inside, "--inside");
  request.windowRadius = args.fields.windowRadius(loaded.mesh);

  clock.restart();
  core::MeshFields fields(loaded.mesh, fieldOptions);
  if (fieldOptions.cost.colorWeight > 0.0) fields.setVertexColors(loaded.vertexColors);
  const core::FieldSet& set = fields.update();
  const double fieldsMs = clock.ms();

  core::FeatureTracer tracer(loaded.mesh, set, request);
  std::vector<core::TracedFeature> features;
  for (size_t g = 0; g < groups.size(); ++g) {
    core::TracedFeature feature =
        g >= firstPointGroup && request.refine.mode == core::RefineMode::Feature
            ? tracer.trace(pointGroups[g - firstPointGroup])
            : tracer.trace(groups[g]);
    if (!feature.trace.found) throw CliError(kNoPath, "no path: " + feature.trace.noPathReason);
    features.push_back(std::move(feature));
  }

  nlohmann::json out = {{"schema", 1}};
  if (features.size() == 1) {
    out.update(featureJson(loaded, features[0]));
  } else {
    out["features"] = nlohmann::json::array();
    for (const auto& feature : features) out["features"].push_back(featureJson(loaded, feature));
  }

  if (!args.regionOut.empty()) {
    if (features.size() != 1 || !features[0].trace.closed)
      throw CliError(kUsage, "--region-out needs exactly one closed feature (--closed)");
    // Refined (the default): cut along the refined closed curve; --refine none: the edge loop.
    const auto& refined = features[0].refined;
    const core::FeatureRegion region = core::featureRegion(
        loaded.mesh, features[0].trace.vertexPath, refined ? &refined->points : nullptr, *inside);
    if (!region.fallback.empty())
      std::cerr << "region: the cut along the refined curve failed (" << region.fallback
                << "); writing the edge-loop region\n";
    if (!region.ok()) throw CliError(kNoPath, "region: " + region.error);
    writeOutput(args.regionOut, [&] { vtk::writeRegion(args.regionOut, loaded, region); });
    out["region_triangles"] = region.triangleCount();
  }
  if (!args.out.empty()) {
    std::vector<vtk::ExportFeature> exports;
    for (const auto& feature : features) exports.push_back(vtk::toExportFeature(feature));
    const vtk::ExportParameters parameters = vtk::exportParameters(fieldOptions, request);
    writeOutput(args.out,
                [&] { vtk::writeFeatureExport(args.out, loaded, set, exports, parameters); });
  }
  if (!args.meshOut.empty()) {
    writeOutput(args.meshOut,
                [&] { vtk::writeMeshWithFields(args.meshOut, loaded, set, fieldOptions); });
  }
  out["timings_ms"]["load"] = loadMs;
  out["timings_ms"]["fields"] = fieldsMs;
  return out;
}

}  // namespace

void registerTrace(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("trace", "trace feature lines between seeds");
  auto args = std::make_shared<TraceArgs>();
  command->add_option("MESH", args->path, "mesh file")->required();
  command->add_option("--seeds", args->seedGroups, "A,B[,C...]: one feature per --seeds option");
  command->add_option(
      "--seed-points", args->seedPointGroups,
      "F:B1:B2,...: seeds on triangles (weights 1-B1-B2, B1, B2); one feature each");
  command->add_option("--refine", args->refine, "feature|none: refine the edge path off the graph")
      ->capture_default_str();
  command
      ->add_option("--retrace", args->retrace,
                   "auto|on|off: trace every segment again along the crease a profile fit "
                   "across it finds (auto: where the mesh reads noise, and on a noise-free "
                   "mesh where a run crosses triangles rather than mesh-edge creases)")
      ->capture_default_str();
  command->add_option("--cursor", args->cursor,
                      "livelane: V0,V1,...: first seed, then cursor vertices");
  command->add_option("--method", args->method, "scissors|livewire|livelane")
      ->capture_default_str();
  command->add_flag("--closed", args->closed, "close the feature into a loop");
  command->add_flag("--snap", args->snap,
                    "snap seeds and cursor vertices to the nearest feature first");
  command->add_flag("--snap-keep-sign", args->snapKeepSign,
                    "with --snap: every later seed keeps the first snapped seed's curvature sign");
  args->snapArgs.addTo(*command);
  command->add_option("--smooth", args->smooth, "none|bspline|seed-spline")->capture_default_str();
  command->add_option("--sample-spacing", args->sampleSpacing,
                      "spacing of smoothed samples (model units)");
  command->add_option("-o,--output", args->out, "write the feature lines as VTP");
  command->add_option("--mesh-out", args->meshOut, "write the mesh with its fields as VTP");
  command->add_option("--region-out", args->regionOut,
                      "write the triangles inside a closed feature");
  command->add_option("--inside", args->inside,
                      "a vertex on the region's side (with --region-out)");
  args->fields.addTo(*command);
  command->callback([&runner, args] { runner = [args] { return runTrace(*args); }; });
}

}  // namespace meshwire::cli
