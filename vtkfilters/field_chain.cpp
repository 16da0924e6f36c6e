// The display's filter chain, configured from the GUI session's field options.
#include "vtkfilters/field_chain.h"

#include <vtkPolyData.h>

namespace meshwire::vtk {

FieldChain::FieldChain() {
  curvature_->SetInputConnection(source_->GetOutputPort());
  blur_->SetInputConnection(curvature_->GetOutputPort());
  cost_->SetInputConnection(blur_->GetOutputPort());
  // The display needs port 0 only; the edge lines would double the memory of a scan.
  cost_->GenerateEdgesOff();
}

void FieldChain::setMesh(std::shared_ptr<const core::LoadedMesh> mesh,
                         std::shared_ptr<core::MeshFields> fields) {
  source_->SetMesh(std::move(mesh), std::move(fields));
}

void FieldChain::configure(const core::FieldOptions& options) {
  source_->SetFieldOptions(options);
  curvature_->SetCurvatureKind(options.curvature.kind);
  blur_->SetBlurMode(options.blur.mode);
  blur_->SetRings(options.blur.rings);
  blur_->SetUseTableSigma(!options.blur.sigma.has_value());
  if (options.blur.sigma) blur_->SetSigma(*options.blur.sigma);
  cost_->SetWz(options.cost.wz);
  cost_->SetWd(options.cost.wd);
  cost_->SetWg(options.cost.wg);
  cost_->SetThreshold(options.cost.threshold);
  cost_->SetCostMode(options.cost.mode);
  cost_->SetUseModeLengthWeight(!options.cost.lengthWeight.has_value());
  if (options.cost.lengthWeight) cost_->SetLengthWeight(*options.cost.lengthWeight);
  cost_->SetColorWeight(options.cost.colorWeight);
}

vtkPolyData* FieldChain::meshOutput() {
  source_->Update();
  return source_->GetOutput();
}

vtkPolyData* FieldChain::fieldOutput() {
  cost_->Update();
  return cost_->GetOutput();
}

}  // namespace meshwire::vtk
