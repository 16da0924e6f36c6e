// The molar test fixture shared by the fissure and refinement quality tests: the generated
// molar (resolution 120) with optional height noise, and its fissures' seeds.
#pragma once

#include <vector>

#include "core/mesh/mesh.h"
#include "core/sample/sample_mesh.h"

namespace meshwire::test {

// `sample molar` at resolution 120, every vertex's height moved by up to +-noise L (uniform,
// fixed random seed; noise 0 leaves the generator's mesh untouched).
core::SampleMesh molarSample(double noise = 0.0);

// The mesh vertex nearest to p (brute force).
core::VertexId nearestVertex(const core::Mesh& mesh, const core::Vec3& p);

// Seeds for fissure f: its two ends; a closed fissure has no ends and gets three seeds a third
// of the way apart (two would close by the same path reversed), traced with --closed.
std::vector<core::VertexId> fissureSeeds(const core::Mesh& mesh, const core::SampleMesh& sample,
                                         size_t f);

// Clicks two rings off a feature line, across it: at its first-quarter point on one side and
// at its third-quarter point on the other (snapping has ground to cover from both).
std::vector<core::VertexId> seedsTwoRingsOff(const core::Mesh& mesh, const core::Polyline& line);

// The positions of a vertex path.
std::vector<core::Vec3> pathPoints(const core::Mesh& mesh, const std::vector<core::VertexId>& path);

}  // namespace meshwire::test
