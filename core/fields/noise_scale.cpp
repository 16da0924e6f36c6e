// Noise estimate and face-normal smoothing for the scaled cost modes; both run in parallel
// over vertices and faces and keep no state.
#include "core/fields/noise_scale.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/mesh/parallel_for.h"

namespace meshwire::core {

// Below this offset (in L) a ring counts as flat and takes no side.
constexpr double kFlat = 1e-4;

namespace {

// Signed umbrella offset of v along its normal, in L; nullopt for a ring too small to say.
// The normal is the sum of the ring's unit face normals, the caller's or computed here (the
// same bits): only its side matters here.
std::optional<double> bend(const Mesh& mesh, std::span<const Vec3> faceNormals, VertexId v,
                           double L) {
  const auto ring = mesh.neighbors(v);
  if (ring.size() < 3) return std::nullopt;
  Vec3 mean = Vec3::Zero();
  for (VertexId u : ring) mean += mesh.point(u);
  mean /= static_cast<double>(ring.size());
  Vec3 normal = Vec3::Zero();
  for (int f : mesh.ringFaces(v))
    normal += faceNormals.empty() ? mesh.faceNormal(f) : faceNormals[f];
  const double norm = normal.norm();
  if (norm > 0.0) normal /= norm;
  return normal.dot(mesh.point(v) - mean) / L;
}

}  // namespace

double estimateNoise(const Mesh& mesh, std::span<const Vec3> faceNormals) {
  const int n = mesh.vertexCount();
  const double L = mesh.meanEdgeLength();
  if (n == 0 || !(L > 0.0)) return 0.0;
  // 4096 rings read the median and the flip share to about 1.5%. The sampled rings lie far
  // apart (each a few cache misses), so they are shared out over the cores: at 38k vertices
  // this is most of the fields' fixed cost otherwise.
  const int stride = std::max(1, n / 4096);
  const int samples = (n + stride - 1) / stride;
  struct Part {
    std::vector<double> roughness;
    long opposite = 0, pairs = 0;
  };
  std::vector<Part> parts(static_cast<size_t>(std::max(1, workerCount())));
  const int perPart =
      (samples + static_cast<int>(parts.size()) - 1) / static_cast<int>(parts.size());
  parallelFor(
      static_cast<int>(parts.size()),
      [&](int pb, int pe) {
        for (int p = pb; p < pe; ++p) {
          Part& part = parts[p];
          for (int k = p * perPart; k < std::min(samples, (p + 1) * perPart); ++k) {
            const VertexId v = k * stride;
            const std::optional<double> r = bend(mesh, faceNormals, v, L);
            if (!r) continue;
            part.roughness.push_back(std::abs(*r));
            if (std::abs(*r) < kFlat) continue;
            for (VertexId u : mesh.neighbors(v)) {
              const std::optional<double> ru = bend(mesh, faceNormals, u, L);
              if (!ru || std::abs(*ru) < kFlat) continue;
              ++part.pairs;
              if (*r * *ru < 0.0) ++part.opposite;
            }
          }
        }
      },
      1);
  std::vector<double> roughness;
  long opposite = 0, pairs = 0;
  for (const Part& part : parts) {
    roughness.insert(roughness.end(), part.roughness.begin(), part.roughness.end());
    opposite += part.opposite;
    pairs += part.pairs;
  }
  if (roughness.empty() || pairs == 0) return 0.0;
  auto middle = roughness.begin() + roughness.size() / 2;
  std::nth_element(roughness.begin(), middle, roughness.end());
  const double flips = static_cast<double>(opposite) / pairs;
  return *middle * std::clamp((flips - 0.5) / 0.05, 0.0, 1.0);
}

int smoothingPasses(double noise, double noisePerPass) {
  if (noise < 0.01) return 0;
  return std::min(10, static_cast<int>(std::ceil(noise / noisePerPass)));
}

HugePageVector<Vec3> smoothFaceNormals(const Mesh& mesh, std::span<const Vec3> faceNormals,
                                       int passes) {
  const int nf = mesh.triangleCount();
  HugePageVector<Vec3> faces(faceNormals.begin(), faceNormals.end());
  if (passes <= 0) return faces;
  std::vector<float> area(nf);
  parallelFor(nf, [&](int begin, int end) {
    for (int f = begin; f < end; ++f) area[f] = static_cast<float>(mesh.faceArea(f));
  });
  std::vector<Eigen::Vector3f> vertex(mesh.vertexCount());
  for (int pass = 0; pass < passes; ++pass) {
    parallelFor(mesh.vertexCount(), [&](int begin, int end) {
      for (VertexId v = begin; v < end; ++v) {
        Vec3 sum = Vec3::Zero();
        for (int f : mesh.ringFaces(v)) sum += area[f] * faces[f];
        const double norm = sum.norm();
        vertex[v] =
            norm > 0.0 ? Eigen::Vector3f((sum / norm).cast<float>()) : Eigen::Vector3f::Zero();
      }
    });
    parallelFor(nf, [&](int begin, int end) {
      for (int f = begin; f < end; ++f) {
        if (faces[f].isZero()) continue;  // a degenerate face stays without a direction
        const Triangle& t = mesh.triangle(f);
        const Vec3 sum = (vertex[t[0]] + vertex[t[1]] + vertex[t[2]]).cast<double>();
        const double norm = sum.norm();
        if (norm > 0.0) faces[f] = sum / norm;
      }
    });
  }
  return faces;
}

}  // namespace meshwire::core
