#include "core/sample/off_writer.h"

#include "core/sample/atomic_file.h"

namespace meshwire::core {

void writeOff(const std::string& path, const MeshGeometry& geometry) {
  writeFileAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "OFF\n%zu %zu 0\n", geometry.points.size(), geometry.triangles.size());
    for (const Vec3& p : geometry.points) std::fprintf(f, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    for (const Triangle& t : geometry.triangles) std::fprintf(f, "3 %d %d %d\n", t[0], t[1], t[2]);
  });
}

}  // namespace meshwire::core
