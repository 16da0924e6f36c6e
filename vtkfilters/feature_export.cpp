// Feature and mesh VTP exports (ALGORITHMS.md section 7) and the atomic write behind them.
#include "vtkfilters/feature_export.h"

#include <fcntl.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <limits>

#include "core/mesh/errors.h"
#include "core/mesh/surface_point.h"
#include "meshwire/version.h"
#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/vtk_error_capture.h"

namespace meshwire::vtk {
namespace {

std::string number(double value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

void addString(vtkFieldData* fieldData, const std::string& name, const std::string& value) {
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name.c_str());
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

vtkSmartPointer<vtkIntArray> intArray(const char* name) {
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  return array;
}

}  // namespace

void addVersionFieldData(vtkFieldData* fieldData) {
  auto schema = intArray("SchemaVersion");
  schema->InsertNextValue(kExportSchemaVersion);
  fieldData->AddArray(schema);
  addString(fieldData, "MeshWireVersion", MESHWIRE_VERSION);
}

// Every param.* holds the option's value as the CLI spells it, so an export can be redone.
void addParameterFieldData(vtkFieldData* fieldData, const core::FieldOptions& options) {
  addString(fieldData, "param.curvature", core::toString(options.curvature.kind));
  addString(fieldData, "param.blur", core::toString(options.blur.mode));
  addString(fieldData, "param.blur-rings", std::to_string(options.blur.rings));
  addString(fieldData, "param.sigma", options.blur.sigma ? number(*options.blur.sigma) : "table");
  const core::SigmaTable& table = options.blur.sigmaTable;
  addString(
      fieldData, "param.sigma-table",
      number(table[0]) + "," + number(table[1]) + "," + number(table[2]) + "," + number(table[3]));
  addString(
      fieldData, "param.weights",
      number(options.cost.wz) + "," + number(options.cost.wd) + "," + number(options.cost.wg));
  addString(fieldData, "param.threshold", number(options.cost.threshold));
  addString(fieldData, "param.cost", core::toString(options.cost.mode));
  addString(fieldData, "param.length-weight", number(core::effectiveLengthWeight(options.cost)));
  addString(fieldData, "param.color-weight", number(options.cost.colorWeight));
}

void addParameterFieldData(vtkFieldData* fieldData, const ExportParameters& parameters) {
  addParameterFieldData(fieldData, parameters.fields);
  // "5" is --window 5 (model units); "8L" is --window-edges 8 (multiples of L).
  addString(fieldData, "param.window",
            parameters.window ? number(*parameters.window) : number(parameters.windowEdges) + "L");
  addString(fieldData, "param.smooth", parameters.smooth);
  addString(fieldData, "param.refine", parameters.refine);
  addString(fieldData, "param.retrace", parameters.retrace);
}

vtkSmartPointer<vtkPolyData> buildFeaturePolyData(const core::Mesh& mesh,
                                                  std::span<const int64_t> fileIdOfVertex,
                                                  const std::vector<float>& bac,
                                                  const std::vector<ExportFeature>& features,
                                                  const ExportParameters& parameters) {
  const int n = mesh.vertexCount();
  if (static_cast<int>(bac.size()) != n)
    throw core::InvalidArgument("export: BAC has " + std::to_string(bac.size()) + " values for " +
                                std::to_string(n) + " vertices");
  if (!fileIdOfVertex.empty() && static_cast<int>(fileIdOfVertex.size()) != n)
    throw core::InvalidArgument("export: the file-id map does not match the mesh");
  auto fileId = [&](core::VertexId v) -> vtkIdType {
    return fileIdOfVertex.empty() ? v : static_cast<vtkIdType>(fileIdOfVertex[v]);
  };
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto meshVertexId = vtkSmartPointer<vtkIdTypeArray>::New();
  meshVertexId->SetName("MeshVertexId");
  auto isSeed = intArray("IsSeed");
  auto bacArray = vtkSmartPointer<vtkFloatArray>::New();
  bacArray->SetName("BAC");
  auto faceId = vtkSmartPointer<vtkIdTypeArray>::New();
  faceId->SetName("FaceId");
  auto barycentric = vtkSmartPointer<vtkDoubleArray>::New();
  barycentric->SetName("Barycentric");
  barycentric->SetNumberOfComponents(3);
  auto arcLength = vtkSmartPointer<vtkDoubleArray>::New();
  arcLength->SetName("ArcLength");
  // Arc length restarts with every polyline; `previous` is the last point added to it.
  core::Vec3 previous = core::Vec3::Zero();
  double arc = 0.0;
  auto addSurface = [&](bool first, const core::Vec3& p, int t, const Eigen::Vector3d& b) {
    arc = first ? 0.0 : arc + (p - previous).norm();
    previous = p;
    arcLength->InsertNextValue(arc);
    faceId->InsertNextValue(t);
    barycentric->InsertNextTuple3(b[0], b[1], b[2]);
  };
  auto featureId = intArray("FeatureId"), kind = intArray("Kind"), closed = intArray("Closed"),
       method = intArray("Method");
  std::vector<vtkIdType> cell;

  for (size_t f = 0; f < features.size(); ++f) {
    const ExportFeature& feature = features[f];
    const std::string which = "export: feature " + std::to_string(f);
    if (feature.method < 0 || feature.method > 2)
      throw core::InvalidArgument(which + ": method " + std::to_string(feature.method));
    if (feature.seedKinds.size() != feature.seedPositions.size())
      throw core::InvalidArgument(which + ": seedKinds and seedPositions differ in size");
    std::vector<int> seedOf(feature.path.size(), 0);
    for (size_t s = 0; s < feature.seedPositions.size(); ++s) {
      const int at = feature.seedPositions[s];
      if (at < 0 || at >= static_cast<int>(feature.path.size()))
        throw core::InvalidArgument(which + ": seed position " + std::to_string(at) +
                                    " is off the path");
      seedOf[static_cast<size_t>(at)] = feature.seedKinds[s];
    }
    auto addCell = [&](int cellKind) {
      lines->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
      featureId->InsertNextValue(static_cast<int>(f));
      kind->InsertNextValue(cellKind);
      closed->InsertNextValue(feature.closed ? 1 : 0);
      method->InsertNextValue(feature.method);
    };
    auto addCurve = [&](const ExportCurve& curve, int cellKind, const char* what) {
      const size_t m = curve.points.size();
      if (curve.meshVertex.size() != m || curve.isSeed.size() != m || curve.triangle.size() != m ||
          curve.barycentric.size() != m)
        throw core::InvalidArgument(which + ": " + what + " curve arrays differ in size");
      cell.clear();
      for (size_t i = 0; i < m; ++i) {
        const int v = curve.meshVertex[i];
        const int t = curve.triangle[i];
        if (v >= n || t >= mesh.triangleCount())
          throw core::InvalidArgument(which + ": " + what + " sample " + std::to_string(i) +
                                      " is off the mesh");
        float value = std::numeric_limits<float>::quiet_NaN();
        if (v >= 0) {
          value = bac[v];
        } else if (t >= 0) {
          const core::Triangle& tri = mesh.triangle(t);
          double sum = 0;
          for (int k = 0; k < 3; ++k) sum += curve.barycentric[i][k] * bac[tri[k]];
          value = static_cast<float>(sum);
        }
        cell.push_back(points->InsertNextPoint(curve.points[i].data()));
        meshVertexId->InsertNextValue(v >= 0 ? fileId(v) : -1);
        isSeed->InsertNextValue(curve.isSeed[i]);
        bacArray->InsertNextValue(value);
        addSurface(i == 0, curve.points[i], t, curve.barycentric[i]);
      }
      addCell(cellKind);
    };
    // Smoothed first, as ALGORITHMS.md lists it; readers should select by Kind, not order.
    if (feature.smoothed) addCurve(*feature.smoothed, 1, "smoothed");
    if (feature.refined) addCurve(*feature.refined, 2, "refined");
    cell.clear();
    for (size_t i = 0; i < feature.path.size(); ++i) {
      const core::VertexId v = feature.path[i];
      if (v < 0 || v >= n)
        throw core::InvalidArgument(which + ": vertex " + std::to_string(v) +
                                    " is not in the mesh");
      cell.push_back(points->InsertNextPoint(mesh.point(v).data()));
      meshVertexId->InsertNextValue(fileId(v));
      isSeed->InsertNextValue(seedOf[i]);
      bacArray->InsertNextValue(bac[v]);
      const core::SurfacePoint at = core::SurfacePoint::atVertex(mesh, v);
      addSurface(i == 0, at.position, at.triangle, at.barycentric);
    }
    addCell(0);
  }

  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetPointData()->AddArray(meshVertexId);
  data->GetPointData()->AddArray(isSeed);
  data->GetPointData()->AddArray(bacArray);
  data->GetPointData()->AddArray(faceId);
  data->GetPointData()->AddArray(barycentric);
  data->GetPointData()->AddArray(arcLength);
  data->GetCellData()->AddArray(featureId);
  data->GetCellData()->AddArray(kind);
  data->GetCellData()->AddArray(closed);
  data->GetCellData()->AddArray(method);
  vtkFieldData* fieldData = data->GetFieldData();
  addVersionFieldData(fieldData);
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("MethodNames");
  for (const char* name : {"scissors", "livewire", "livelane"}) names->InsertNextValue(name);
  fieldData->AddArray(names);
  addParameterFieldData(fieldData, parameters);
  return data;
}

void writeFeatureExport(const std::string& path, const core::LoadedMesh& mesh,
                        const core::FieldSet& fields, const std::vector<ExportFeature>& features,
                        const ExportParameters& parameters) {
  vtkSmartPointer<vtkPolyData> data =
      buildFeaturePolyData(mesh.mesh, mesh.fileIdOfVertex, fields.bac, features, parameters);
  writePolyDataAtomically(path, data);
}

vtkSmartPointer<vtkPolyData> buildMeshWithFields(const core::LoadedMesh& mesh,
                                                 const core::FieldSet& fields,
                                                 const core::FieldOptions& options) {
  const size_t n = static_cast<size_t>(mesh.mesh.vertexCount());
  if (fields.ac.size() != n || fields.bac.size() != n || fields.featureMask.size() != n)
    throw core::InvalidArgument(
        "mesh export: the fields do not match the mesh (update them first)");
  vtkSmartPointer<vtkPolyData> data = toPolyData(mesh);
  data->GetPointData()->AddArray(makeFloatArray("AC", fields.ac));
  data->GetPointData()->AddArray(makeFloatArray("BAC", fields.bac));
  data->GetPointData()->AddArray(makeByteArray("FeatureMask", fields.featureMask));
  data->GetPointData()->SetActiveScalars("BAC");
  addVersionFieldData(data->GetFieldData());
  addParameterFieldData(data->GetFieldData(), options);
  return data;
}

void writeMeshWithFields(const std::string& path, const core::LoadedMesh& mesh,
                         const core::FieldSet& fields, const core::FieldOptions& options) {
  writePolyDataAtomically(path, buildMeshWithFields(mesh, fields, options));
}

void writePolyDataAtomically(const std::string& path, vtkPolyData* data,
                             const std::function<void(const std::string&)>& beforeRename) {
  namespace fs = std::filesystem;
  static std::atomic<int> counter{0};
  std::error_code ec;
  const fs::path target(path);
  if (fs::is_directory(target, ec))
    throw core::IoError(path + ": is a directory; cannot write the export there");
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw core::IoError(path + ": cannot be written: " + dir.string() +
                        (fs::exists(dir, ec) ? " is not a directory" : " does not exist"));
  std::string tempName = ".";  // appended piecewise: GCC 12 misreports "." + string (-Wrestrict)
  tempName.append(target.filename().string());
  tempName.append(".tmp-").append(std::to_string(getpid())).append("-");
  tempName.append(std::to_string(counter++));
  const std::string temp = (dir / tempName).string();
  auto abandon = [&](const std::string& why) {
    fs::remove(temp, ec);
    throw core::IoError(path + ": cannot be written: " + why);
  };
  {
    ScopedVtkErrorCapture capture;
    vtkNew<vtkXMLPolyDataWriter> writer;
    capture.observe(writer);
    writer->SetFileName(temp.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    const int ok = writer->Write();
    if (ok != 1 || capture.hasErrors() || writer->GetErrorCode() != 0) {
      std::string why = capture.errorText();
      if (why.empty())
        why =
            std::strerror(writer->GetErrorCode() ? static_cast<int>(writer->GetErrorCode()) : EIO);
      abandon(why);
    }
  }
  // Flush to disk before the rename, so a crash cannot leave a renamed but empty file.
  const int fd = ::open(temp.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    abandon(why);
  }
  ::close(fd);
  if (beforeRename) {
    try {
      beforeRename(temp);
    } catch (const std::exception& e) {
      abandon(e.what());
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) abandon(std::strerror(errno));
}

}  // namespace meshwire::vtk
