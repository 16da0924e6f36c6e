// libFuzzer target: the file readers of core/io through the file system (PLY, STL, OBJ) and the
// pre-flight checks that stand before VTK's readers (VTP, legacy VTK), on arbitrary bytes
// written to a scratch file. Rejection must be core::InvalidMesh; accepted geometry must hold
// finite points and valid indices.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/io/file_checks.h"
#include "core/io/obj.h"
#include "core/io/ply.h"
#include "core/io/stl.h"
#include "core/io/vtk_format_checks.h"
#include "core/mesh/errors.h"

namespace meshwire::fuzz {

// The first byte picks the format; the rest is the file.
int fuzzFileChecks(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kExtensions[] = {".ply", ".stl", ".vtp", ".vtk", ".obj"};
  const int format = data[0] % 5;
  static const std::string base = "/tmp/meshwire-fuzz-" + std::to_string(getpid());
  const std::string path = base + kExtensions[format];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    const uint64_t bytes = core::io::checkReadableFile(path);
    switch (format) {
      case 2:
        core::io::validateVtp(path, bytes);
        break;
      case 3:
        core::io::validateLegacyVtk(path, bytes);
        break;
      default: {
        const core::io::FileGeometry g = format == 0   ? core::io::readPly(path)
                                         : format == 1 ? core::io::readStl(path)
                                                       : core::io::readObj(path);
        for (const auto& p : g.points)
          if (!p.allFinite()) __builtin_trap();
        for (const auto& t : g.triangles)
          for (int v : t)
            if (v < 0 || v >= static_cast<int>(g.points.size())) __builtin_trap();
      }
    }
  } catch (const core::InvalidMesh&) {
  }
  return 0;
}

}  // namespace meshwire::fuzz

#ifndef MESHWIRE_FUZZ_REPLAY
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshwire::fuzz::fuzzFileChecks(data, size);
}
#endif
