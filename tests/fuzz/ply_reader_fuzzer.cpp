// libFuzzer target: the native PLY reader (core/io/ply.h) on arbitrary bytes in memory. A
// rejection must be core::InvalidMesh; accepted geometry must keep the readers' promises.
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/ply.h"
#include "core/mesh/errors.h"
#include "tests/fuzz/mesh_reader_check.h"

namespace meshwire::fuzz {

int fuzzPlyReader(const uint8_t* data, size_t size) {
  const std::string path = "fuzz.ply";
  core::io::FileGeometry g;
  try {
    g = core::io::parsePly(path, std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const core::InvalidMesh&) {
    return 0;
  }
  checkAcceptedGeometry(path, std::move(g), false);
  return 0;
}

}  // namespace meshwire::fuzz

#ifndef MESHWIRE_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshwire::fuzz::fuzzPlyReader(data, size);
}
#endif
