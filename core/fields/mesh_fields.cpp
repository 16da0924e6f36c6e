// Change-tracked field pipeline: AC -> BAC -> costs, each stage redone only when an option
// it reads changed (a weight change re-costs without touching curvature).
#include "core/fields/mesh_fields.h"

#include <algorithm>
#include <cmath>

#include "core/fields/approximate_curvature.h"
#include "core/fields/color_field.h"
#include "core/fields/curvature_blur.h"
#include "core/fields/edge_costs.h"
#include "core/fields/snap_guide.h"
#include "core/mesh/errors.h"
#include "core/mesh/phase_timer.h"

namespace meshwire::core {
namespace {

// 1M faces: a 24 MB array, about 500k vertices. The bench's 603k mesh and larger scans
// compute ring normals on the fly.
constexpr int kFaceNormalArrayMaxFaces = 1 << 20;

}  // namespace

float FieldSet::potential(VertexId v) const {
  return static_cast<float>(wz * featureMask[v] + wg * bac[v]);
}

MeshFields::MeshFields(const Mesh& mesh, FieldOptions options)
    : mesh_(mesh), options_(std::move(options)) {}

void MeshFields::setOptions(const FieldOptions& next) {
  if (next.curvature.kind != options_.curvature.kind && !acImposed_) curvatureValid_ = false;
  if (!(next.blur == options_.blur) && !bacImposed_) blurValid_ = false;
  if (!(next.cost == options_.cost)) costValid_ = false;
  options_ = next;
}

void MeshFields::setVertexColors(std::vector<std::array<uint8_t, 3>> colors) {
  colors_ = std::move(colors);
  colorValid_ = false;
  costValid_ = false;
}

void MeshFields::imposeField(FieldStage stage, std::vector<float> values) {
  if (stage == FieldStage::Costs) throw InvalidArgument("only curvature and blur can be imposed");
  const bool clear = values.empty();
  if (!clear && static_cast<int>(values.size()) != mesh_.vertexCount())
    throw InvalidArgument("imposed field: " + std::to_string(values.size()) + " values for " +
                          std::to_string(mesh_.vertexCount()) + " vertices");
  if (stage == FieldStage::Curvature) {
    if (clear && !acImposed_) return;
    acImposed_ = !clear;
    curvatureValid_ = !clear;
    if (!clear) {
      fields_.ac = std::move(values);
      fields_.snapGuide = snapGuideField(mesh_, fields_.ac);
    }
    if (!bacImposed_) blurValid_ = false;
  } else {
    if (clear && !bacImposed_) return;
    bacImposed_ = !clear;
    blurValid_ = !clear;
    if (!clear) fields_.bac = std::move(values);
  }
  costValid_ = false;
}

bool MeshFields::imposed(FieldStage stage) const {
  return stage == FieldStage::Curvature ? acImposed_ : stage == FieldStage::Blur && bacImposed_;
}

std::vector<float> normalizeImposedField(std::vector<float> values, int vertexCount,
                                         const std::string& what) {
  if (static_cast<int>(values.size()) != vertexCount)
    throw InvalidArgument(what + ": " + std::to_string(values.size()) + " values for " +
                          std::to_string(vertexCount) + " vertices");
  float largest = 0.0f;
  for (size_t v = 0; v < values.size(); ++v) {
    if (!std::isfinite(values[v]))
      throw InvalidArgument(what + ": vertex " + std::to_string(v) + " has a non-finite value");
    largest = std::max(largest, std::abs(values[v]));
  }
  for (float& x : values) x = largest > 0.0f ? std::abs(x) / largest : 0.0f;
  return values;
}

const FieldSet& MeshFields::update(FieldStage stage, const ProgressCallback& progress) {
  auto report = [&](double fraction) {
    if (progress && !progress(fraction)) throw Cancelled();
  };
  report(0.0);
  // Curvature, the noise estimate and the dihedral term read each face normal about three
  // times. On a scan-sized mesh they compute each ring's normals as they go (the same bits):
  // the array was 116 MB at 4.8M faces and the peak of a scan's open. Below that size the
  // array is cheap and computing once is faster (at 38k vertices 1.4 -> 3.5 ms for the noise
  // estimate alone without it), so the first stage that runs builds it for this pass; an empty
  // span tells the stages to compute ring normals themselves.
  const bool wantBlur = stage >= FieldStage::Blur, wantCosts = stage >= FieldStage::Costs;
  PhaseTimer phases;
  HugePageVector<Vec3> normals;
  auto faceNormals = [&]() -> std::span<const Vec3> {
    if (normals.empty() && mesh_.triangleCount() <= kFaceNormalArrayMaxFaces) {
      normals = faceNormalArray(mesh_);
      phases.mark("fields: face normals");
    }
    return normals;
  };
  if (!curvatureValid_) {  // never with an imposed ac: that one stays valid
    fields_.ac = approximateCurvature(mesh_, options_.curvature.kind, faceNormals());
    phases.mark("fields: curvature");
    fields_.snapGuide = snapGuideField(mesh_, fields_.ac);
    phases.mark("fields: snap guide");
    ++curvatureRuns_;
    curvatureValid_ = true;
    if (!bacImposed_) blurValid_ = false;
  }
  report(0.4);
  if (!wantBlur) return fields_;
  if (!blurValid_) {
    fields_.bac = blurCurvature(mesh_, fields_.ac, options_.blur);
    phases.mark("fields: blur");
    ++blurRuns_;
    blurValid_ = true;
    costValid_ = false;
  }
  report(0.6);
  if (!wantCosts) return fields_;
  // The colour field exists only while the term is on: 4 bytes a vertex otherwise saved.
  const bool colorOn = options_.cost.colorWeight > 0.0 && !colors_.empty();
  if (!colorOn && !fields_.colorEdge.empty()) {
    std::vector<float>().swap(fields_.colorEdge);
    colorValid_ = false;
  }
  if (colorOn && !colorValid_) {
    fields_.colorEdge = colorEdgeField(mesh_, colors_);
    phases.mark("fields: colour");
    ++colorRuns_;
    colorValid_ = true;
    costValid_ = false;
  }
  if (!costValid_) {
    storeCosts(
        fields_,
        computeEdgeCosts(mesh_, fields_.bac, options_.cost, faceNormals(), fields_.colorEdge),
        options_.cost);
    phases.mark("fields: costs");
    ++costRuns_;
    costValid_ = true;
  }
  report(1.0);
  return fields_;
}

}  // namespace meshwire::core
