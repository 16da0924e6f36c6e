// libFuzzer target: the pre-flight checks that stand before VTK's readers (PLY, STL, VTP,
// legacy VTK) and the OBJ parser, on arbitrary bytes written to a scratch file (issue 7).
// Rejection must be core::InvalidMesh; an accepted OBJ must hold valid indices.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/mesh/errors.h"
#include "vtkfilters/mesh_file_checks.h"
#include "vtkfilters/obj_reader.h"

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
    const uint64_t bytes = vtk::checkReadableFile(path);
    switch (format) {
      case 0:
        vtk::validatePly(path, bytes);
        break;
      case 1:
        vtk::validateStl(path, bytes);
        break;
      case 2:
        vtk::validateVtp(path, bytes);
        break;
      case 3:
        vtk::validateLegacyVtk(path, bytes);
        break;
      default: {
        const vtk::FileGeometry g = vtk::readObj(path);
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
