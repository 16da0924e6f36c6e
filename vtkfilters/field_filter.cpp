// Shared RequestData of the field filters: state lookup, error containment, progress/abort.
#include "vtkfilters/field_filter.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/selected_field.h"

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
    // The array this stage reads stands for the stage before it (AC before the blur).
    const auto readStage = static_cast<core::FieldStage>(static_cast<int>(Stage()) - 1);
    StateCache cache{Cache, CacheIsOwn, MeshBuilds};
    const std::string field = InputField();
    vtkDataArray* selected = field.empty() ? nullptr : GetInputArrayToProcess(0, inputVector);
    ChosenState chosen = chooseState(this, selected, input, field, readStage, cache);
    Cache = cache.state;
    CacheIsOwn = cache.own;
    MeshBuilds = cache.builds;
    std::shared_ptr<MeshState> state = chosen.state;
    core::FieldOptions options = chosen.options;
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
