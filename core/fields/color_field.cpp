// sRGB -> CIELAB (D65) per vertex, the one-ring gradient and the BAC-style blur; about 16
// bytes a vertex while it runs, 4 kept (the field itself).
#include "core/fields/color_field.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/fields/curvature_blur.h"
#include "core/mesh/errors.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {
namespace {

// sRGB decoding of one 8-bit channel, tabulated: pow() per channel was most of the field's
// cost.
struct LinearTable {
  std::array<float, 256> value;
  LinearTable() {
    for (int c = 0; c < 256; ++c) {
      const double x = c / 255.0;
      value[c] = static_cast<float>(x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4));
    }
  }
};

float linear(uint8_t c) {
  static const LinearTable table;
  return table.value[c];
}

// Perceptual: equal distances are about equally visible, so a faint pencil line on a light
// tooth and a dark one on gums weigh alike.
Eigen::Vector3f toLab(const Rgb& rgb) {
  const float r = linear(rgb[0]), g = linear(rgb[1]), b = linear(rgb[2]);
  const float x = (0.4124f * r + 0.3576f * g + 0.1805f * b) / 0.95047f;
  const float y = 0.2126f * r + 0.7152f * g + 0.0722f * b;
  const float z = (0.0193f * r + 0.1192f * g + 0.9505f * b) / 1.08883f;
  auto f = [](float t) { return t > 0.008856f ? std::cbrt(t) : 7.787f * t + 16.0f / 116.0f; };
  const float fx = f(x), fy = f(y), fz = f(z);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

}  // namespace

std::vector<float> colorEdgeField(const Mesh& mesh, std::span<const Rgb> colors) {
  const int n = mesh.vertexCount();
  if (colors.size() != static_cast<size_t>(n))
    throw InvalidArgument("colour field: one colour per vertex");
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  std::vector<float> gradient(n, 0.0f);
  {
    std::vector<Eigen::Vector3f> lab(n);
    parallelFor(n, [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) lab[v] = toLab(colors[v]);
    });
    parallelFor(n, [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) {
        float best = 0.0f;
        for (VertexId u : mesh.neighbors(v)) {
          const double d = (mesh.point(u) - mesh.point(v)).norm() / L;
          if (d > 0.0) best = std::max(best, static_cast<float>((lab[u] - lab[v]).norm() / d));
        }
        gradient[v] = best;
      }
    });
  }
  // Two rings: repeated one-ring passes are cheaper but flatten the ridge (measured on the
  // scan-part stroke: 0.29-0.47 L from its centre line with six passes, 0.27-0.34 L so).
  BlurOptions blur;
  blur.rings = 2;
  return blurCurvature(mesh, gradient, blur);
}

}  // namespace meshwire::core
