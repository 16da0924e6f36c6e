// Options for the measured values of paper sections 3.2-3.3 (AC, BAC, costs), with the
// defaults fixed in ALGORITHMS.md sections 1-3. Parsed by the CLI, edited by the GUI panels.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace meshwire::core {

enum class CurvatureKind { Normal, Circle, CirclePaper, Mean, Gauss };
enum class BlurMode { Normalized, Paper, None };
// Default is Peak, chosen by measurement (docs/scan-accuracy.md): EdgeBac is the CAD
// design (edge dihedral + BAC, normalised by the maximum); Robust normalises by the 99th
// percentile instead; Scaled reads curvature from face normals averaged at a scale set by
// the mesh's own noise; ScaledRobust is both; Aniso adds to ScaledRobust a penalty on edges
// that cross the feature's direction; MultiScale reads ScaledRobust's edge term at the noise's
// scale and one smoothing pass finer and takes their geometric mean; Peak is ScaledRobust with,
// on a noisy mesh, each edge term read over the largest within 4 rings (core/fields/local_peak.h).
enum class CostMode {
  Default,
  Paper,
  Length,
  EdgeBac,
  Robust,
  Scaled,
  ScaledRobust,
  Aniso,
  MultiScale,
  Peak
};

struct CurvatureOptions {
  CurvatureKind kind = CurvatureKind::Normal;
};

// Table 1 of the paper: sigma for k <= 7, 7 < k <= 16, 16 < k <= 36 and k > 36 neighbours.
using SigmaTable = std::array<double, 4>;
inline constexpr SigmaTable kPaperSigmaTable = {0.85, 1.7, 2.5, 3.5};

struct BlurOptions {
  BlurMode mode = BlurMode::Normalized;
  int rings = 1;
  // Overrides the table for every k (units of L in `normalized`, model units in `paper`).
  std::optional<double> sigma;
  // The table itself, editable (--sigma-table); the paper's values by default.
  SigmaTable sigmaTable = kPaperSigmaTable;
  bool operator==(const BlurOptions&) const = default;
};

// Eq. 5's weights with the paper's defaults, the one place they are spelled: CostOptions
// carries the chosen ones, FieldSet the ones its costs were computed with, and snapping's
// direction weight defaults to wd.
struct Eq5Weights {
  double wz = 0.43, wd = 0.43, wg = 0.14;
  bool operator==(const Eq5Weights&) const = default;
};

struct CostOptions : Eq5Weights {
  CostMode mode = CostMode::Default;
  double threshold = 0.75;  // fz: BAC > threshold
  // Additive edge-length term lambda * |uv| / L; nullopt = the mode's own default.
  std::optional<double> lengthWeight;
  // Attraction to painted lines (ALGORITHMS.md section 3), 0 = off; needs vertex colours.
  double colorWeight = 0.0;
  bool operator==(const CostOptions&) const = default;
};

struct FieldOptions {
  CurvatureOptions curvature;
  BlurOptions blur;
  CostOptions cost;
};

// Names as the CLI and the export spell them ("normal", "circle-paper", ...).
std::string toString(CurvatureKind kind);
std::string toString(BlurMode mode);
std::string toString(CostMode mode);
// Throw InvalidArgument naming the accepted values.
CurvatureKind parseCurvatureKind(const std::string& name);
BlurMode parseBlurMode(const std::string& name);
CostMode parseCostMode(const std::string& name);
// The variant `default` stands for.
CostMode resolveCostMode(CostMode mode);
// The length weight actually used by a cost mode when none is given.
double effectiveLengthWeight(const CostOptions& options);

}  // namespace meshwire::core
