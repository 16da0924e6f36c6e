// The shared tail of every reader: parallel exact merge, triangle remap, Morton vertex order
// and the core mesh, plus the dispatch over the VTK-free formats.
#include "core/io/load_mesh.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <span>

#include "core/io/file_checks.h"
#include "core/io/obj.h"
#include "core/io/off.h"
#include "core/io/ply.h"
#include "core/io/stl.h"
#include "core/io/weld.h"
#include "core/mesh/errors.h"
#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/vertex_order.h"

namespace meshwire::core::io {
namespace {

// Remaps triangles through `idOf` and drops those the merge collapsed, keeping their order.
std::vector<Triangle> remapTriangles(const std::vector<Triangle>& triangles,
                                     const std::vector<int>& idOf) {
  const int m = static_cast<int>(triangles.size());
  const int chunks = std::max(1, std::min(4 * workerCount(), m / 65536 + 1));
  std::vector<int> offsets(static_cast<size_t>(chunks) + 1, 0);
  auto mapped = [&](int f) {
    const Triangle& t = triangles[f];
    return Triangle{idOf[t[0]], idOf[t[1]], idOf[t[2]]};
  };
  auto proper = [](const Triangle& t) { return t[0] != t[1] && t[1] != t[2] && t[0] != t[2]; };
  detail::forChunks(chunks, m, [&](int c, int b, int e) {
    int count = 0;
    for (int f = b; f < e; ++f) count += proper(mapped(f));
    offsets[c + 1] = count;
  });
  for (int c = 0; c < chunks; ++c) offsets[c + 1] += offsets[c];
  std::vector<Triangle> out;
  assignLarge(out, static_cast<size_t>(offsets[chunks]));
  detail::forChunks(chunks, m, [&](int c, int b, int e) {
    int next = offsets[c];
    for (int f = b; f < e; ++f)
      if (const Triangle t = mapped(f); proper(t)) out[next++] = t;
  });
  return out;
}

}  // namespace

LoadedMesh buildLoadedMesh(const std::string& path, FileGeometry geometry,
                           bool mergedIdsAreFileIds) {
  const size_t n = geometry.points.size();
  if (n > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw InvalidMesh(path + ": too many vertices (" + std::to_string(n) + ")");
  LoadedMesh loaded;
  loaded.path = path;
  MeshGeometry merged;
  std::vector<int> idOf;
  if (geometry.pointsDistinct) {
    merged.points = std::move(geometry.points);
    loaded.vertexColors = std::move(geometry.colors);
    assignLarge(idOf, n);
    std::iota(idOf.begin(), idOf.end(), 0);
    assignLarge(loaded.fileIdOfVertex, n);
    std::iota(loaded.fileIdOfVertex.begin(), loaded.fileIdOfVertex.end(), int64_t{0});
  } else {
    WeldResult weld = weldExact(std::span<const Vec3>(geometry.points), n);
    const size_t m = weld.firstOf.size();
    assignLarge(merged.points, m);
    assignLarge(loaded.fileIdOfVertex, m);
    if (!geometry.colors.empty()) assignLarge(loaded.vertexColors, m);
    parallelFor(static_cast<int>(m), [&](int b, int e) {
      for (int j = b; j < e; ++j) {
        const int i = weld.firstOf[j];
        merged.points[j] = geometry.points[i];
        loaded.fileIdOfVertex[j] = i;
        if (!geometry.colors.empty()) loaded.vertexColors[j] = geometry.colors[i];
      }
    });
    idOf = std::move(weld.idOf);
    std::vector<Vec3>().swap(geometry.points);
    std::vector<std::array<uint8_t, 3>>().swap(geometry.colors);
  }
  merged.triangles = remapTriangles(geometry.triangles, idOf);
  std::vector<Triangle>().swap(geometry.triangles);
  if (merged.triangles.empty())
    throw InvalidMesh(path + ": the mesh has no triangles (" + std::to_string(n) +
                      " vertices, no face with three distinct vertices)");
  loaded.vertexOfFileId = std::move(idOf);
  if (mergedIdsAreFileIds) {
    const size_t m = merged.points.size();
    loaded.vertexOfFileId.resize(m);
    std::iota(loaded.vertexOfFileId.begin(), loaded.vertexOfFileId.end(), 0);
    std::iota(loaded.fileIdOfVertex.begin(), loaded.fileIdOfVertex.end(), int64_t{0});
    loaded.vertexOfFileId.shrink_to_fit();
  }
  // Number vertices along a Morton curve: graph neighbours then share cache lines, which
  // makes the wrapping searches about 1.5x faster on scans (the file-id maps follow).
  const std::vector<int> newOfOld = mortonOrder(merged.points);
  applyVertexOrder(merged, newOfOld);
  parallelFor(static_cast<int>(loaded.vertexOfFileId.size()), [&](int b, int e) {
    for (int i = b; i < e; ++i) loaded.vertexOfFileId[i] = newOfOld[loaded.vertexOfFileId[i]];
  });
  {
    std::vector<int64_t> fileIds;
    assignLarge(fileIds, loaded.fileIdOfVertex.size());
    std::vector<std::array<uint8_t, 3>> colors;
    assignLarge(colors, loaded.vertexColors.size());
    parallelFor(static_cast<int>(fileIds.size()), [&](int b, int e) {
      for (int old = b; old < e; ++old) {
        fileIds[newOfOld[old]] = loaded.fileIdOfVertex[old];
        if (!colors.empty()) colors[newOfOld[old]] = loaded.vertexColors[old];
      }
    });
    loaded.fileIdOfVertex.swap(fileIds);
    loaded.vertexColors.swap(colors);
  }
  try {
    loaded.mesh = Mesh(std::move(merged));
  } catch (const InvalidMesh& e) {
    throw InvalidMesh(path + ": " + e.what());
  }
  return loaded;
}

bool isNativeFormat(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

LoadedMesh readNativeMesh(const std::string& path) {
  checkReadableFile(path);
  const std::string ext = lowerExtension(path);
  if (ext == ".off") return buildLoadedMesh(path, readOffFile(path));
  if (ext == ".obj") return buildLoadedMesh(path, readObj(path));
  if (ext == ".ply") return buildLoadedMesh(path, readPly(path));
  if (ext == ".stl") return buildLoadedMesh(path, readStl(path), true);
  throw InvalidMesh(path + ": unknown mesh format '" + ext +
                    "' (expected .off, .obj, .stl, .ply, .vtp or .vtk)");
}

}  // namespace meshwire::core::io
