// OFF as file geometry: the points, fan triangles and colours of core::readOff.
#include "core/io/off.h"

#include "core/mesh/off_reader.h"

namespace meshwire::core::io {

FileGeometry readOffFile(const std::string& path) {
  OffData off = readOff(path);
  FileGeometry geometry;
  geometry.points = std::move(off.geometry.points);
  geometry.triangles = std::move(off.geometry.triangles);
  geometry.colors = std::move(off.colors);
  return geometry;
}

}  // namespace meshwire::core::io
