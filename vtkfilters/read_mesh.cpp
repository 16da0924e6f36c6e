// readMesh: format dispatch, VTK readers behind pre-flight checks and error capture, and the
// exact coincident-point merge that keeps the file-id map of the CLI contract.
#include "vtkfilters/read_mesh.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numeric>

#include "core/mesh/errors.h"
#include "core/mesh/off_reader.h"
#include "core/mesh/vertex_order.h"
#include "vtkfilters/mesh_file_checks.h"
#include "vtkfilters/obj_reader.h"
#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/vtk_error_capture.h"

namespace meshwire::vtk {
namespace {

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Exact-coordinate hash; +0.0 folds -0 into +0 so equal doubles hash equally.
uint64_t hashPoint(const core::Vec3& p) {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int k = 0; k < 3; ++k) {
    uint64_t bits = std::bit_cast<uint64_t>(p[k] + 0.0);
    h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
  }
  return h;
}

// Checks cells before any VTK filter touches them (legacy VTK and PLY store indices as read).
void validateCells(const std::string& path, vtkCellArray* cells, vtkIdType pointCount,
                   const char* what) {
  if (!cells) return;
  auto it = ::vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType index = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++index) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    if (n < 3)
      throw core::InvalidMesh(path + ": " + what + " " + std::to_string(index) + " has " +
                              std::to_string(n) + " vertices (at least 3 needed)");
    for (vtkIdType k = 0; k < n; ++k)
      if (ids[k] < 0 || ids[k] >= pointCount)
        throw core::InvalidMesh(path + ": " + what + " " + std::to_string(index) +
                                " refers to vertex " + std::to_string(ids[k]) + ", but there are " +
                                std::to_string(pointCount) + " vertices");
  }
}

bool onlyTriangles(vtkPolyData* data) {
  if (data->GetNumberOfStrips() > 0) return false;
  vtkCellArray* polys = data->GetPolys();
  return polys->GetNumberOfCells() == 0 ||
         polys->GetNumberOfConnectivityIds() == 3 * polys->GetNumberOfCells();
}

// Copies points, triangles and RGB colours out of a reader's output, then lets it go.
FileGeometry fromPolyData(const std::string& path, vtkSmartPointer<vtkPolyData> data) {
  FileGeometry geometry;
  const vtkIdType n = data->GetNumberOfPoints();
  geometry.points = checkedPoints(data, path + ": ", "vertex");
  validateCells(path, data->GetPolys(), n, "face");
  validateCells(path, data->GetStrips(), n, "triangle strip");

  auto* rgb = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray("RGB"));
  if (!rgb) rgb = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  if (rgb && rgb->GetNumberOfComponents() >= 3 && rgb->GetNumberOfTuples() == n) {
    geometry.colors.resize(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        geometry.colors[static_cast<size_t>(i)][k] = rgb->GetTypedComponent(i, k);
  }

  vtkSmartPointer<vtkPolyData> triangles = data;
  if (!onlyTriangles(data)) {
    // vtkTriangleFilter keeps the points (and their ids) and ear-cuts non-convex polygons.
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(data->GetPoints());
    surface->SetPolys(data->GetPolys());
    surface->SetStrips(data->GetStrips());
    data = nullptr;
    ScopedVtkErrorCapture capture;
    vtkNew<vtkTriangleFilter> filter;
    capture.observe(filter);
    filter->PassVertsOff();
    filter->PassLinesOff();
    filter->SetInputData(surface);
    filter->Update();
    if (capture.hasErrors()) throw core::InvalidMesh(path + ": " + capture.errorText());
    triangles = filter->GetOutput();
  }
  vtkCellArray* polys = triangles->GetPolys();
  geometry.triangles.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
  auto it = ::vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(count, ids);
    if (count == 3)
      geometry.triangles.push_back(
          {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
  }
  return geometry;
}

template <typename Reader>
FileGeometry readWithVtk(const std::string& path, vtkSmartPointer<Reader> reader) {
  vtkSmartPointer<vtkPolyData> output;
  {
    ScopedVtkErrorCapture capture;
    capture.observe(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    if (capture.hasErrors() || reader->GetErrorCode() != 0) {
      std::string text = capture.errorText();
      if (text.empty())
        text = "the reader failed (VTK error code " + std::to_string(reader->GetErrorCode()) + ")";
      throw core::InvalidMesh(path + ": " + text);
    }
    output = reader->GetOutput();
    reader = nullptr;  // the output survives on its own reference
  }
  if (!output || output->GetNumberOfPoints() == 0)
    throw core::InvalidMesh(path + ": the file holds no vertices");
  return fromPolyData(path, std::move(output));
}

}  // namespace

core::LoadedMesh buildLoadedMesh(const std::string& path, FileGeometry geometry,
                                 bool mergedIdsAreFileIds) {
  const size_t n = geometry.points.size();
  if (n > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw core::InvalidMesh(path + ": too many vertices (" + std::to_string(n) + ")");
  core::LoadedMesh loaded;
  loaded.path = path;
  // Open addressing over merged vertex ids; the table stays at most half full.
  size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  std::vector<int> table(capacity, -1);
  core::MeshGeometry merged;
  merged.points.reserve(n);
  loaded.vertexOfFileId.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const core::Vec3& p = geometry.points[i];
    size_t slot = hashPoint(p) & (capacity - 1);
    while (table[slot] >= 0 && merged.points[static_cast<size_t>(table[slot])] != p)
      slot = (slot + 1) & (capacity - 1);
    if (table[slot] < 0) {
      table[slot] = static_cast<int>(merged.points.size());
      merged.points.push_back(p);
      loaded.fileIdOfVertex.push_back(static_cast<int64_t>(i));
      if (!geometry.colors.empty()) loaded.vertexColors.push_back(geometry.colors[i]);
    }
    loaded.vertexOfFileId[i] = table[slot];
  }
  std::vector<int>().swap(table);
  std::vector<core::Vec3>().swap(geometry.points);
  merged.points.shrink_to_fit();
  merged.triangles.reserve(geometry.triangles.size());
  for (const core::Triangle& t : geometry.triangles) {
    core::Triangle m{loaded.vertexOfFileId[static_cast<size_t>(t[0])],
                     loaded.vertexOfFileId[static_cast<size_t>(t[1])],
                     loaded.vertexOfFileId[static_cast<size_t>(t[2])]};
    if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;  // collapsed by the merge
    merged.triangles.push_back(m);
  }
  std::vector<core::Triangle>().swap(geometry.triangles);
  if (merged.triangles.empty())
    throw core::InvalidMesh(path + ": the mesh has no triangles (" + std::to_string(n) +
                            " vertices, no face with three distinct vertices)");
  if (mergedIdsAreFileIds) {
    const size_t m = merged.points.size();
    loaded.vertexOfFileId.resize(m);
    std::iota(loaded.vertexOfFileId.begin(), loaded.vertexOfFileId.end(), 0);
    std::iota(loaded.fileIdOfVertex.begin(), loaded.fileIdOfVertex.end(), int64_t{0});
    loaded.vertexOfFileId.shrink_to_fit();
  }
  // Number vertices along a Morton curve: graph neighbours then share cache lines, which
  // makes the wrapping searches about 1.5x faster on scans (the file-id maps follow).
  const std::vector<int> newOfOld = core::mortonOrder(merged.points);
  core::applyVertexOrder(merged, newOfOld);
  for (auto& v : loaded.vertexOfFileId) v = newOfOld[static_cast<size_t>(v)];
  {
    std::vector<int64_t> fileIds(loaded.fileIdOfVertex.size());
    for (size_t old = 0; old < fileIds.size(); ++old)
      fileIds[newOfOld[old]] = loaded.fileIdOfVertex[old];
    loaded.fileIdOfVertex.swap(fileIds);
    if (!loaded.vertexColors.empty()) {
      std::vector<std::array<uint8_t, 3>> colors(loaded.vertexColors.size());
      for (size_t old = 0; old < colors.size(); ++old)
        colors[newOfOld[old]] = loaded.vertexColors[old];
      loaded.vertexColors.swap(colors);
    }
  }
  try {
    loaded.mesh = core::Mesh(std::move(merged));
  } catch (const core::InvalidMesh& e) {
    throw core::InvalidMesh(path + ": " + e.what());
  }
  return loaded;
}

core::LoadedMesh readMesh(const std::string& path) {
  const uint64_t size = checkReadableFile(path);
  const std::string ext = lowerExtension(path);
  FileGeometry geometry;
  bool stl = false;
  if (ext == ".off") {
    core::OffData off = core::readOff(path);
    geometry.points = std::move(off.geometry.points);
    geometry.triangles = std::move(off.geometry.triangles);
    geometry.colors = std::move(off.colors);
  } else if (ext == ".obj") {
    geometry = readObj(path);
  } else if (ext == ".stl") {
    validateStl(path, size);
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->MergingOn();  // exact-duplicate merge in order of first appearance = STL file ids
    geometry = readWithVtk(path, reader);
    stl = true;
  } else if (ext == ".ply") {
    validatePly(path, size);
    geometry = readWithVtk(path, vtkSmartPointer<vtkPLYReader>::New());
  } else if (ext == ".vtp") {
    validateVtp(path, size);
    geometry = readWithVtk(path, vtkSmartPointer<vtkXMLPolyDataReader>::New());
  } else if (ext == ".vtk") {
    validateLegacyVtk(path, size);
    geometry = readWithVtk(path, vtkSmartPointer<vtkPolyDataReader>::New());
  } else {
    throw core::InvalidMesh(path + ": unknown mesh format '" + ext +
                            "' (expected .off, .obj, .stl, .ply, .vtp or .vtk)");
  }
  return buildLoadedMesh(path, std::move(geometry), stl);
}

}  // namespace meshwire::vtk
