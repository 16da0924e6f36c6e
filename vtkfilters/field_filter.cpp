// Shared RequestData of the field filters: state lookup, error containment, progress/abort.
#include "vtkfilters/field_filter.h"

#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "vtkfilters/polydata_convert.h"

// The filters are global classes (VTK's Python wrapper skips namespaced ones); their
// helpers stay in meshwire::vtk.
namespace core = meshwire::core;
using namespace meshwire::vtk;

void vtkMeshWireFieldFilter::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "MeshBuilds: " << MeshBuilds << "\n";
  os << indent << "Cache: "
     << (Cache ? "a mesh of " + std::to_string(Cache->mesh().vertexCount()) + " vertices"
               : "(none)")
     << "\n";
}

std::shared_ptr<MeshState> vtkMeshWireFieldFilter::StateFor(vtkPolyData* input,
                                                            core::FieldOptions& options) {
  if (vtkMeshWireFieldState* upstream = vtkMeshWireFieldState::Find(input)) {
    options = upstream->Options;
    Cache = upstream->State;
    return Cache;
  }
  options = core::FieldOptions{};
  const GeometryKey key = geometryKey(input);
  if (Cache && Cache->key() == key) return Cache;
  Cache.reset();  // release the old mesh before building the new one
  Cache = std::make_shared<MeshState>(toCoreMesh(input), key);
  ++MeshBuilds;
  return Cache;
}

int vtkMeshWireFieldFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                        vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  auto clearOutputs = [&] {
    for (int port = 0; port < GetNumberOfOutputPorts(); ++port)
      if (vtkPolyData* out = vtkPolyData::GetData(outputVector, port)) {
        out->Initialize();
        out->GetInformation()->Remove(vtkMeshWireFieldState::KEY());
      }
  };
  if (!input || !output) {
    vtkErrorMacro(<< "no input mesh");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0) {  // nothing to do (an upstream failed or was aborted)
    clearOutputs();
    return 1;
  }
  try {
    core::FieldOptions options;
    std::shared_ptr<MeshState> state = StateFor(input, options);
    ApplyOptions(options);
    state->setProgress([this](double fraction) {
      UpdateProgress(fraction);
      return !GetAbortExecute();
    });
    output->CopyStructure(input);
    output->GetPointData()->PassData(input->GetPointData());
    output->GetCellData()->PassData(input->GetCellData());
    output->GetFieldData()->PassData(input->GetFieldData());
    Execute(*state, options, input, output, outputVector);
    state->setProgress({});
    vtkNew<vtkMeshWireFieldState> attached;
    attached->State = state;
    attached->Options = options;
    attached->Stage = Stage();
    output->GetInformation()->Set(vtkMeshWireFieldState::KEY(), attached);
    return 1;
  } catch (const core::Cancelled&) {
    if (Cache) Cache->setProgress({});
    clearOutputs();
    // Aborting is the user's choice, not a failure: empty outputs, no error.
    vtkDebugMacro(<< "cancelled (AbortExecute)");
    return 1;
  } catch (const std::exception& e) {
    if (Cache) Cache->setProgress({});
    clearOutputs();
    vtkErrorMacro(<< GetClassName() << " failed: " << e.what());
    return 0;
  }
}

