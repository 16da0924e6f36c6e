// One feature curve measured point by point (arc length, AC and BAC of paper 3.2, turning) and
// its CSV: the rows `meshwire-cli measure --csv` and the GUI's Features panel both write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/fields/mesh_fields.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

struct MeasuredCurve {
  int featureId = 0;
  std::string curve;  // "raw", "refined" or "smoothed"
  bool closed = false;
  Polyline points;
  std::vector<int64_t> meshVertex;  // file vertex id, -1 for points off vertices
  std::vector<double> arc, ac, bac, turning;  // turning in radians
};

// A feature's vertex path measured on its mesh (`fileIds` maps mesh vertices to the file's
// ids; empty: the mesh's own). A closed path ends with its first vertex again.
MeasuredCurve measureVertexPath(const Mesh& mesh, const FieldSet& fields,
                                const std::vector<VertexId>& path, bool closed, int featureId,
                                const std::vector<int64_t>& fileIds = {});

// One row a point, a header naming every column with its unit; written atomically. Throws
// IoError naming the path.
void writeMeasurementCsv(const std::string& path, const std::vector<MeasuredCurve>& curves);

}  // namespace meshwire::core
