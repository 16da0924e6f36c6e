// readMesh: dispatch to core/io for the VTK-free formats, and the adapter for VTK's own formats
// (VTP, legacy VTK): VTK's readers behind pre-flight checks and error capture.
#include "vtkfilters/read_mesh.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/io/file_checks.h"
#include "core/io/vtk_format_checks.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/phase_timer.h"
#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/vtk_error_capture.h"

namespace meshwire::vtk {
namespace {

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

// Triangle-only polys (what a writer of a triangle mesh gives) checked and copied straight
// from the connectivity array on every core: the cell iterator cost about 100 ns a cell, twice.
// False (nothing done) for any other layout.
template <typename Ids>
bool copyTriangles(const std::string& path, const Ids* offsets, const Ids* ids, vtkIdType cells,
                   vtkIdType points, std::vector<core::Triangle>& out) {
  const int m = static_cast<int>(cells);
  // 3 ids in all per cell on average is not enough: a 2-cell and a 4-cell would pass.
  std::atomic<bool> triangles{true};
  core::parallelFor(m, [&](int b, int e) {
    for (int f = b; f < e; ++f)
      if (offsets[f + 1] - offsets[f] != 3) triangles = false;
  });
  if (!triangles) return false;
  core::assignLarge(out, static_cast<size_t>(cells));
  std::atomic<int64_t> bad{std::numeric_limits<int64_t>::max()};
  core::parallelFor(m, [&](int b, int e) {
    for (int f = b; f < e; ++f)
      for (int k = 0; k < 3; ++k) {
        const auto id = ids[3 * int64_t{f} + k];
        if (id < 0 || id >= points) {
          int64_t current = bad.load();
          while (3 * int64_t{f} + k < current && !bad.compare_exchange_weak(current, 3 * f + k)) {
          }
          out[f][k] = 0;
        } else {
          out[f][k] = static_cast<int>(id);
        }
      }
  });
  if (const int64_t at = bad.load(); at != std::numeric_limits<int64_t>::max())
    throw core::InvalidMesh(path + ": face " + std::to_string(at / 3) + " refers to vertex " +
                            std::to_string(ids[at]) + ", but there are " + std::to_string(points) +
                            " vertices");
  return true;
}

bool copyTriangles(const std::string& path, vtkPolyData* data, std::vector<core::Triangle>& out) {
  vtkCellArray* polys = data->GetPolys();
  if (data->GetNumberOfStrips() > 0 || !polys || polys->GetNumberOfCells() == 0 ||
      polys->GetNumberOfConnectivityIds() != 3 * polys->GetNumberOfCells())
    return false;
  const vtkIdType cells = polys->GetNumberOfCells();
  if (cells > std::numeric_limits<int>::max() / 3) return false;
  const vtkIdType n = data->GetNumberOfPoints();
  if (polys->IsStorage64Bit())
    return copyTriangles(path, polys->GetOffsetsArray64()->GetPointer(0),
                         polys->GetConnectivityArray64()->GetPointer(0), cells, n, out);
  return copyTriangles(path, polys->GetOffsetsArray32()->GetPointer(0),
                       polys->GetConnectivityArray32()->GetPointer(0), cells, n, out);
}

// Copies points, triangles and RGB colours out of a reader's output, then lets it go.
FileGeometry fromPolyData(const std::string& path, vtkSmartPointer<vtkPolyData> data) {
  FileGeometry geometry;
  const vtkIdType n = data->GetNumberOfPoints();
  geometry.points = checkedPoints(data, path + ": ", "vertex");
  const bool copied = copyTriangles(path, data, geometry.triangles);
  if (!copied) {
    validateCells(path, data->GetPolys(), n, "face");
    validateCells(path, data->GetStrips(), n, "triangle strip");
  }

  auto* rgb = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetArray("RGB"));
  if (!rgb) rgb = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  if (rgb && rgb->GetNumberOfComponents() >= 3 && rgb->GetNumberOfTuples() == n) {
    core::assignLarge(geometry.colors, static_cast<size_t>(n));
    const unsigned char* bytes = rgb->GetPointer(0);
    const int stride = rgb->GetNumberOfComponents();
    core::parallelFor(static_cast<int>(n), [&](int b, int e) {
      for (int i = b; i < e; ++i)
        for (int k = 0; k < 3; ++k)
          geometry.colors[static_cast<size_t>(i)][k] = bytes[int64_t{stride} * i + k];
    });
  }

  if (copied) return geometry;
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
  core::PhaseTimer timer;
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
  timer.mark("vtk reader");
  if (!output || output->GetNumberOfPoints() == 0)
    throw core::InvalidMesh(path + ": the file holds no vertices");
  FileGeometry geometry = fromPolyData(path, std::move(output));
  timer.mark("from polydata");
  return geometry;
}

}  // namespace

namespace {

// VTP or legacy VTK geometry through VTK's reader, after the pre-flight checks.
FileGeometry readVtkGeometry(const std::string& path) {
  const uint64_t size = core::io::checkReadableFile(path);
  const std::string ext = core::io::lowerExtension(path);
  if (ext == ".vtp") {
    core::io::validateVtp(path, size);
    return readWithVtk(path, vtkSmartPointer<vtkXMLPolyDataReader>::New());
  }
  if (ext == ".vtk") {
    core::io::validateLegacyVtk(path, size);
    return readWithVtk(path, vtkSmartPointer<vtkPolyDataReader>::New());
  }
  throw core::InvalidMesh(path + ": unknown mesh format '" + ext +
                          "' (expected .off, .obj, .stl, .ply, .vtp or .vtk)");
}

}  // namespace

core::LoadedMesh readMesh(const std::string& path) {
  if (core::io::isNativeFormat(path)) return core::io::readNativeMesh(path);
  return buildLoadedMesh(path, readVtkGeometry(path));
}

core::io::LoadedSummary readMeshSummary(const std::string& path) {
  if (core::io::isNativeFormat(path)) return core::io::readNativeSummary(path);
  FileGeometry geometry = readVtkGeometry(path);
  geometry.colors = {};  // info prints no colour
  return core::io::buildLoadedSummary(path, std::move(geometry));
}

}  // namespace meshwire::vtk
