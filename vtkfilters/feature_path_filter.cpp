// Tracing and smoothing as a pipeline stage, reusing the upstream field state.
#include "vtkfilters/feature_path_filter.h"

#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "core/feature/feature_tracer.h"
#include "core/mesh/errors.h"
#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/selected_field.h"
#include "vtkfilters/traced_feature_export.h"

// The filters are global classes (VTK's Python wrapper skips namespaced ones); their
// helpers stay in meshwire::vtk.
namespace core = meshwire::core;
using namespace meshwire::vtk;

vtkStandardNewMacro(vtkMeshWireFeaturePathFilter);

vtkMeshWireFeaturePathFilter::vtkMeshWireFeaturePathFilter()
    : Seeds(vtkSmartPointer<vtkIdList>::New()) {
  SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "BAC");
}
vtkMeshWireFeaturePathFilter::~vtkMeshWireFeaturePathFilter() = default;

void vtkMeshWireFeaturePathFilter::SetSeeds(vtkIdList* seeds) {
  vtkNew<vtkIdList> copy;
  if (seeds) copy->DeepCopy(seeds);
  bool same = copy->GetNumberOfIds() == Seeds->GetNumberOfIds();
  for (vtkIdType i = 0; same && i < copy->GetNumberOfIds(); ++i)
    same = copy->GetId(i) == Seeds->GetId(i);
  if (same) return;
  Seeds->DeepCopy(copy);
  Modified();
}

vtkIdList* vtkMeshWireFeaturePathFilter::GetSeeds() { return Seeds; }

void vtkMeshWireFeaturePathFilter::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "Seeds:";
  for (vtkIdType i = 0; i < Seeds->GetNumberOfIds(); ++i) os << " " << Seeds->GetId(i);
  os << "\n"
     << indent << "Method: " << Method << " ("
     << core::toString(static_cast<core::WrapMethod>(Method)) << ")\n";
  os << indent << "Closed: " << (Closed ? "On" : "Off") << "\n";
  os << indent << "Snap: " << (Snap ? "On" : "Off") << "\n";
  os << indent << "Refine: " << core::toString(static_cast<core::RefineMode>(Refine)) << "\n";
  os << indent << "Retrace: " << core::toString(static_cast<core::RetraceMode>(Retrace)) << "\n";
  os << indent << "SmoothMode: " << SmoothMode << " ("
     << core::smoothModeName(static_cast<core::SmoothMode>(SmoothMode)) << ")\n";
  os << indent << "SampleSpacing: " << SampleSpacing << "\n";
  os << indent << "WindowEdges: " << WindowEdges << "\n";
  os << indent << "Window: " << Window << "\n";
  os << indent << "UseAbsoluteWindow: " << (UseAbsoluteWindow ? "On" : "Off") << "\n";
  os << indent << "MeshBuilds: " << MeshBuilds << "\n";
}

int vtkMeshWireFeaturePathFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                              vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output) {
    vtkErrorMacro(<< "no input mesh");
    return 0;
  }
  output->Initialize();
  if (input->GetNumberOfPoints() == 0) return 1;
  try {
    // Input array 0 (default "BAC") is the feature strength the costs are computed from.
    StateCache cache{Cache, CacheIsOwn, MeshBuilds};
    ChosenState chosen = chooseState(this, GetInputArrayToProcess(0, inputVector), input, "BAC",
                                     core::FieldStage::Blur, cache);
    Cache = cache.state;
    CacheIsOwn = cache.own;
    MeshBuilds = cache.builds;
    const core::FieldOptions options = chosen.options;
    std::shared_ptr<MeshState> state = chosen.state;
    state->setProgress([this](double fraction) {
      UpdateProgress(0.5 * fraction);
      return !GetAbortExecute();
    });
    const core::FieldSet& fields = state->update(options, core::FieldStage::Costs);
    state->setProgress({});
    const core::Mesh& mesh = state->mesh();

    // The CLI's trace and the GUI run this same snap -> wrap -> smooth code.
    core::FeatureRequest request;
    request.method = static_cast<core::WrapMethod>(Method);
    request.closed = Closed;
    request.cursorMode = request.method == core::WrapMethod::Livelane;
    request.snap = Snap;
    request.refine.mode = static_cast<core::RefineMode>(Refine);
    request.retrace.mode = static_cast<core::RetraceMode>(Retrace);
    request.cost = options.cost;
    request.windowRadius = UseAbsoluteWindow ? Window : WindowEdges * mesh.meanEdgeLength();
    request.smooth.mode = static_cast<core::SmoothMode>(SmoothMode);
    if (SampleSpacing > 0) request.smooth.sampleSpacing = SampleSpacing;
    std::vector<core::VertexId> seeds;
    for (vtkIdType i = 0; i < Seeds->GetNumberOfIds(); ++i) {
      const vtkIdType id = Seeds->GetId(i);
      if (id < 0 || id >= mesh.vertexCount())
        throw core::InvalidArgument("seed " + std::to_string(id) +
                                    " is not a vertex (the mesh has " +
                                    std::to_string(mesh.vertexCount()) + ")");
      seeds.push_back(static_cast<core::VertexId>(id));
    }
    if (seeds.size() < 2) throw core::InvalidArgument("the feature needs at least two seeds");
    core::FeatureTracer tracer(mesh, fields, request);
    const core::TracedFeature traced = tracer.trace(seeds);
    if (!traced.trace.found) throw core::InvalidArgument("no path: " + traced.trace.noPathReason);
    if (GetAbortExecute()) throw core::Cancelled();
    UpdateProgress(0.75);
    const ExportFeature feature = toExportFeature(traced);

    std::vector<int64_t> fileIds;
    if (auto* ids = vtkIdTypeArray::SafeDownCast(input->GetPointData()->GetArray("FileId"));
        ids && ids->GetNumberOfTuples() == mesh.vertexCount()) {
      fileIds.resize(static_cast<size_t>(mesh.vertexCount()));
      for (vtkIdType v = 0; v < ids->GetNumberOfTuples(); ++v)
        fileIds[static_cast<size_t>(v)] = ids->GetValue(v);
    }
    ExportParameters parameters;
    parameters.fields = options;
    if (UseAbsoluteWindow) parameters.window = Window;
    parameters.windowEdges = WindowEdges;
    parameters.smooth = core::smoothModeName(request.smooth.mode);
    parameters.refine = core::toString(request.refine.mode);
    parameters.retrace = core::toString(request.retrace.mode);
    vtkSmartPointer<vtkPolyData> lines =
        buildFeaturePolyData(mesh, fileIds, fields.bac, {feature}, parameters);
    output->ShallowCopy(lines);
    UpdateProgress(1.0);
    return 1;
  } catch (const core::Cancelled&) {
    if (Cache) Cache->setProgress({});
    output->Initialize();
    return 1;
  } catch (const std::exception& e) {
    if (Cache) Cache->setProgress({});
    output->Initialize();
    vtkErrorMacro(<< "feature path failed: " << e.what());
    return 0;
  }
}
