// Costs as a pipeline stage, with the directed values made visible on the edges.
#include "vtkfilters/cost_filter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <limits>

#include "core/fields/edge_costs.h"
#include "vtkfilters/polydata_convert.h"

// The filters are global classes (VTK's Python wrapper skips namespaced ones); their
// helpers stay in meshwire::vtk.
namespace core = meshwire::core;
using namespace meshwire::vtk;

vtkStandardNewMacro(vtkMeshWireCostFilter);

vtkMeshWireCostFilter::vtkMeshWireCostFilter() {
  SetNumberOfOutputPorts(2);
  SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "BAC");
}

vtkPolyData* vtkMeshWireCostFilter::GetEdgeOutput() { return GetOutput(1); }

void vtkMeshWireCostFilter::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "Wz: " << Wz << "\n" << indent << "Wd: " << Wd << "\n";
  os << indent << "Wg: " << Wg << "\n" << indent << "Threshold: " << Threshold << "\n";
  os << indent << "CostMode: " << CostMode << " ("
     << core::toString(static_cast<core::CostMode>(CostMode)) << ")\n";
  os << indent << "LengthWeight: " << LengthWeight << "\n";
  os << indent << "UseModeLengthWeight: " << (UseModeLengthWeight ? "On" : "Off") << "\n";
  os << indent << "ColorWeight: " << ColorWeight << "\n";
  os << indent << "GenerateEdges: " << (GenerateEdges ? "On" : "Off") << "\n";
}

void vtkMeshWireCostFilter::ApplyOptions(core::FieldOptions& options) const {
  options.cost.wz = Wz;
  options.cost.wd = Wd;
  options.cost.wg = Wg;
  options.cost.threshold = Threshold;
  options.cost.mode = static_cast<core::CostMode>(CostMode);
  options.cost.lengthWeight =
      UseModeLengthWeight ? std::nullopt : std::optional<double>(LengthWeight);
  options.cost.colorWeight = ColorWeight;
}

void vtkMeshWireCostFilter::Execute(MeshState& state, const core::FieldOptions& options,
                                    vtkPolyData* input, vtkPolyData* output,
                                    vtkInformationVector* outputVector) {
  // The colour term reads the input's "RGB" where the cache has no colours of its own yet
  // (a state built from this filter's input; the mesh source's cache has the scan's).
  if (options.cost.colorWeight > 0.0 && !state.fields().hasVertexColors())
    if (auto* rgb = vtkUnsignedCharArray::SafeDownCast(input->GetPointData()->GetArray("RGB"));
        rgb && rgb->GetNumberOfComponents() == 3 &&
        rgb->GetNumberOfTuples() == input->GetNumberOfPoints()) {
      std::vector<std::array<uint8_t, 3>> colors(static_cast<size_t>(rgb->GetNumberOfTuples()));
      for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
        for (int c = 0; c < 3; ++c) colors[static_cast<size_t>(i)][c] = rgb->GetValue(3 * i + c);
      state.setVertexColors(std::move(colors));
    }
  const core::FieldSet& fields = state.update(options, core::FieldStage::Costs);
  if (!GenerateEdges) {
    output->GetPointData()->AddArray(makeByteArray("FeatureMask", fields.featureMask));
    vtkPolyData::GetData(outputVector, 1)->Initialize();
    return;
  }
  const core::Mesh& mesh = state.mesh();
  // Build the edge output completely before touching any output, so a failure leaves none.
  auto edges = vtkSmartPointer<vtkPolyData>::New();
  edges->SetPoints(input->GetPoints());
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType edgeCount = mesh.undirectedEdgeCount();
  lines->AllocateExact(edgeCount, 2 * edgeCount);
  auto array = [&](const char* name) {
    auto a = vtkSmartPointer<vtkFloatArray>::New();
    a->SetName(name);
    a->Allocate(edgeCount);
    return a;
  };
  auto costForward = array("CostForward"), costBackward = array("CostBackward");
  auto weightForward = array("WeightForward"), weightBackward = array("WeightBackward");
  // Eq. 5 is not kept by the fields; evaluated here, for the arrays this view shows.
  const std::vector<float> cost = core::edgeCostArray(mesh, fields);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (core::VertexId u = 0; u < mesh.vertexCount(); ++u) {
    for (core::EdgeId e = mesh.edgeBegin(u); e < mesh.edgeEnd(u); ++e) {
      const core::VertexId v = mesh.edgeTarget(e);
      if (v <= u) continue;
      const core::EdgeId back = mesh.findEdge(v, u);
      const vtkIdType ids[2] = {u, v};
      lines->InsertNextCell(2, ids);
      costForward->InsertNextValue(cost[e]);
      weightForward->InsertNextValue(fields.weight[e]);
      costBackward->InsertNextValue(back >= 0 ? cost[back] : nan);
      weightBackward->InsertNextValue(back >= 0 ? fields.weight[back] : nan);
    }
  }
  edges->SetLines(lines);
  edges->GetCellData()->AddArray(costForward);
  edges->GetCellData()->AddArray(costBackward);
  edges->GetCellData()->AddArray(weightForward);
  edges->GetCellData()->AddArray(weightBackward);
  edges->GetCellData()->SetActiveScalars("WeightForward");

  output->GetPointData()->AddArray(makeByteArray("FeatureMask", fields.featureMask));
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(edges);
}
