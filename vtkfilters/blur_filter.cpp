// BAC as a pipeline stage.
#include "vtkfilters/blur_filter.h"

#include <vtkFloatArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "vtkfilters/polydata_convert.h"

// The filters are global classes (VTK's Python wrapper skips namespaced ones); their
// helpers stay in meshwire::vtk.
namespace core = meshwire::core;
using namespace meshwire::vtk;

vtkStandardNewMacro(vtkMeshWireBlurFilter);

vtkMeshWireBlurFilter::vtkMeshWireBlurFilter() {
  SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "AC");
}

void vtkMeshWireBlurFilter::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "BlurMode: " << BlurMode << " ("
     << core::toString(static_cast<core::BlurMode>(BlurMode)) << ")\n";
  os << indent << "Rings: " << Rings << "\n";
  os << indent << "Sigma: " << Sigma << "\n";
  os << indent << "UseTableSigma: " << (UseTableSigma ? "On" : "Off") << "\n";
}

void vtkMeshWireBlurFilter::ApplyOptions(core::FieldOptions& options) const {
  options.blur.mode = static_cast<core::BlurMode>(BlurMode);
  options.blur.rings = Rings;
  options.blur.sigma = UseTableSigma ? std::nullopt : std::optional<double>(Sigma);
}

void vtkMeshWireBlurFilter::Execute(MeshState& state, const core::FieldOptions& options,
                                    vtkPolyData*, vtkPolyData* output, vtkInformationVector*) {
  const core::FieldSet& fields = state.update(options, core::FieldStage::Blur);
  output->GetPointData()->AddArray(makeFloatArray("BAC", fields.bac));
  output->GetPointData()->SetActiveScalars("BAC");
}
