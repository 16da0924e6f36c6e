// The per-mesh fields of paper sections 3.2-3.3 with change tracking: AC -> BAC -> costs.
// Changing a weight recomputes the costs only; changing the curvature kind recomputes all.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/fields/field_options.h"
#include "core/mesh/mesh.h"

namespace meshwire::core {

// Everything wrapping and snapping read. Arrays are indexed by VertexId or EdgeId (CSR).
struct FieldSet : Eq5Weights {       // the eq. 5 weights the fields were computed with
  std::vector<float> ac;             // normalised approximate curvature, [0, 1]
  std::vector<float> bac;            // blurred AC ([0, 1] except in paper blur mode)
  std::vector<float> snapGuide;      // wide smoothing of AC that guides snapping coarse-to-fine
  std::vector<float> colorEdge;      // colour edge field, [0, 1]; empty with the colour term off
  std::vector<uint8_t> featureMask;  // fz: BAC > threshold
  // Eq. 5 cost(u, v) per directed edge, only when someone stores it: MeshFields leaves it
  // empty (24 bytes a vertex on a scan) and readers evaluate edgeCost() (edge_costs.h) with the
  // weights below; a caller may fill it to impose its own costs (snapping then reads it).
  std::vector<float> cost;
  std::vector<float> weight;  // wrapping weight W per directed edge (the chosen --cost)
  // MAX_COST, the largest eq. 5 cost over all edges, in `paper` mode (its weights and its
  // refinement density read it); 0 in the other modes, which never evaluate eq. 5 per edge.
  float maxCost = 0.0f;
  // Snapping potential F(v) = wz fz(v) + wg fg(v) (ALGORITHMS.md section 4).
  float potential(VertexId v) const;
};

// Progress in [0, 1]; return false to cancel (the computation then throws Cancelled).
using ProgressCallback = std::function<bool(double)>;

struct Cancelled : std::exception {
  const char* what() const noexcept override { return "computation cancelled"; }
};

// The stages of the field pipeline, in order: each needs the ones before it.
enum class FieldStage {
  Curvature = 1,  // ac (paper 3.2) and the snap guide field
  Blur = 2,       // + bac (3.2.1)
  Costs = 3,      // + featureMask, the wrapping weights (3.3)
};

// The one field cache: the GUI's session, the CLI and the VTK filters' shared state all hold
// one. Recomputes only what an option change invalidates. Not thread-safe; one per mesh.
class MeshFields {
 public:
  explicit MeshFields(const Mesh& mesh, FieldOptions options = {});

  void setOptions(const FieldOptions& options);
  // Per-vertex colours for the colour term (CostOptions::colorWeight); empty = none.
  void setVertexColors(std::vector<std::array<uint8_t, 3>> colors);
  bool hasVertexColors() const { return !colors_.empty(); }
  const FieldOptions& options() const { return options_; }
  // A caller's own per-vertex values in place of a computed stage (a VTK filter's selected
  // input array, e.g. vtkCurvatures' mean curvature): FieldStage::Curvature replaces ac (the
  // blur and snap guide are then computed from it), FieldStage::Blur replaces bac (the costs
  // read it). Values must be finite and in [0, 1] (normalizeImposedField); the stage then
  // ignores its options until imposeField(stage, {}) returns it to computing.
  void imposeField(FieldStage stage, std::vector<float> values);
  bool imposed(FieldStage stage) const;
  // Brings the fields up to date through `stage` (the later ones may be stale) and returns
  // them; update() brings every stage up to date.
  const FieldSet& update(FieldStage stage, const ProgressCallback& progress = {});
  const FieldSet& update(const ProgressCallback& progress = {}) {
    return update(FieldStage::Costs, progress);
  }
  // The fields as last brought up to date (stages not yet computed are empty).
  const FieldSet& fields() const { return fields_; }
  const Mesh& mesh() const { return mesh_; }

  // How often each stage ran (tests check that a weight change does not redo curvature).
  int curvatureRuns() const { return curvatureRuns_; }
  int blurRuns() const { return blurRuns_; }
  int costRuns() const { return costRuns_; }
  int colorRuns() const { return colorRuns_; }

 private:
  const Mesh& mesh_;
  FieldOptions options_;
  FieldSet fields_;
  std::vector<std::array<uint8_t, 3>> colors_;
  bool curvatureValid_ = false, blurValid_ = false, costValid_ = false, colorValid_ = false;
  bool acImposed_ = false, bacImposed_ = false;
  int curvatureRuns_ = 0, blurRuns_ = 0, costRuns_ = 0, colorRuns_ = 0;
};

// |x| / max |x| of a caller's per-vertex field (curvature signs mean concave or convex, both
// features); all zeros stay zeros. Throws InvalidArgument naming the first non-finite value's
// vertex, or a size that is not the vertex count. `what` names the field in the message.
std::vector<float> normalizeImposedField(std::vector<float> values, int vertexCount,
                                         const std::string& what);

}  // namespace meshwire::core
