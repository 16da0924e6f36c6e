// libFuzzer target: the OFF reader on arbitrary bytes. A well-formed result must be a
// mesh core::Mesh accepts; anything else must be core::InvalidMesh, never a crash.
#include <cmath>
#include <cstdint>
#include <string>

#include "core/mesh/errors.h"
#include "core/mesh/mesh.h"
#include "core/mesh/off_reader.h"

namespace meshwire::fuzz {

int fuzzOffReader(const uint8_t* data, size_t size) {
  using namespace meshwire::core;
  OffData off;
  try {
    off = parseOff("fuzz.off", std::string(reinterpret_cast<const char*>(data), size));
  } catch (const InvalidMesh&) {
    return 0;
  }
  // The reader's promises: finite points, in-range indices, no repeated index in a triangle,
  // colours for every vertex or none.
  const int n = static_cast<int>(off.geometry.points.size());
  for (const Vec3& p : off.geometry.points)
    if (!p.allFinite()) __builtin_trap();
  for (const Triangle& t : off.geometry.triangles) {
    for (int v : t)
      if (v < 0 || v >= n) __builtin_trap();
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) __builtin_trap();
  }
  if (off.geometry.triangles.empty()) __builtin_trap();
  if (!off.colors.empty() && off.colors.size() != off.geometry.points.size()) __builtin_trap();
  // So core::Mesh must accept it (non-manifold, duplicate and zero-area faces included).
  const Mesh mesh(std::move(off.geometry));
  if (!std::isfinite(mesh.meanEdgeLength())) __builtin_trap();
  return 0;
}

}  // namespace meshwire::fuzz

#ifndef MESHWIRE_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshwire::fuzz::fuzzOffReader(data, size);
}
#endif
