// The region of a traced closed feature (paper 3.4; ARCHITECTURE.md, region cut-out), one function
// for the CLI and the GUI: cut along the refined curve where there is one, else the edge-loop
// triangles.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/region/curve_cut.h"
#include "core/region/region_cut.h"

namespace meshwire::core {

struct FeatureRegion {
  std::optional<CurveCutResult> cut;  // the region cut along the refined curve, when it worked
  std::vector<int> triangles;         // otherwise the edge-loop region's mesh triangles
  std::string fallback;  // why a given refined curve was not used (empty when it was, or none)
  std::string error;     // empty on success
  bool ok() const { return error.empty(); }
  size_t triangleCount() const { return cut ? cut->geometry.triangles.size() : triangles.size(); }
};

// closedLoop: the feature's vertex path (as regionInside takes it); refinedCurve: its refined
// closed curve or null. With a curve, the cut starts from a triangle around `inside` that the
// curve does not touch (else the edge-loop region's untouched triangle nearest to `inside`);
// when the cut fails (a curve through `inside`, one that does not separate the mesh, bad
// points) the edge-loop region is returned with the reason in `fallback`. Expected misses of
// the edge loop come back in `error`; throws InvalidArgument as regionInside does.
FeatureRegion featureRegion(const Mesh& mesh, const std::vector<VertexId>& closedLoop,
                            const std::vector<SurfacePoint>* refinedCurve, VertexId inside);

}  // namespace meshwire::core
