// What every core/io reader promises about the geometry it accepts, as fuzz-target checks:
// finite points, indices in range, colours for every vertex or none, and a buildable mesh.
#pragma once

#include <cmath>
#include <string>

#include "core/io/load_mesh.h"
#include "core/mesh/errors.h"

namespace meshwire::fuzz {

// Traps on a broken promise; a mesh that loses every triangle to merging must be InvalidMesh.
inline void checkAcceptedGeometry(const std::string& path, core::io::FileGeometry g,
                                  bool mergedIdsAreFileIds) {
  const int n = static_cast<int>(g.points.size());
  for (const auto& p : g.points)
    if (!p.allFinite()) __builtin_trap();
  for (const auto& t : g.triangles)
    for (int v : t)
      if (v < 0 || v >= n) __builtin_trap();
  if (!g.colors.empty() && g.colors.size() != g.points.size()) __builtin_trap();
  try {
    const core::LoadedMesh loaded =
        core::io::buildLoadedMesh(path, std::move(g), mergedIdsAreFileIds);
    if (!std::isfinite(loaded.mesh.meanEdgeLength())) __builtin_trap();
    for (size_t i = 0; i < loaded.vertexOfFileId.size(); ++i) {
      const int v = loaded.vertexOfFileId[i];
      if (v < 0 || v >= loaded.mesh.vertexCount()) __builtin_trap();
      if (loaded.toFileId(v) > static_cast<int64_t>(i)) __builtin_trap();  // smallest id kept
    }
  } catch (const core::InvalidMesh&) {
  }
}

}  // namespace meshwire::fuzz
