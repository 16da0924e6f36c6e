// `meshwire-cli measure MESH FEATURES.vtp`: per feature its length, seeds and, per point, arc
// length, position, AC and BAC (paper 3.2, read on the surface, with the options the export
// records unless the command line names them) and the turning angle.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "cli_support.h"
#include "core/fields/mesh_fields.h"
#include "core/measure/curve_measure.h"
#include "core/measure/measured_curve.h"
#include "core/mesh/errors.h"
#include "core/sample/atomic_file.h"
#include "core/smooth/closest_point.h"
#include "vtkfilters/feature_file.h"

namespace meshwire::cli {
namespace {

struct MeasureArgs {
  std::string mesh;
  std::string features;
  std::string csv;
  FieldArgs fields;
  std::set<std::string> given;  // field options named on the command line
};

// The options AC and BAC depend on, as the export's param.* spells them.
const char* const kFieldParameters[] = {"curvature", "blur", "blur-rings", "sigma", "sigma-table"};

// AC and BAC as the features were traced: the export's parameters, unless the command line
// names an option itself. Returns where the options came from.
std::string adoptExportFields(FieldArgs& fields, const std::map<std::string, std::string>& params,
                              const std::set<std::string>& given, const std::string& path) {
  int adopted = 0;
  for (const char* name : kFieldParameters) {
    const auto it = params.find(name);
    if (it == params.end() || given.count(std::string("--") + name)) continue;
    const std::string& value = it->second;
    try {
      const std::string option = name;
      if (option == "curvature") fields.curvature = value;
      if (option == "blur") fields.blur = value;
      if (option == "blur-rings") fields.blurRings = std::stoi(value);
      if (option == "sigma")
        fields.sigma = value == "table" ? std::nullopt : std::optional<double>(std::stod(value));
      if (option == "sigma-table") {
        std::vector<double> table;
        std::stringstream stream(value);
        for (std::string item; std::getline(stream, item, ',');) table.push_back(std::stod(item));
        fields.sigmaTable = table;
      }
    } catch (const std::exception&) {
      throw CliError(kBadMesh, path + ": param." + name + " '" + value + "' is not a valid value");
    }
    ++adopted;
  }
  return adopted == 0 ? "command line" : given.empty() ? "export" : "export and command line";
}

constexpr double kDegrees = 180.0 / std::numbers::pi;

struct Measured {
  const vtk::FeatureLine* line = nullptr;
  const vtk::FeatureLine* raw = nullptr;  // the feature's raw path, for its seeds
  std::vector<int64_t> meshVertex;        // file id or -1
  std::vector<double> arc, turning, ac, bac;
  bool closed = false;
  std::string located;  // how off-vertex points were put on the surface
};

nlohmann::json statsOf(const std::vector<double>& v) {
  if (v.empty()) return {{"min", 0.0}, {"max", 0.0}, {"mean", 0.0}};
  double sum = 0;
  for (double x : v) sum += x;
  return {{"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())},
          {"mean", sum / v.size()}};
}

const char* curveName(int kind) {
  return kind == 2 ? "refined" : kind == 0 ? "raw" : kind == 1 ? "smoothed" : "polyline";
}

const char* methodName(int method) {
  return method == 0 ? "scissors" : method == 1 ? "livewire" : method == 2 ? "livelane" : "unknown";
}

// Each feature's refined curve where the file has one, else its raw path; a VTP without the
// export's Kind array is measured line by line.
std::vector<Measured> chooseLines(const std::vector<vtk::FeatureLine>& lines) {
  std::map<int, Measured> byFeature;
  for (const auto& line : lines) {
    Measured& m = byFeature[line.featureId];
    if (line.kind == 0) m.raw = &line;
    const bool better = !m.line || (line.kind == 2 && m.line->kind != 2) ||
                        (line.kind == 0 && m.line->kind != 2 && m.line->kind != 0);
    if (line.kind != 1 && better) m.line = &line;
  }
  std::vector<Measured> out;
  for (auto& [id, m] : byFeature)
    if (m.line) out.push_back(std::move(m));
  return out;
}

void measureLine(Measured& m, const core::LoadedMesh& loaded, const core::FieldSet& fields,
                 const core::TriangleClosestPoint& locator, const std::string& path) {
  const vtk::FeatureLine& line = *m.line;
  const core::Mesh& mesh = loaded.mesh;
  const double slack = 1e-6 * std::max(1.0, mesh.bbox().diagonal());
  const size_t n = line.points.size();
  bool usedFaces = false, usedClosest = false;
  for (size_t i = 0; i < n; ++i) {
    core::SurfaceSample sample;
    const int64_t fileId = line.meshVertexId.empty() ? -1 : line.meshVertexId[i];
    if (fileId >= 0) {
      const auto v = loaded.toVertex(fileId);
      if (!v || (mesh.point(*v) - line.points[i]).norm() > slack)
        throw CliError(kBadMesh, path + ": feature " + std::to_string(line.featureId) + " point " +
                                     std::to_string(i) + " names vertex " + std::to_string(fileId) +
                                     ", which is not where this mesh has it (another mesh?)");
      sample.vertex = *v;
    } else if (!line.faceId.empty() && !line.barycentric.empty() && line.faceId[i] >= 0) {
      if (line.faceId[i] >= mesh.triangleCount())
        throw CliError(kBadMesh, path + ": point " + std::to_string(i) + " lies on triangle " +
                                     std::to_string(line.faceId[i]) + ", beyond the mesh's " +
                                     std::to_string(mesh.triangleCount()));
      sample.triangle = line.faceId[i];
      sample.barycentric = line.barycentric[i];
      usedFaces = true;
    } else {
      const core::ClosestPointResult hit = locator.query(line.points[i]);
      sample.triangle = hit.triangle;
      sample.barycentric = hit.barycentric;
      usedClosest = true;
    }
    m.meshVertex.push_back(sample.vertex >= 0 ? fileId : -1);
    m.ac.push_back(core::fieldAt(mesh, fields.ac, sample));
    m.bac.push_back(core::fieldAt(mesh, fields.bac, sample));
  }
  m.closed =
      line.closed >= 0 ? line.closed == 1 : n >= 3 && line.points.front() == line.points.back();
  m.arc = core::arcLengths(line.points);
  m.turning = core::turningAngles(line.points, m.closed);
  m.located = usedClosest ? "closest-point" : usedFaces ? "face-barycentric" : "vertices";
}

nlohmann::json featureJson(const Measured& m) {
  const vtk::FeatureLine& line = *m.line;
  const vtk::FeatureLine& seedsFrom = m.raw ? *m.raw : line;
  const int userSeeds =
      static_cast<int>(std::count(seedsFrom.isSeed.begin(), seedsFrom.isSeed.end(), 1));
  const int autoSeeds =
      static_cast<int>(std::count(seedsFrom.isSeed.begin(), seedsFrom.isSeed.end(), 2));
  std::vector<double> turningDeg;
  for (double a : m.turning) turningDeg.push_back(a * kDegrees);
  nlohmann::json positions = nlohmann::json::array();
  for (const core::Vec3& p : line.points) positions.push_back({p.x(), p.y(), p.z()});
  nlohmann::json out = {{"feature_id", line.featureId},
                        {"kind", line.kind},
                        {"curve", curveName(line.kind)},
                        {"closed", m.closed},
                        {"method", methodName(line.method)},
                        {"points", line.points.size()},
                        {"length", m.arc.empty() ? 0.0 : m.arc.back()},
                        {"seeds", userSeeds + autoSeeds},
                        {"user_seeds", userSeeds},
                        {"auto_seeds", autoSeeds},
                        {"surface", m.located},
                        {"total_turning_deg", core::totalTurning(m.turning, m.closed) * kDegrees},
                        {"ac", statsOf(m.ac)},
                        {"bac", statsOf(m.bac)}};
  out["per_point"] = {{"arc_length", m.arc}, {"position", positions}, {"mesh_vertex", m.meshVertex},
                      {"ac", m.ac},          {"bac", m.bac},          {"turning_deg", turningDeg}};
  return out;
}

void writeCsv(const std::string& path, const std::vector<Measured>& features) {
  std::vector<core::MeasuredCurve> curves;
  for (const Measured& m : features) {
    core::MeasuredCurve c;
    c.featureId = m.line->featureId;
    c.curve = curveName(m.line->kind);
    c.closed = m.closed;
    c.points = m.line->points;
    c.meshVertex = m.meshVertex;
    c.arc = m.arc;
    c.ac = m.ac;
    c.bac = m.bac;
    c.turning = m.turning;
    curves.push_back(std::move(c));
  }
  core::writeMeasurementCsv(path, curves);
}

nlohmann::json runMeasure(const MeasureArgs& args) {
  args.fields.toOptions();  // usage errors first, before any file is read
  const core::LoadedMesh loaded = loadMesh(args.mesh);
  vtk::FeatureFile file;
  try {
    file = vtk::readFeatureFile(args.features);
  } catch (const std::exception& e) {
    throw CliError(kBadMesh, e.what());
  }
  const std::vector<vtk::FeatureLine>& lines = file.lines;
  FieldArgs fieldArgs = args.fields;
  const std::string fieldsFrom =
      adoptExportFields(fieldArgs, file.parameters, args.given, args.features);
  core::FieldOptions options;
  try {
    options = fieldArgs.toOptions();
  } catch (const CliError& e) {
    throw CliError(kBadMesh, args.features + ": its parameters: " + e.what());
  }
  core::MeshFields fields(loaded.mesh, options);
  const core::FieldSet& set = fields.update();
  std::vector<Measured> measured = chooseLines(lines);
  // Built only when some point is neither a vertex nor carries its triangle.
  std::optional<core::TriangleClosestPoint> locator;
  for (Measured& m : measured) {
    const vtk::FeatureLine& line = *m.line;
    const bool needsLocator =
        line.meshVertexId.empty() || line.faceId.empty() || line.barycentric.empty();
    if (needsLocator && !locator) locator.emplace(loaded.mesh);
    static const core::TriangleClosestPoint kNone;
    measureLine(m, loaded, set, locator ? *locator : kNone, args.features);
  }
  if (!args.csv.empty()) writeOutput(args.csv, [&] { writeCsv(args.csv, measured); });
  nlohmann::json out = {{"schema", 1},
                        {"mesh", args.mesh},
                        {"features_file", args.features},
                        {"fields",
                         {{"from", fieldsFrom},
                          {"curvature", core::toString(options.curvature.kind)},
                          {"blur", core::toString(options.blur.mode)},
                          {"blur_rings", options.blur.rings}}},
                        {"features", nlohmann::json::array()}};
  for (const Measured& m : measured) out["features"].push_back(featureJson(m));
  if (!args.csv.empty()) out["csv"] = args.csv;
  return out;
}

}  // namespace

void registerMeasure(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand(
      "measure", "length, seeds, arc length, AC, BAC and turning along each feature of a VTP");
  auto args = std::make_shared<MeasureArgs>();
  command->add_option("MESH", args->mesh, "the mesh the features were traced on")->required();
  command->add_option("FEATURES", args->features, "feature lines (.vtp, as trace -o writes)")
      ->required();
  command->add_option("--csv", args->csv, "write one row a point as CSV (header with units)");
  args->fields.addTo(*command);
  command->callback([&runner, args, command] {
    for (const char* name : kFieldParameters)
      if (command->count(std::string("--") + name) > 0)
        args->given.insert(std::string("--") + name);
    runner = [args] { return runMeasure(*args); };
  });
}

}  // namespace meshwire::cli
