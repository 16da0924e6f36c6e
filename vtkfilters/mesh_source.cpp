// The core mesh as vtkPolyData without copying its points and triangles, with the field cache
// attached for the filters downstream.
#include "vtkfilters/mesh_source.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationObjectBaseKey.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <type_traits>

#include "vtkfilters/mesh_state.h"

namespace core = meshwire::core;

namespace {

// Keeps what a wrapped array points into alive for as long as the array lives (it sits in the
// array's information, which every pipeline copy of the array shares).
class vtkMeshWireArrayOwner : public vtkObject {
 public:
  static vtkMeshWireArrayOwner* New();
  vtkTypeMacro(vtkMeshWireArrayOwner, vtkObject) static vtkInformationObjectBaseKey* KEY() {
    static vtkInformationObjectBaseKey* key =
        new vtkInformationObjectBaseKey("MESHWIRE_ARRAY_OWNER", "vtkMeshWireArrayOwner");
    return key;
  }
  std::shared_ptr<const void> Owner;
};
vtkStandardNewMacro(vtkMeshWireArrayOwner);

// Wraps `count` values at `data` (save = 1: VTK never frees them) and ties `owner` to the array.
template <typename Array, typename Value>
vtkSmartPointer<Array> wrap(const Value* data, vtkIdType count, int components,
                            const std::shared_ptr<const void>& owner) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetNumberOfComponents(components);
  // VTK's arrays are mutable; nothing in MeshWire's pipeline writes the mesh's own arrays.
  using Stored = typename Array::ValueType;
  static_assert(sizeof(Stored) == sizeof(Value));
  array->SetArray(reinterpret_cast<Stored*>(const_cast<Value*>(data)), count * components, 1);
  vtkNew<vtkMeshWireArrayOwner> keeper;
  keeper->Owner = owner;
  array->GetInformation()->Set(vtkMeshWireArrayOwner::KEY(), keeper);
  return array;
}

}  // namespace

vtkStandardNewMacro(vtkMeshWireMeshSource);

vtkMeshWireMeshSource::vtkMeshWireMeshSource() { SetNumberOfInputPorts(0); }

void vtkMeshWireMeshSource::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "Vertices: " << (Mesh ? Mesh->mesh.vertexCount() : 0) << "\n";
  os << indent << "Shared fields: " << (Fields ? "yes" : "no") << "\n";
}

void vtkMeshWireMeshSource::SetMesh(std::shared_ptr<const core::LoadedMesh> mesh,
                                    std::shared_ptr<core::MeshFields> fields) {
  Mesh = std::move(mesh);
  Fields = std::move(fields);
  Geometry = nullptr;
  Modified();
}

void vtkMeshWireMeshSource::SetFieldOptions(const core::FieldOptions& options) {
  Options = options;
  Modified();
}

namespace {

vtkSmartPointer<vtkPolyData> wrapGeometry(const std::shared_ptr<const core::LoadedMesh>& loaded) {
  const core::Mesh& mesh = loaded->mesh;
  const std::shared_ptr<const void> owner = loaded;
  const vtkIdType n = mesh.vertexCount(), t = mesh.triangleCount();
  static_assert(sizeof(core::Vec3) == 3 * sizeof(double));
  static_assert(sizeof(core::Triangle) == 3 * sizeof(int32_t));
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetData(wrap<vtkDoubleArray>(mesh.points().data()->data(), n, 3, owner));
  // 32-bit cells: the connectivity is the triangle array itself, the offsets 4 bytes a cell.
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(t + 1);
  int32_t* o = offsets->GetPointer(0);
  for (vtkIdType f = 0; f <= t; ++f) o[f] = static_cast<int32_t>(3 * f);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets,
                 wrap<vtkTypeInt32Array>(mesh.triangles().data()->data(), 3 * t, 1, owner));
  data->SetPoints(points);
  data->SetPolys(polys);
  static_assert(sizeof(vtkIdType) == sizeof(int64_t));
  if (loaded->fileIdOfVertex.size() == static_cast<size_t>(n)) {
    auto fileIds = wrap<vtkIdTypeArray>(loaded->fileIdOfVertex.data(), n, 1, owner);
    fileIds->SetName("FileId");
    data->GetPointData()->AddArray(fileIds);
  }
  if (loaded->vertexColors.size() == static_cast<size_t>(n)) {
    auto rgb = wrap<vtkUnsignedCharArray>(loaded->vertexColors.data()->data(), n, 3, owner);
    rgb->SetName("RGB");
    data->GetPointData()->SetScalars(rgb);
  }
  return data;
}

}  // namespace

int vtkMeshWireMeshSource::RequestData(vtkInformation*, vtkInformationVector**,
                                       vtkInformationVector* outputVector) {
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!output) return 0;
  output->Initialize();
  output->GetInformation()->Remove(vtkMeshWireFieldState::KEY());
  if (!Mesh) return 1;
  try {
    if (!Geometry) Geometry = wrapGeometry(Mesh);
    output->ShallowCopy(Geometry);
    if (Fields) {
      const std::shared_ptr<const core::Mesh> shared(Mesh, &Mesh->mesh);
      vtkNew<vtkMeshWireFieldState> state;
      state->State = std::make_shared<meshwire::vtk::MeshState>(shared, Fields,
                                                                meshwire::vtk::geometryKey(output));
      state->Options = Options;
      output->GetInformation()->Set(vtkMeshWireFieldState::KEY(), state);
    }
    return 1;
  } catch (const std::exception& e) {
    output->Initialize();
    vtkErrorMacro(<< "vtkMeshWireMeshSource failed: " << e.what());
    return 0;
  }
}
