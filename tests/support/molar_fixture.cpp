// The shared molar fixture: generated molar, height noise, fissure seeds.
#include "tests/support/molar_fixture.h"

#include <random>

#include "core/sample/molar_generator.h"

namespace meshwire::test {

core::SampleMesh molarSample(double noise) {
  core::SampleMesh sample = core::generateMolar({120, 1});
  if (noise > 0) {
    const double L = core::Mesh(sample.geometry).meanEdgeLength();
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(-noise * L, noise * L);
    for (core::Vec3& p : sample.geometry.points) p.z() += u(random);
  }
  return sample;
}

core::VertexId nearestVertex(const core::Mesh& mesh, const core::Vec3& p) {
  core::VertexId best = 0;
  for (core::VertexId v = 1; v < mesh.vertexCount(); ++v)
    if ((mesh.point(v) - p).squaredNorm() < (mesh.point(best) - p).squaredNorm()) best = v;
  return best;
}

std::vector<core::VertexId> fissureSeeds(const core::Mesh& mesh, const core::SampleMesh& sample,
                                         size_t f) {
  const core::Polyline& line = sample.features[f];
  if (sample.featureClosed[f])
    return {nearestVertex(mesh, line.front()), nearestVertex(mesh, line[line.size() / 3]),
            nearestVertex(mesh, line[2 * line.size() / 3])};
  return {nearestVertex(mesh, line.front()), nearestVertex(mesh, line.back())};
}

std::vector<core::Vec3> pathPoints(const core::Mesh& mesh,
                                   const std::vector<core::VertexId>& path) {
  std::vector<core::Vec3> points;
  points.reserve(path.size());
  for (core::VertexId v : path) points.push_back(mesh.point(v));
  return points;
}

std::vector<core::VertexId> seedsTwoRingsOff(const core::Mesh& mesh, const core::Polyline& line) {
  const double L = mesh.meanEdgeLength();
  const core::Vec3 p = line[line.size() / 4], q = line[line.size() / 4 + 1];
  const core::Vec3 n = mesh.vertexNormal(nearestVertex(mesh, p));
  const core::Vec3 across = n.cross(q - p).normalized();
  return {nearestVertex(mesh, p + 2.0 * L * across),
          nearestVertex(mesh, line[3 * line.size() / 4] - 2.0 * L * across)};
}

}  // namespace meshwire::test
