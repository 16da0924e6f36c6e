// Synthetic molar occlusal surface with analytic fissure centre-lines: the bundled default
// mesh and the ground truth for scoring feature extraction (paper sections 3.4-3.5, Fig. 7).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/sample/sample_mesh.h"

namespace meshwire::core {

struct MolarOptions {
  int resolution =
      120;            // grid cells per side: (resolution + 1)^2 vertices, 2 resolution^2 triangles
  uint32_t seed = 1;  // jitters cusp heights and interior grid vertices (deterministic)
};

// One fissure: a groove of the given depth below the background whose bottom is the curve
// point(t), t in [0, 1] (periodic when closed). Within halfWidth of the curve the surface is
// lowered; beyond it the fissure has no effect.
struct MolarFissure {
  std::string name;
  bool closed = false;
  double depth = 0.0;
  double halfWidth = 0.0;
  std::function<Eigen::Vector2d(double)> point;
};

// The analytic height field z = h(x, y) behind generateMolar, usable on its own by tests.
//
// h = min(B(p), min_f h_f(p)) with B the fissure-free background (cusps, marginal ridge, rim
// fall-off) and, within halfWidth w of fissure f, h_f(p) = B(p) (1 - phi) + (B(q) - D) phi,
// where q is the nearest curve point, s = |p - q| / w and phi = (1 - s^2)^3. Then
// h_f(p) - (B(q) - D) = (B(p) - B(q) + D) (1 - phi) >= 0 while |B(p) - B(q)| < D, so the groove
// bottom lies exactly on the curve however the background slopes, and it is smooth (C2).
class MolarSurface {
 public:
  // Footprint half-size: the occlusal outline is a rounded square of about 10 x 10 units.
  static constexpr double kHalfSize = 5.0;

  explicit MolarSurface(uint32_t seed = 1);

  double height(double x, double y) const;
  double background(double x, double y) const;
  const std::vector<MolarFissure>& fissures() const { return fissures_; }

  // Maps the square [-1, 1]^2 onto the rounded-square footprint (orientation preserving).
  static Eigen::Vector2d footprint(double u, double v);

 private:
  struct Cusp {
    Eigen::Vector2d centre;
    double height;
    double sigma;
  };
  struct CurveSamples {
    std::vector<double> t;
    std::vector<Eigen::Vector2d> p;
  };
  // Nearest point parameter of fissure f to p if some curve point lies within its half-width.
  bool nearestOnFissure(int f, const Eigen::Vector2d& p, double& tBest, double& dBest) const;
  void buildIndex();

  std::vector<Cusp> cusps_;
  std::vector<MolarFissure> fissures_;
  std::vector<CurveSamples> samples_;
  // Uniform bucket grid over the coarse curve samples: (fissure, sample index) per cell.
  double cellSize_ = 0.0;
  int cells_ = 0;
  std::vector<int> cellOffsets_;
  std::vector<std::pair<int, int>> cellEntries_;
};

// Regular grid over the footprint lifted to z = h(x, y), CCW seen from +z. Features: the
// fissure centre-lines ("central", "lips" (closed), "buccal", "lingual", "distobuccal"),
// sampled at spacing min(0.01, gridSpacing / 10) and lifted onto z = h(x, y).
// Throws InvalidArgument when resolution is outside [8, 2000].
SampleMesh generateMolar(const MolarOptions& options);

}  // namespace meshwire::core
