// measureVertexPath and the measurement CSV.
#include "core/measure/measured_curve.h"

#include <cstdio>
#include <numbers>

#include "core/measure/curve_measure.h"
#include "core/mesh/errors.h"
#include "core/sample/atomic_file.h"

namespace meshwire::core {

MeasuredCurve measureVertexPath(const Mesh& mesh, const FieldSet& fields,
                                const std::vector<VertexId>& path, bool closed, int featureId,
                                const std::vector<int64_t>& fileIds) {
  MeasuredCurve out;
  out.featureId = featureId;
  out.curve = "raw";
  out.closed = closed;
  for (VertexId v : path) {
    out.points.push_back(mesh.point(v));
    out.meshVertex.push_back(fileIds.empty() ? v : fileIds[static_cast<size_t>(v)]);
    SurfaceSample sample;
    sample.vertex = v;
    out.ac.push_back(fieldAt(mesh, fields.ac, sample));
    out.bac.push_back(fieldAt(mesh, fields.bac, sample));
  }
  out.arc = arcLengths(out.points);
  out.turning = turningAngles(out.points, closed);
  return out;
}

void writeMeasurementCsv(const std::string& path, const std::vector<MeasuredCurve>& curves) {
  std::string text =
      "feature_id,kind,point,mesh_vertex_id,arc_length [model units],x [model units],"
      "y [model units],z [model units],ac [normalised 0-1],bac [normalised 0-1],"
      "turning_angle [deg]\n";
  constexpr double kDegrees = 180.0 / std::numbers::pi;
  char buffer[512];
  for (const MeasuredCurve& m : curves)
    for (size_t i = 0; i < m.points.size(); ++i) {
      const Vec3& p = m.points[i];
      std::snprintf(buffer, sizeof buffer,
                    "%d,%s,%zu,%lld,%.17g,%.17g,%.17g,%.17g,%.9g,%.9g,%.17g\n", m.featureId,
                    m.curve.c_str(), i, static_cast<long long>(m.meshVertex[i]), m.arc[i], p.x(),
                    p.y(), p.z(), m.ac[i], m.bac[i], m.turning[i] * kDegrees);
      text += buffer;
    }
  writeFileAtomically(path, [&](std::FILE* file) {
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size())
      throw IoError(path + ": write failed");
  });
}

}  // namespace meshwire::core
