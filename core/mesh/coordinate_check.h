// The coordinates every reader and core::Mesh accept (paper section 3 needs lengths, areas and
// normals): finite, and small enough that squared lengths and float fields cannot overflow.
#pragma once

#include <cmath>
#include <optional>
#include <string>

namespace meshwire::core {

// 1e15 model units is far beyond any scan (a micrometre-unit scan of the Earth is 1e13), and
// its square, 1e30, still fits a float. A fuzzed OFF with a coordinate of 1e190 once made
// the mean edge length infinite.
inline constexpr double kMaxCoordinate = 1e15;

// Why a coordinate is rejected ("a non-finite coordinate"), or nothing when it is usable.
inline std::optional<std::string> coordinateProblem(double x) {
  if (!std::isfinite(x)) return "a non-finite coordinate";
  if (std::abs(x) > kMaxCoordinate) return "a coordinate beyond +-1e15";
  return std::nullopt;
}

// The first problem among a point's three coordinates.
template <typename Point>
std::optional<std::string> pointProblem(const Point& p) {
  for (int k = 0; k < 3; ++k)
    if (auto problem = coordinateProblem(p[k])) return problem;
  return std::nullopt;
}

}  // namespace meshwire::core
