// The second pass of the wrapping methods on noisy scans (beyond paper 3.4.2): each run of a
// feature traced again inside its band, following the crease its profile fit found.
#pragma once

#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/retrace/crease_profile_fit.h"
#include "core/wrap/feature_path.h"

namespace meshwire::core {

// `auto` (the default): every run where the mesh reads height noise (estimateNoise at 1% of
// L or more, the gate of the noise-scaled costs); on a noise-free mesh, the runs whose first
// path crosses triangles (RetraceOptions' clean-mesh gate), so the creases of CAD meshes, which
// are mesh edges the first path follows exactly, keep their paths bit for bit. `on` and `off`
// force it.
enum class RetraceMode { Auto, On, Off };
std::string toString(RetraceMode mode);                 // "auto", "on", "off"
RetraceMode parseRetraceMode(const std::string& name);  // throws InvalidArgument

struct RetraceOptions {
  RetraceMode mode = RetraceMode::Auto;
  ProfileFitOptions fit;
  // A segment whose profile kinks less than this (median F of its stations) keeps its first
  // path: there is no crease beside it to follow (a painted line, a smooth patch).
  double minKinkF = 4.0;
  // On a noise-free mesh (auto), a run is re-traced only where it is at least this long (two
  // fit windows' half-lengths: shorter, its stations' windows are mostly past its ends) and
  // fewer than this share of its edges carry their triangles' bend (bendCarryingEdgeShare:
  // about 1 on a CAD crease, at most 0.30 on scan-part's creases at noise 0).
  double minCleanRunEdges = 16.0;
  double maxCleanBendCarryingShare = 0.4;
};

// Which runs `mode` re-traces on this mesh (reads the noise for Auto: about 4096 one-rings).
enum class RetraceScope { None, EveryRun, RunsAcrossTriangles };
RetraceScope retraceScope(const Mesh& mesh, RetraceMode mode);

// Whether a run on a noise-free mesh is re-traced by auto (the clean-mesh gate above).
bool runCrossesTriangles(const Mesh& mesh, std::span<const VertexId> run,
                         const RetraceOptions& options = {});

// The path from segment.front() to segment.back() minimising the integral of
// (d / L)^2 + 0.01 over the band, d the distance to the fitted crease (the oracle of the
// scan-accuracy tests with the analytic line replaced by the fit). The segment itself where
// the profile does not kink (minKinkF) or it has fewer than three vertices. Vertices in
// `avoid` (the feature's other segments) are not entered, except the segment's own two ends;
// where that leaves no route in the band, the segment itself.
std::vector<VertexId> retraceSegment(const Mesh& mesh, std::span<const VertexId> segment,
                                     const RetraceOptions& options = {},
                                     const std::unordered_set<VertexId>& avoid = {});

// Every run of the feature re-traced within retraceScope: a run is the segments between two
// user seeds (every segment for scissors and livewire). User seeds and their points are kept;
// livelane's automatic seeds inside a run move to the re-traced run's vertices nearest to them,
// in order (where they do not fall in order the run keeps its segments). Runs whose segments
// all equal, or are stretches of, one of `traced` (an editor's earlier result: an inserted seed
// splits a segment) are kept as they are: a re-traced run traced again would drift, and an
// edit touches one or two segments. A re-traced run stays off the other segments' vertices,
// so a simple feature stays simple.
FeaturePath retraceFeature(const Mesh& mesh, FeaturePath feature,
                           const RetraceOptions& options = {},
                           std::span<const std::vector<VertexId>> traced = {});

}  // namespace meshwire::core
