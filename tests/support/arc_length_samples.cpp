// A polyline resampled by arc length (see the header).
#include "tests/support/arc_length_samples.h"

#include <algorithm>
#include <cmath>

namespace meshwire::test {

std::vector<core::Vec3> resampleByArcLength(const std::vector<core::Vec3>& points, double spacing) {
  std::vector<core::Vec3> out;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const double length = (points[i + 1] - points[i]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int s = 0; s < steps; ++s)
      out.push_back(points[i] + (points[i + 1] - points[i]) * (static_cast<double>(s) / steps));
  }
  if (!points.empty()) out.push_back(points.back());
  return out;
}

}  // namespace meshwire::test
