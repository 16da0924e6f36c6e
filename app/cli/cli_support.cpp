// Field options, id mapping, loading and JSON helpers shared by the meshwire-cli commands.
#include "cli_support.h"

#include <algorithm>
#include <numeric>

#include "core/mesh/errors.h"
#include "vtkfilters/read_mesh.h"

namespace meshwire::cli {

void FieldArgs::addTo(CLI::App& command) {
  command.add_option("--curvature", curvature, "AC kind: normal|circle|circle-paper|mean|gauss")
      ->capture_default_str();
  command.add_option("--blur", blur, "blur: normalized|paper|none")->capture_default_str();
  command.add_option("--blur-rings", blurRings, "rings of the blur neighbourhood")
      ->capture_default_str();
  command.add_option("--sigma", sigma,
                     "blur sigma (overrides Table 1; units of L when normalized)");
  command.add_option("--sigma-table", sigmaTable, "Table 1 sigmas for k<=7, <=16, <=36, >36")
      ->delimiter(',')
      ->expected(4)
      ->capture_default_str();
  command.add_option("--weights", weights, "WZ,WD,WG of eq. 5")
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str();
  command.add_option("--threshold", threshold, "fz threshold on BAC")->capture_default_str();
  command
      .add_option("--cost", cost,
                  "wrapping weight: default|paper|length|edge-bac|robust|scaled|scaled-robust|"
                  "aniso|multiscale|peak")
      ->capture_default_str();
  command
      .add_option("--color-weight", colorWeight,
                  "attraction to painted lines (vertex colours), 0 = off")
      ->capture_default_str();
  command.add_option("--length-weight", lengthWeight, "additive edge-length term lambda");
  auto* window =
      command.add_option("--window", this->window, "livelane window radius (model units)");
  command.add_option("--window-edges", windowEdges, "livelane window radius in L (default 8)")
      ->excludes(window);
}

core::FieldOptions FieldArgs::toOptions() const {
  core::FieldOptions options;
  try {
    options.curvature.kind = core::parseCurvatureKind(curvature);
    options.blur.mode = core::parseBlurMode(blur);
    options.cost.mode = core::parseCostMode(cost);
  } catch (const core::InvalidArgument& e) {
    throw CliError(kUsage, e.what());
  }
  if (blurRings < 1) throw CliError(kUsage, "--blur-rings must be at least 1");
  if (sigma && !(*sigma > 0)) throw CliError(kUsage, "--sigma must be positive");
  if (sigmaTable.size() != 4 ||
      std::any_of(sigmaTable.begin(), sigmaTable.end(), [](double s) { return !(s > 0); }))
    throw CliError(kUsage, "--sigma-table takes four positive numbers");
  std::copy(sigmaTable.begin(), sigmaTable.end(), options.blur.sigmaTable.begin());
  if (weights.size() != 3 ||
      std::any_of(weights.begin(), weights.end(), [](double w) { return w < 0; }))
    throw CliError(kUsage, "--weights takes three non-negative numbers WZ,WD,WG");
  if (lengthWeight && *lengthWeight < 0) throw CliError(kUsage, "--length-weight must be >= 0");
  if (window && !(*window > 0)) throw CliError(kUsage, "--window must be positive");
  if (windowEdges && !(*windowEdges > 0)) throw CliError(kUsage, "--window-edges must be positive");
  options.blur.rings = blurRings;
  options.blur.sigma = sigma;
  options.cost.wz = weights[0];
  options.cost.wd = weights[1];
  options.cost.wg = weights[2];
  options.cost.threshold = threshold;
  options.cost.lengthWeight = lengthWeight;
  if (!(colorWeight >= 0.0)) throw CliError(kUsage, "--color-weight must be non-negative");
  options.cost.colorWeight = colorWeight;
  return options;
}

double FieldArgs::windowRadius(const core::Mesh& mesh) const {
  if (window) return *window;
  return windowEdges.value_or(8.0) * mesh.meanEdgeLength();
}

core::LoadedMesh loadMesh(const std::string& path) {
  return loadOrExit(path, [&] { return vtk::readMesh(path); });
}

core::VertexId toVertex(const core::LoadedMesh& mesh, long long fileId, const std::string& what) {
  const auto v = mesh.toVertex(fileId);
  if (!v)
    throw CliError(kUsage, what + " " + std::to_string(fileId) + " is out of range (the mesh has " +
                               std::to_string(mesh.vertexOfFileId.size()) + " vertices)");
  return *v;
}

std::vector<core::VertexId> toVertices(const core::LoadedMesh& mesh,
                                       const std::vector<long long>& fileIds,
                                       const std::string& what) {
  std::vector<core::VertexId> vertices;
  vertices.reserve(fileIds.size());
  for (long long id : fileIds) vertices.push_back(toVertex(mesh, id, what));
  return vertices;
}

std::vector<long long> toFileIds(const core::LoadedMesh& mesh,
                                 const std::vector<core::VertexId>& vertices) {
  std::vector<long long> ids;
  ids.reserve(vertices.size());
  for (core::VertexId v : vertices) ids.push_back(mesh.toFileId(v));
  return ids;
}

nlohmann::json stats(const std::vector<float>& values) {
  if (values.empty()) return {{"min", 0.0}, {"max", 0.0}, {"mean", 0.0}};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double sum = std::accumulate(values.begin(), values.end(), 0.0);
  return {{"min", *lo}, {"max", *hi}, {"mean", sum / values.size()}};
}

}  // namespace meshwire::cli
