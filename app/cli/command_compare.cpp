// `meshwire-cli compare CURVE REFERENCE`: Euclidean point-to-polyline distances between a
// traced curve and a reference line (accuracy reports: mean, RMS, max, Hausdorff, share within
// a tolerance), the curves given as VTP polylines or CSV x,y,z points.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>

#include "cli_support.h"
#include "core/measure/curve_csv.h"
#include "core/measure/curve_distance.h"
#include "core/mesh/errors.h"
#include "core/sample/atomic_file.h"
#include "vtkfilters/feature_file.h"

namespace meshwire::cli {
namespace {

struct CompareArgs {
  std::string curve;
  std::string reference;
  std::optional<double> tolerance;
  std::string csv;
};

struct CurveInput {
  core::Curve curve;
  std::string kind;  // which lines of a feature VTP were taken
};

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// A feature export holds up to three lines per feature; the delivered one is the last stage
// applied: smoothed (Kind 1, which smooths the refined curve), else refined (2), else raw (0).
CurveInput fromFeatureLines(const std::vector<vtk::FeatureLine>& lines) {
  CurveInput input;
  const bool kinds =
      std::all_of(lines.begin(), lines.end(), [](const auto& l) { return l.kind >= 0; });
  if (!kinds) {
    for (const auto& line : lines) input.curve.push_back(line.points);
    input.kind = "polylines";
    return input;
  }
  auto rank = [](int kind) { return kind == 1 ? 3 : kind == 2 ? 2 : kind == 0 ? 1 : 0; };
  std::map<int, int> bestRank;
  for (const auto& line : lines)
    bestRank[line.featureId] = std::max(bestRank[line.featureId], rank(line.kind));
  int used = 0;
  for (const auto& line : lines) {
    if (rank(line.kind) != bestRank[line.featureId] || rank(line.kind) == 0) continue;
    input.curve.push_back(line.points);
    used = std::max(used, rank(line.kind));
  }
  std::map<int, std::string> names{{1, "raw"}, {2, "refined"}, {3, "smoothed"}};
  // Features of different stages in one file are reported by the most processed one.
  input.kind = names[used];
  return input;
}

CurveInput readCurve(const std::string& path) {
  const std::string ext = lowerExtension(path);
  try {
    if (ext == ".csv") return {core::readCurveCsv(path), "points"};
    if (ext == ".vtp") return fromFeatureLines(vtk::readFeatureLines(path));
  } catch (const core::IoError& e) {
    throw CliError(kBadMesh, e.what());
  } catch (const core::InvalidMesh& e) {
    throw CliError(kBadMesh, e.what());
  }
  throw CliError(kBadMesh, path + ": unknown curve format '" + ext + "' (expected .vtp or .csv)");
}

nlohmann::json directedJson(const core::DirectedDistance& d) {
  nlohmann::json out = {{"mean", d.mean}, {"rms", d.rms}, {"max", d.max}};
  if (d.withinTolerance) out["within_tolerance"] = *d.withinTolerance;
  return out;
}

void writeCsv(const std::string& path, const CurveInput& curve, const CurveInput& reference,
              const core::CurveDistance& d, const std::optional<double>& tolerance) {
  std::string text =
      "set,polyline,point,x [model units],y [model units],z [model units],"
      "distance [model units]";
  text += tolerance ? ",within_tolerance [0/1]\n" : "\n";
  char buffer[256];
  auto rows = [&](const char* set, const core::Curve& c, const std::vector<double>& distances) {
    size_t k = 0;
    for (size_t l = 0; l < c.size(); ++l) {
      for (size_t i = 0; i < c[l].size(); ++i, ++k) {
        const core::Vec3& p = c[l][i];
        std::snprintf(buffer, sizeof buffer, "%s,%zu,%zu,%.17g,%.17g,%.17g,%.17g", set, l, i, p.x(),
                      p.y(), p.z(), distances[k]);
        text += buffer;
        if (tolerance) text += distances[k] <= *tolerance ? ",1" : ",0";
        text += '\n';
      }
    }
  };
  rows("curve", curve.curve, d.curveToReference.perPoint);
  rows("reference", reference.curve, d.referenceToCurve.perPoint);
  core::writeFileAtomically(path, [&](std::FILE* file) {
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size())
      throw core::IoError(path + ": write failed");
  });
}

nlohmann::json runCompare(const CompareArgs& args) {
  if (args.tolerance && !(*args.tolerance >= 0))
    throw CliError(kUsage, "--tolerance must be a non-negative distance");
  const CurveInput curve = readCurve(args.curve);
  const CurveInput reference = readCurve(args.reference);
  if (core::pointCount(curve.curve) == 0) throw CliError(kBadMesh, args.curve + ": no points");
  if (core::pointCount(reference.curve) == 0)
    throw CliError(kBadMesh, args.reference + ": no points");
  const core::CurveDistance d =
      core::compareCurves(curve.curve, reference.curve, {.tolerance = args.tolerance});
  if (!args.csv.empty())
    writeOutput(args.csv, [&] { writeCsv(args.csv, curve, reference, d, args.tolerance); });
  auto describe = [](const std::string& path, const CurveInput& input) {
    return nlohmann::json{{"path", path},
                          {"points", core::pointCount(input.curve)},
                          {"polylines", input.curve.size()},
                          {"lines", input.kind}};
  };
  nlohmann::json out = {{"schema", 1},
                        {"curve", describe(args.curve, curve)},
                        {"reference", describe(args.reference, reference)},
                        {"curve_to_reference", directedJson(d.curveToReference)},
                        {"reference_to_curve", directedJson(d.referenceToCurve)},
                        {"hausdorff", d.hausdorff}};
  if (args.tolerance) out["tolerance"] = *args.tolerance;
  if (!args.csv.empty()) out["csv"] = args.csv;
  return out;
}

}  // namespace

void registerCompare(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand(
      "compare",
      "distances from a curve to a reference line and back (VTP polylines or CSV x,y,z)");
  auto args = std::make_shared<CompareArgs>();
  command->add_option("CURVE", args->curve, "the traced curve (.vtp or .csv)")->required();
  command->add_option("REFERENCE", args->reference, "the reference line (.vtp or .csv)")
      ->required();
  command->add_option("--tolerance", args->tolerance,
                      "report the share of points within this distance (model units)");
  command->add_option("--csv", args->csv, "write per-point distances as CSV");
  command->callback([&runner, args] { runner = [args] { return runCompare(*args); }; });
}

}  // namespace meshwire::cli
