#include "core/sample/off_writer.h"

#include "core/mesh/errors.h"
#include "core/sample/atomic_file.h"

namespace meshwire::core {

void writeOff(const std::string& path, const MeshGeometry& geometry,
              const std::vector<std::array<uint8_t, 3>>& colors) {
  const bool colored = !colors.empty();
  if (colored && colors.size() != geometry.points.size())
    throw InvalidArgument("writeOff: one colour per point, or none");
  writeFileAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "%s\n%zu %zu 0\n", colored ? "COFF" : "OFF", geometry.points.size(),
                 geometry.triangles.size());
    for (size_t i = 0; i < geometry.points.size(); ++i) {
      const Vec3& p = geometry.points[i];
      if (colored)
        std::fprintf(f, "%.9g %.9g %.9g %d %d %d 255\n", p.x(), p.y(), p.z(), colors[i][0],
                     colors[i][1], colors[i][2]);
      else
        std::fprintf(f, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    }
    for (const Triangle& t : geometry.triangles) std::fprintf(f, "3 %d %d %d\n", t[0], t[1], t[2]);
  });
}

}  // namespace meshwire::core
