// Feature VTP reading through vtkXMLPolyDataReader, behind the same file checks and VTK error
// capture as readMesh so a bad file is named rather than printed as VTK noise.
#include "vtkfilters/feature_file.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>

#include "core/mesh/errors.h"
#include "core/io/file_checks.h"
#include "core/io/vtk_format_checks.h"
#include "vtkfilters/vtk_error_capture.h"

namespace meshwire::vtk {
namespace {

vtkDataArray* array(vtkFieldData* data, const char* name, int components) {
  vtkDataArray* a = data->GetArray(name);
  return a && a->GetNumberOfComponents() == components ? a : nullptr;
}

template <typename T>
void repeatFirst(std::vector<T>& values) {
  if (!values.empty()) values.push_back(values.front());
}

void closeLoop(FeatureLine& line) {
  if (line.closed != 1 || line.points.size() < 2 || line.points.front() == line.points.back())
    return;
  repeatFirst(line.points);
  repeatFirst(line.meshVertexId);
  repeatFirst(line.isSeed);
  repeatFirst(line.faceId);
  repeatFirst(line.barycentric);
}

}  // namespace

std::vector<FeatureLine> readFeatureLines(const std::string& path) {
  return readFeatureFile(path).lines;
}

FeatureFile readFeatureFile(const std::string& path) {
  const uint64_t size = core::io::checkReadableFile(path);
  core::io::validateVtp(path, size);
  vtkSmartPointer<vtkPolyData> data;
  {
    ScopedVtkErrorCapture capture;
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    capture.observe(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    if (capture.hasErrors() || reader->GetErrorCode() != 0) {
      std::string text = capture.errorText();
      if (text.empty()) text = "the reader failed";
      throw core::InvalidMesh(path + ": " + text);
    }
    data = reader->GetOutput();
  }
  vtkCellArray* lines = data->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0)
    throw core::InvalidMesh(path + ": the file holds no polylines");
  // Lines come after verts in VTK's cell numbering; cell data is indexed that way.
  const vtkIdType firstLine = data->GetNumberOfVerts();
  vtkCellData* cd = data->GetCellData();
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* featureId = array(cd, "FeatureId", 1);
  vtkDataArray* kind = array(cd, "Kind", 1);
  vtkDataArray* closed = array(cd, "Closed", 1);
  vtkDataArray* method = array(cd, "Method", 1);
  vtkDataArray* meshVertexId = array(pd, "MeshVertexId", 1);
  vtkDataArray* isSeed = array(pd, "IsSeed", 1);
  vtkDataArray* faceId = array(pd, "FaceId", 1);
  vtkDataArray* barycentric = array(pd, "Barycentric", 3);

  FeatureFile file;
  std::vector<FeatureLine>& out = file.lines;
  vtkFieldData* fd = data->GetFieldData();
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i) {
    auto* strings = vtkStringArray::SafeDownCast(fd->GetAbstractArray(i));
    const char* name = fd->GetArrayName(i);
    if (strings && name && std::string(name).rfind("param.", 0) == 0 &&
        strings->GetNumberOfValues() > 0)
      file.parameters[std::string(name).substr(6)] = strings->GetValue(0);
  }
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  lines->InitTraversal();
  for (vtkIdType c = 0; lines->GetNextCell(count, ids); ++c) {
    FeatureLine line;
    const vtkIdType cell = firstLine + c;
    line.featureId = featureId ? static_cast<int>(featureId->GetTuple1(cell)) : static_cast<int>(c);
    if (kind) line.kind = static_cast<int>(kind->GetTuple1(cell));
    if (closed) line.closed = static_cast<int>(closed->GetTuple1(cell));
    if (method) line.method = static_cast<int>(method->GetTuple1(cell));
    for (vtkIdType i = 0; i < count; ++i) {
      const vtkIdType p = ids[i];
      double x[3];
      data->GetPoint(p, x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        throw core::InvalidMesh(path + ": point " + std::to_string(p) + " is not finite");
      line.points.emplace_back(x[0], x[1], x[2]);
      if (meshVertexId)
        line.meshVertexId.push_back(static_cast<int64_t>(meshVertexId->GetTuple1(p)));
      if (isSeed) line.isSeed.push_back(static_cast<int>(isSeed->GetTuple1(p)));
      if (faceId) line.faceId.push_back(static_cast<int>(faceId->GetTuple1(p)));
      if (barycentric) {
        double* b = barycentric->GetTuple3(p);
        line.barycentric.emplace_back(b[0], b[1], b[2]);
      }
    }
    closeLoop(line);
    out.push_back(std::move(line));
  }
  return file;
}

}  // namespace meshwire::vtk
