// core::Mesh <-> vtkPolyData with point ids preserved in both directions.
#include "vtkfilters/polydata_convert.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "core/mesh/coordinate_check.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::vtk {

vtkSmartPointer<vtkPolyData> toPolyData(const core::Mesh& mesh) {
  const vtkIdType n = mesh.vertexCount();
  auto coords = vtkSmartPointer<vtkDoubleArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const core::Vec3& p = mesh.point(static_cast<core::VertexId>(i));
    coords->SetTypedTuple(i, p.data());
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);

  const vtkIdType t = mesh.triangleCount();
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(t + 1);
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfValues(3 * t);
  for (vtkIdType f = 0; f < t; ++f) {
    const core::Triangle& tri = mesh.triangle(static_cast<int>(f));
    offsets->SetValue(f, 3 * f);
    for (int k = 0; k < 3; ++k) connectivity->SetValue(3 * f + k, tri[k]);
  }
  offsets->SetValue(t, 3 * t);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);

  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

vtkSmartPointer<vtkPolyData> toPolyData(const core::LoadedMesh& loaded) {
  vtkSmartPointer<vtkPolyData> data = toPolyData(loaded.mesh);
  auto fileIds = vtkSmartPointer<vtkIdTypeArray>::New();
  fileIds->SetName("FileId");
  fileIds->SetNumberOfValues(static_cast<vtkIdType>(loaded.fileIdOfVertex.size()));
  for (size_t v = 0; v < loaded.fileIdOfVertex.size(); ++v)
    fileIds->SetValue(static_cast<vtkIdType>(v), static_cast<vtkIdType>(loaded.fileIdOfVertex[v]));
  data->GetPointData()->AddArray(fileIds);
  if (!loaded.vertexColors.empty()) {
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgb->SetName("RGB");
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(loaded.vertexColors.size()));
    for (size_t v = 0; v < loaded.vertexColors.size(); ++v)
      rgb->SetTypedTuple(static_cast<vtkIdType>(v), loaded.vertexColors[v].data());
    data->GetPointData()->SetScalars(rgb);
  }
  return data;
}

namespace {

// Points of a float or double array copied and checked on every core; the first bad point in
// id order is reported, as by a serial scan. False (nothing done) for other layouts.
template <typename Value>
bool copyCheckedPoints(const Value* coords, vtkIdType n, const std::string& context,
                       const std::string& element, std::vector<core::Vec3>& points) {
  core::assignLarge(points, static_cast<size_t>(n), core::Vec3::Zero().eval());
  const int count = static_cast<int>(n);
  std::atomic<int> firstBad{count};
  core::parallelFor(count, [&](int b, int e) {
    for (int i = b; i < e; ++i) {
      const Value* c = coords + 3 * int64_t{i};
      const core::Vec3 p(c[0], c[1], c[2]);
      // Finite and in range is the rule (NaN fails every comparison): the message only then.
      constexpr double kMax = core::kMaxCoordinate;
      if (!(std::abs(p.x()) <= kMax && std::abs(p.y()) <= kMax && std::abs(p.z()) <= kMax) &&
          core::pointProblem(c)) {
        int seen = firstBad.load();
        while (i < seen && !firstBad.compare_exchange_weak(seen, i)) {
        }
        return;
      }
      points[static_cast<size_t>(i)] = p;
    }
  });
  if (const int i = firstBad.load(); i < count)
    throw core::InvalidMesh(context + element + " " + std::to_string(i) + " has " +
                            *core::pointProblem(coords + 3 * int64_t{i}));
  return true;
}

}  // namespace

std::vector<core::Vec3> checkedPoints(vtkPolyData* data, const std::string& context,
                                      const std::string& element) {
  const vtkIdType n = data->GetNumberOfPoints();
  std::vector<core::Vec3> points;
  vtkDataArray* array = data->GetPoints() ? data->GetPoints()->GetData() : nullptr;
  if (array && array->GetNumberOfComponents() == 3 && n < std::numeric_limits<int>::max()) {
    if (auto* d = vtkDoubleArray::FastDownCast(array))
      if (copyCheckedPoints(d->GetPointer(0), n, context, element, points)) return points;
    if (auto* f = vtkFloatArray::FastDownCast(array))
      if (copyCheckedPoints(f->GetPointer(0), n, context, element, points)) return points;
  }
  points.assign(static_cast<size_t>(n), core::Vec3::Zero());
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    data->GetPoint(i, p);
    if (auto problem = core::pointProblem(p))
      throw core::InvalidMesh(context + element + " " + std::to_string(i) + " has " + *problem);
    points[static_cast<size_t>(i)] = core::Vec3(p[0], p[1], p[2]);
  }
  return points;
}

core::Mesh toCoreMesh(vtkPolyData* data) {
  if (!data) throw core::InvalidMesh("no input mesh");
  core::MeshGeometry geometry;
  geometry.points = checkedPoints(data, "", "point");
  const vtkIdType n = data->GetNumberOfPoints();
  vtkCellArray* polys = data->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0)
    throw core::InvalidMesh("the input has no triangles");
  geometry.triangles.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
  auto it = ::vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType cell = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell) {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(count, ids);
    if (count != 3)
      throw core::InvalidMesh("polygon " + std::to_string(cell) + " has " + std::to_string(count) +
                              " vertices; triangulate the input first (vtkTriangleFilter)");
    core::Triangle t;
    for (int k = 0; k < 3; ++k) {
      if (ids[k] < 0 || ids[k] >= n)
        throw core::InvalidMesh("triangle " + std::to_string(cell) + " refers to point " +
                                std::to_string(ids[k]) + ", but there are " + std::to_string(n));
      t[k] = static_cast<int>(ids[k]);
    }
    geometry.triangles.push_back(t);
  }
  return core::Mesh(std::move(geometry));
}

vtkSmartPointer<vtkFloatArray> makeFloatArray(const std::string& name,
                                              const std::vector<float>& values) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
  return array;
}

vtkSmartPointer<vtkUnsignedCharArray> makeByteArray(const std::string& name,
                                                    const std::vector<uint8_t>& values) {
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName(name.c_str());
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
  return array;
}

}  // namespace meshwire::vtk
