// Session files: the document as JSON and back, ids in FILE order (seeds with their exact
// surface points), resolved and checked against the mesh on load; the recovery file path.
#include "ui/session/session_file.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh/errors.h"
#include "core/sample/atomic_file.h"

namespace meshwire::ui {

using nlohmann::json;

namespace {

json optionalNumber(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

std::optional<double> readOptional(const json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

json seedKind(core::SeedKind kind) {
  return kind == core::SeedKind::Automatic ? "automatic" : "user";
}

}  // namespace

json sessionToJson(const Document& document) {
  json out;
  out["schema"] = kSessionSchema;
  out["application"] = "meshwire";
  if (document.hasMesh()) {
    out["mesh"] = {{"path", document.loadedMesh().path}, {"hash", document.meshHash()}};
  } else {
    out["mesh"] = nullptr;
  }
  const core::FieldOptions& f = document.fieldOptions();
  out["fields"] = {{"curvature", core::toString(f.curvature.kind)},
                   {"blur", core::toString(f.blur.mode)},
                   {"blur_rings", f.blur.rings},
                   {"sigma", optionalNumber(f.blur.sigma)},
                   {"sigma_table", f.blur.sigmaTable},
                   {"cost", core::toString(f.cost.mode)},
                   {"weights", {f.cost.wz, f.cost.wd, f.cost.wg}},
                   {"threshold", f.cost.threshold},
                   {"length_weight", optionalNumber(f.cost.lengthWeight)}};
  const ToolSettings& t = document.toolSettings();
  out["tools"] = {{"snap", t.snap},
                  {"strategy", core::toString(t.snapOptions.strategy)},
                  {"radius", optionalNumber(t.snapOptions.radius)},
                  {"radius_edges", optionalNumber(t.snapOptions.radiusEdges)},
                  {"hops", t.snapOptions.hops},
                  {"method", core::toString(t.method)},
                  {"window", optionalNumber(t.window)},
                  {"window_edges", t.windowEdges},
                  {"smooth", core::smoothModeName(t.smoothing)},
                  {"sample_spacing", optionalNumber(t.sampleSpacing)},
                  {"show_tree", t.showTree},
                  {"show_trajectory", t.showTrajectory}};
  json features = json::array();
  const bool haveMesh = document.hasMesh();
  auto fileId = [&](VertexId v) -> int64_t {
    return haveMesh ? document.loadedMesh().toFileId(v) : v;
  };
  for (const Feature& feature : document.features()) {
    json seeds = json::array();
    for (const core::Seed& s : feature.seeds) {
      json seed = {{"vertex", fileId(s.vertex)}, {"kind", seedKind(s.kind)}};
      // The exact point: MeshWire's triangle id (the --seed-points F) and its three weights.
      if (s.point)
        seed["point"] = {
            {"triangle", s.point->triangle},
            {"barycentric",
             {s.point->barycentric[0], s.point->barycentric[1], s.point->barycentric[2]}}};
      seeds.push_back(std::move(seed));
    }
    json segments = json::array();
    for (const auto& segment : feature.segments) {
      json ids = json::array();
      for (VertexId v : segment) ids.push_back(fileId(v));
      segments.push_back(std::move(ids));
    }
    features.push_back({{"name", feature.name},
                        {"color", {feature.color[0], feature.color[1], feature.color[2]}},
                        {"method", core::toString(feature.method)},
                        {"closed", feature.closed},
                        {"finished", feature.finished},
                        {"visible", feature.visible},
                        {"seeds", std::move(seeds)},
                        {"segments", std::move(segments)}});
  }
  out["features"] = std::move(features);
  return out;
}

Session sessionFromJson(const json& j) {
  Session session;
  try {
    if (!j.is_object()) throw core::InvalidArgument("a session is a JSON object");
    if (j.value("schema", 0) != kSessionSchema)
      throw core::InvalidArgument("unsupported session schema " +
                                  std::to_string(j.value("schema", 0)));
    if (j.contains("mesh") && j.at("mesh").is_object()) {
      session.meshPath = j.at("mesh").value("path", "");
      session.meshHash = j.at("mesh").value("hash", "");
    }
    if (j.contains("fields")) {
      const json& f = j.at("fields");
      core::FieldOptions& o = session.fieldOptions;
      o.curvature.kind = core::parseCurvatureKind(f.value("curvature", "normal"));
      o.blur.mode = core::parseBlurMode(f.value("blur", "normalized"));
      o.blur.rings = f.value("blur_rings", 1);
      o.blur.sigma = readOptional(f, "sigma");
      if (f.contains("sigma_table")) {
        const auto t = f.at("sigma_table").get<std::vector<double>>();
        if (t.size() != 4) throw core::InvalidArgument("fields.sigma_table needs 4 numbers");
        std::copy(t.begin(), t.end(), o.blur.sigmaTable.begin());
      }
      o.cost.mode = core::parseCostMode(f.value("cost", "default"));
      if (f.contains("weights")) {
        const auto w = f.at("weights").get<std::vector<double>>();
        if (w.size() != 3) throw core::InvalidArgument("fields.weights needs 3 numbers");
        o.cost.wz = w[0];
        o.cost.wd = w[1];
        o.cost.wg = w[2];
      }
      o.cost.threshold = f.value("threshold", 0.75);
      o.cost.lengthWeight = readOptional(f, "length_weight");
    }
    if (j.contains("tools")) {
      const json& t = j.at("tools");
      ToolSettings& s = session.tools;
      s.snap = t.value("snap", true);
      s.snapOptions.strategy = core::parseSnapStrategy(t.value("strategy", "adjacent"));
      s.snapOptions.radius = readOptional(t, "radius");
      s.snapOptions.radiusEdges = readOptional(t, "radius_edges");
      s.snapOptions.hops = t.value("hops", 3);
      s.method = core::parseWrapMethod(t.value("method", "livelane"));
      s.window = readOptional(t, "window");
      s.windowEdges = t.value("window_edges", 8.0);
      const auto smooth = core::parseSmoothMode(t.value("smooth", "none"));
      if (!smooth) throw core::InvalidArgument("tools.smooth: unknown mode");
      s.smoothing = *smooth;
      s.sampleSpacing = readOptional(t, "sample_spacing");
      s.showTree = t.value("show_tree", false);
      s.showTrajectory = t.value("show_trajectory", false);
    }
    for (const json& f : j.value("features", json::array())) {
      Feature feature;
      feature.name = f.value("name", "feature");
      if (f.contains("color")) {
        const auto c = f.at("color").get<std::vector<int>>();
        if (c.size() != 3) throw core::InvalidArgument("feature color needs 3 numbers");
        for (int k = 0; k < 3; ++k)
          feature.color[static_cast<size_t>(k)] =
              static_cast<uint8_t>(std::clamp(c[static_cast<size_t>(k)], 0, 255));
      }
      feature.method = core::parseWrapMethod(f.value("method", "livewire"));
      feature.closed = f.value("closed", false);
      feature.finished = f.value("finished", true);
      feature.visible = f.value("visible", true);
      for (const json& s : f.at("seeds")) {
        core::Seed seed;
        seed.vertex = s.at("vertex").get<int>();
        seed.kind = s.value("kind", "user") == "automatic" ? core::SeedKind::Automatic
                                                           : core::SeedKind::User;
        if (s.contains("point")) {
          // Kept unresolved (position unset) until resolveSession has the mesh.
          const json& p = s.at("point");
          const auto b = p.at("barycentric").get<std::vector<double>>();
          if (b.size() != 3)
            throw core::InvalidArgument("feature '" + feature.name +
                                        "': a seed point's barycentric needs 3 numbers");
          core::SurfacePoint point;
          point.triangle = p.at("triangle").get<int>();
          point.barycentric = Eigen::Vector3d(b[0], b[1], b[2]);
          seed.point = point;
        }
        feature.seeds.push_back(seed);
      }
      for (const json& seg : f.at("segments"))
        feature.segments.push_back(seg.get<std::vector<VertexId>>());
      const size_t expected =
          feature.seeds.empty() ? 0 : feature.seeds.size() - 1 + (feature.closed ? 1 : 0);
      if (feature.segments.size() != expected)
        throw core::InvalidArgument(
            "feature '" + feature.name + "': " + std::to_string(feature.segments.size()) +
            " segments for " + std::to_string(feature.seeds.size()) + " seeds");
      session.features.push_back(std::move(feature));
    }
  } catch (const json::exception& e) {
    throw core::InvalidArgument(std::string("malformed session: ") + e.what());
  }
  return session;
}

void resolveSession(Session& session, const core::LoadedMesh& mesh) {
  if (session.resolved) return;
  auto toVertex = [&](int64_t fileId) {
    const auto v = mesh.toVertex(fileId);
    if (!v)
      throw core::InvalidArgument("session vertex " + std::to_string(fileId) +
                                  " is out of range for " + mesh.path);
    return *v;
  };
  for (Feature& feature : session.features) {
    for (size_t k = 0; k < feature.seeds.size(); ++k) {
      core::Seed& s = feature.seeds[k];
      s.vertex = toVertex(s.vertex);
      if (!s.point) continue;
      const std::string which = "feature '" + feature.name + "', seed " + std::to_string(k) + ": ";
      try {
        s.point =
            core::SurfacePoint::inTriangle(mesh.mesh, s.point->triangle, s.point->barycentric);
      } catch (const core::InvalidArgument& e) {
        throw core::InvalidArgument(which + e.what() + " (" + mesh.path + ")");
      }
      if (!core::seedPointFits(mesh.mesh, s.vertex, *s.point))
        throw core::InvalidArgument(which + "its point's triangle " +
                                    std::to_string(s.point->triangle) +
                                    " does not touch its vertex (" + mesh.path + ")");
    }
    for (auto& segment : feature.segments) {
      for (VertexId& v : segment) v = toVertex(v);
      for (size_t i = 1; i < segment.size(); ++i)
        if (mesh.mesh.findEdge(segment[i - 1], segment[i]) < 0)
          throw core::InvalidArgument("feature '" + feature.name +
                                      "': a segment is not an edge path of the mesh");
    }
  }
  session.resolved = true;
}

void saveSession(const Document& document, const std::string& path) {
  const std::string text = sessionToJson(document).dump(1) + "\n";
  core::writeFileAtomically(
      path, [&](std::FILE* file) { std::fwrite(text.data(), 1, text.size(), file); });
}

Session readSession(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::IoError("cannot read session " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  json j;
  try {
    j = json::parse(buffer.str());
  } catch (const json::exception& e) {
    throw core::InvalidArgument("session " + path + " is not valid JSON: " + e.what());
  }
  Session session = sessionFromJson(j);
  // A relative mesh path is relative to the session file.
  if (!session.meshPath.empty() && std::filesystem::path(session.meshPath).is_relative())
    session.meshPath =
        (std::filesystem::path(path).parent_path() / session.meshPath).lexically_normal();
  return session;
}

void applySession(Document& document, const Session& session) {
  if (!session.resolved) throw core::InvalidArgument("session features are not resolved");
  document.setToolSettings(session.tools);
  document.setFeatures(session.features);
}

std::string recoveryFilePath() {
  if (const char* env = std::getenv("MESHWIRE_RECOVERY_FILE"); env != nullptr && *env != '\0')
    return env;
  std::filesystem::path base;
  if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0') {
    base = state;
  } else if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    base = std::filesystem::path(home) / ".local" / "state";
  } else {
    base = std::filesystem::temp_directory_path();
  }
  return (base / "meshwire" / "recovery.json").string();
}

}  // namespace meshwire::ui
