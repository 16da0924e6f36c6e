// Spelling of the field options as the CLI, the GUI and the exports use them.
#include "core/fields/field_options.h"

#include "core/mesh/errors.h"

namespace meshwire::core {

std::string toString(CurvatureKind kind) {
  switch (kind) {
    case CurvatureKind::Normal: return "normal";
    case CurvatureKind::Circle: return "circle";
    case CurvatureKind::CirclePaper: return "circle-paper";
    case CurvatureKind::Mean: return "mean";
    case CurvatureKind::Gauss: return "gauss";
  }
  return "?";
}

std::string toString(BlurMode mode) {
  switch (mode) {
    case BlurMode::Normalized: return "normalized";
    case BlurMode::Paper: return "paper";
    case BlurMode::None: return "none";
  }
  return "?";
}

std::string toString(CostMode mode) {
  switch (mode) {
    case CostMode::Default: return "default";
    case CostMode::Paper: return "paper";
    case CostMode::Length: return "length";
    case CostMode::EdgeBac: return "edge-bac";
    case CostMode::Robust: return "robust";
    case CostMode::Scaled: return "scaled";
    case CostMode::ScaledRobust: return "scaled-robust";
    case CostMode::Aniso: return "aniso";
    case CostMode::MultiScale: return "multiscale";
    case CostMode::Peak: return "peak";
  }
  return "?";
}

CurvatureKind parseCurvatureKind(const std::string& name) {
  for (auto k : {CurvatureKind::Normal, CurvatureKind::Circle, CurvatureKind::CirclePaper,
                 CurvatureKind::Mean, CurvatureKind::Gauss})
    if (toString(k) == name) return k;
  throw InvalidArgument("unknown curvature '" + name +
                        "' (expected normal, circle, circle-paper, mean or gauss)");
}

BlurMode parseBlurMode(const std::string& name) {
  for (auto m : {BlurMode::Normalized, BlurMode::Paper, BlurMode::None})
    if (toString(m) == name) return m;
  throw InvalidArgument("unknown blur '" + name + "' (expected normalized, paper or none)");
}

CostMode parseCostMode(const std::string& name) {
  for (auto m : {CostMode::Default, CostMode::Paper, CostMode::Length, CostMode::EdgeBac,
                 CostMode::Robust, CostMode::Scaled, CostMode::ScaledRobust, CostMode::Aniso,
                 CostMode::MultiScale, CostMode::Peak})
    if (toString(m) == name) return m;
  throw InvalidArgument("unknown cost '" + name +
                        "' (expected default, paper, length, edge-bac, robust, scaled, "
                        "scaled-robust, aniso, multiscale or peak)");
}

CostMode resolveCostMode(CostMode mode) {
  return mode == CostMode::Default ? CostMode::Peak : mode;
}

double effectiveLengthWeight(const CostOptions& options) {
  if (options.lengthWeight) return *options.lengthWeight;
  return 0.0;
}

}  // namespace meshwire::core
