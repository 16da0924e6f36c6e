// AC as a pipeline stage.
#include "vtkfilters/curvature_filter.h"

#include <vtkFloatArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "vtkfilters/polydata_convert.h"

// The filters are global classes (VTK's Python wrapper skips namespaced ones); their
// helpers stay in meshwire::vtk.
namespace core = meshwire::core;
using namespace meshwire::vtk;

vtkStandardNewMacro(vtkMeshWireCurvatureFilter);

void vtkMeshWireCurvatureFilter::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "CurvatureKind: " << CurvatureKind << " ("
     << core::toString(static_cast<core::CurvatureKind>(CurvatureKind)) << ")\n";
}

void vtkMeshWireCurvatureFilter::ApplyOptions(core::FieldOptions& options) const {
  options.curvature.kind = static_cast<core::CurvatureKind>(CurvatureKind);
}

void vtkMeshWireCurvatureFilter::Execute(MeshState& state, const core::FieldOptions& options,
                                         vtkPolyData*, vtkPolyData* output, vtkInformationVector*) {
  const core::FieldSet& fields = state.updateCurvature(options);
  output->GetPointData()->AddArray(makeFloatArray("AC", fields.ac));
  output->GetPointData()->SetActiveScalars("AC");
}

