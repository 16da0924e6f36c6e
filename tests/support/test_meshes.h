// Shared fixtures: analytic meshes built in code (spheres, cubes, fans, planes) and access
// to Debian's CGAL sample meshes, extracted on demand from libcgal-demo's data.tar.gz.
#pragma once

#include "core/mesh/mesh.h"

#include <string>

namespace meshwire::test {

// Icosphere of the given radius, `subdivisions` times Loop-free midpoint-refined and projected.
core::MeshGeometry icosphere(double radius, int subdivisions);
// Axis-aligned cube [0,size]^3, each face split into n x n quads, each quad into 2 triangles.
core::MeshGeometry cube(double size, int n);
// Planar grid [0,nx]x[0,ny] at z = 0, unit spacing, alternating diagonals if `alternate`.
core::MeshGeometry grid(int nx, int ny, bool alternate = false);
// A centre vertex 0 surrounded by k ring vertices on a circle of radius r at heights z[i].
core::MeshGeometry fan(int k, double r, double centreHeight);

// Path to a CGAL sample mesh ("fandisk.off"), extracting it on first use; empty string if
// libcgal-demo is not installed (callers GTEST_SKIP with that reason).
std::string cgalMesh(const std::string& name);

}  // namespace meshwire::test
