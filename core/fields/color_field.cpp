// sRGB -> CIELAB (D65) per vertex, the one-ring gradient and its two-ring spread; about 16
// bytes a vertex while it runs (Lab and the gradient, then the gradient and one sum), 4 kept.
#include "core/fields/color_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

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

// t^(1/3) for t in (0.0088, 1.1] (XYZ over the white point): the exponent's third as a first
// guess (within a few per cent), then two Halley steps, each cubing the relative error
// (below 1e-7 after them, far under one Delta E). cbrtf was a third of the field's time.
float cubeRoot(float t) {
  uint32_t bits;
  std::memcpy(&bits, &t, sizeof bits);
  bits = bits / 3 + 709921077u;  // 127 * 2^23 * 2/3, the bias of the exponent's third
  float y;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 2; ++i) {
    const float y3 = y * y * y;
    y *= (y3 + 2.0f * t) / (2.0f * y3 + t);
  }
  return y;
}

// Perceptual: equal distances are about equally visible, so a faint pencil line on a light
// tooth and a dark one on gums weigh alike.
Eigen::Vector3f toLab(const Rgb& rgb) {
  const float r = linear(rgb[0]), g = linear(rgb[1]), b = linear(rgb[2]);
  const float x = (0.4124f * r + 0.3576f * g + 0.1805f * b) / 0.95047f;
  const float y = 0.2126f * r + 0.7152f * g + 0.0722f * b;
  const float z = (0.0193f * r + 0.1192f * g + 0.9505f * b) / 1.08883f;
  auto f = [](float t) { return t > 0.008856f ? cubeRoot(t) : 7.787f * t + 16.0f / 116.0f; };
  const float fx = f(x), fy = f(y), fz = f(z);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

// The two-ring spread without distances or exp. A = the sum of g over the closed one-ring
// N[v], B = the sum of A over N[v]: B counts a vertex w of the closed two-ring once for every
// common member of N[v] and N[w], that is 1 + valence for v itself, 2 + their common
// neighbours for a neighbour (4 inside a manifold) and 1 or 2 for the second ring.
// B - 2 A - (valence - 3) g therefore weighs v by 2, each neighbour by its common neighbours
// with v (2 inside a manifold, 1 on a border) and the second ring by 1 or 2, never below 0:
// close to the Table 1 Gaussian the two-ring blur uses (sigma 2.5 L, nearly flat: 1 / 0.92 /
// 0.73-0.79), for two passes of sums instead of a BFS and an exp per ring member. Divided by
// the same combination of ones (the weights' sum), as the normalized blur is. `g` is
// overwritten: pass two reads g at v only.
void spreadTwoRings(const Mesh& mesh, std::vector<float>& g) {
  const int n = mesh.vertexCount();
  std::vector<float> a(n);
  parallelFor(n, [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v) {
      float sum = g[v];
      for (VertexId u : mesh.neighbors(v)) sum += g[u];
      a[v] = sum;
    }
  });
  parallelFor(n, [&](int begin, int end) {
    for (VertexId v = begin; v < end; ++v) {
      const float valence = static_cast<float>(mesh.valence(v));
      float sum = a[v], ones = 1.0f + valence;
      for (VertexId u : mesh.neighbors(v)) {
        sum += a[u];
        ones += 1.0f + static_cast<float>(mesh.valence(u));
      }
      const float weighted = sum - 2.0f * a[v] - (valence - 3.0f) * g[v];
      const float weights = ones - 2.0f * (1.0f + valence) - (valence - 3.0f);
      g[v] = std::max(0.0f, weighted / weights);
    }
  });
  const float maxValue = g.empty() ? 0.0f : *std::max_element(g.begin(), g.end());
  if (maxValue > 0.0f)
    for (float& x : g) x /= maxValue;
}

}  // namespace

std::vector<float> colorEdgeField(const Mesh& mesh, std::span<const Rgb> colors, ColorBlur blur) {
  const int n = mesh.vertexCount();
  if (colors.size() != static_cast<size_t>(n))
    throw InvalidArgument("colour field: one colour per vertex");
  const double L = mesh.meanEdgeLength() > 0.0 ? mesh.meanEdgeLength() : 1.0;
  const double inverseL2 = 1.0 / (L * L);
  std::vector<float> gradient(n, 0.0f);
  {
    std::vector<Eigen::Vector3f> lab(n);
    parallelFor(n, [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) lab[v] = toLab(colors[v]);
    });
    parallelFor(n, [&](int begin, int end) {
      // The largest |Delta lab| / distance as the largest squared ratio, kept as a fraction
      // (compared by cross-multiplying): no sqrt and no division per neighbour, one root a
      // vertex. Those were most of the field's time.
      for (VertexId v = begin; v < end; ++v) {
        float bestNum = 0.0f, bestDen = 1.0f;
        for (VertexId u : mesh.neighbors(v)) {
          // In L^2, in double first: a model in micrometres or kilometres must not under- or
          // overflow the float.
          const float d2 =
              static_cast<float>((mesh.point(u) - mesh.point(v)).squaredNorm() * inverseL2);
          const float c2 = (lab[u] - lab[v]).squaredNorm();
          if (d2 > 0.0f && c2 * bestDen > bestNum * d2) bestNum = c2, bestDen = d2;
        }
        gradient[v] = std::sqrt(bestNum / bestDen);
      }
    });
  }
  // Two rings (docs/scan-accuracy.md): repeated plain one-ring blurs are cheap but peak on
  // one border (six passes: 0.29-0.47 L from the centre line, 0.27-0.34 L with two rings).
  if (blur == ColorBlur::TwoPass) {
    spreadTwoRings(mesh, gradient);
    return gradient;
  }
  BlurOptions options;
  options.rings = 2;
  return blurCurvature(mesh, gradient, options);
}

}  // namespace meshwire::core
