// Decodes fuzzer bytes into a small mesh plus algorithm parameters, so every byte
// string is a valid request: the fuzzer then explores meshes, not decoding failures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/feature/feature_tracer.h"
#include "core/fields/field_options.h"
#include "core/mesh/mesh_types.h"

namespace meshwire::fuzz {

struct FuzzCase {
  core::MeshGeometry geometry;  // coordinates on a coarse lattice: duplicates, zero areas
  core::FieldOptions fields;
  core::FeatureRequest request;
  std::vector<core::VertexId> vertices;  // seeds (or the livelane cursor walk)
  std::vector<uint8_t> liveOps;          // LivePath operations, one byte each
};

// Layout: [nv-3][options x6][nseeds] then nv*3 coordinate bytes, seed bytes, op bytes and
// triangles (3 bytes each) from whatever remains. Too short an input gives no triangles.
FuzzCase decodeFuzzCase(const uint8_t* data, size_t size);

}  // namespace meshwire::fuzz
