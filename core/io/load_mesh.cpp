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
#include "core/mesh/mesh_summary.h"
#include "core/mesh/parallel_for.h"
#include "core/mesh/phase_timer.h"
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

// The merge and the vertex order come from one sort. Vertices follow a Morton curve: graph
// neighbours then share cache lines, which makes the wrapping searches about 1.5x faster on
// scans (the file-id maps follow). Frees the file's points and triangles as it goes.
MeshGeometry mergeFileGeometry(const std::string& path, FileGeometry& geometry,
                               MergedOrder& order) {
  const size_t n = geometry.points.size();
  if (n > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw InvalidMesh(path + ": too many vertices (" + std::to_string(n) + ")");
  PhaseTimer timer;
  order = mergeInMortonOrder(geometry.points);
  timer.mark("merge+morton");
  std::vector<Vec3>().swap(geometry.points);
  MeshGeometry merged;
  merged.points = std::move(order.points);
  merged.triangles = remapTriangles(geometry.triangles, order.vertexOfPoint);
  std::vector<Triangle>().swap(geometry.triangles);
  if (merged.triangles.empty())
    throw InvalidMesh(path + ": the mesh has no triangles (" + std::to_string(n) +
                      " vertices, no face with three distinct vertices)");
  timer.mark("remap");
  sortTrianglesBySmallestVertex(merged.triangles, static_cast<int>(merged.points.size()));
  timer.mark("sort triangles");
  return merged;
}

}  // namespace

LoadedMesh buildLoadedMesh(const std::string& path, FileGeometry geometry,
                           bool mergedIdsAreFileIds) {
  LoadedMesh loaded;
  loaded.path = path;
  MergedOrder order;
  MeshGeometry merged = mergeFileGeometry(path, geometry, order);
  PhaseTimer timer;
  if (!geometry.colors.empty()) {
    assignLarge(loaded.vertexColors, merged.points.size());
    parallelFor(static_cast<int>(merged.points.size()), [&](int b, int e) {
      for (int v = b; v < e; ++v)
        loaded.vertexColors[v] = geometry.colors[order.firstPointOfVertex[v]];
    });
  }
  if (mergedIdsAreFileIds && !geometry.pointsDistinct) {
    // File ids are the merged ids in order of first appearance: the vertices ranked by their
    // first point. (STL readers weld before, so this is for other callers asking for it.)
    std::vector<int64_t> firsts = order.firstPointOfVertex;
    std::sort(firsts.begin(), firsts.end());
    std::vector<int> vertexOfRank(firsts.size());
    for (size_t r = 0; r < firsts.size(); ++r)
      vertexOfRank[r] = order.vertexOfPoint[static_cast<size_t>(firsts[r])];
    loaded.vertexOfFileId = std::move(vertexOfRank);
    loaded.fileIdOfVertex.resize(firsts.size());
    for (size_t r = 0; r < firsts.size(); ++r)
      loaded.fileIdOfVertex[loaded.vertexOfFileId[r]] = static_cast<int64_t>(r);
  } else {
    loaded.vertexOfFileId = std::move(order.vertexOfPoint);
    loaded.fileIdOfVertex = std::move(order.firstPointOfVertex);
  }
  timer.mark("colors+file ids");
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

LoadedSummary buildLoadedSummary(const std::string& path, FileGeometry geometry,
                                 bool mergedIdsAreFileIds) {
  MergedOrder order;
  MeshGeometry merged = mergeFileGeometry(path, geometry, order);
  LoadedSummary summary;
  // The size of LoadedMesh::vertexOfFileId: a file id per file point, or per merged vertex.
  summary.fileVertices = mergedIdsAreFileIds ? merged.points.size() : order.vertexOfPoint.size();
  order = MergedOrder();
  try {
    summary.mesh = summarizeMesh(std::move(merged));
  } catch (const InvalidMesh& e) {
    throw InvalidMesh(path + ": " + e.what());
  }
  return summary;
}

namespace {

// The file's geometry; `mergedIdsAreFileIds` tells buildLoadedMesh how file ids are counted.
FileGeometry readNativeGeometry(const std::string& path, bool& mergedIdsAreFileIds) {
  checkReadableFile(path);
  const std::string ext = lowerExtension(path);
  mergedIdsAreFileIds = ext == ".stl";
  if (ext == ".off") return readOffFile(path);
  if (ext == ".obj") return readObj(path);
  if (ext == ".ply") {
    PhaseTimer timer;
    FileGeometry geometry = readPly(path);
    timer.mark("read ply");
    return geometry;
  }
  if (ext == ".stl") return readStl(path);
  throw InvalidMesh(path + ": unknown mesh format '" + ext +
                    "' (expected .off, .obj, .stl, .ply, .vtp or .vtk)");
}

}  // namespace

LoadedMesh readNativeMesh(const std::string& path) {
  bool mergedIdsAreFileIds = false;
  FileGeometry geometry = readNativeGeometry(path, mergedIdsAreFileIds);
  return buildLoadedMesh(path, std::move(geometry), mergedIdsAreFileIds);
}

LoadedSummary readNativeSummary(const std::string& path) {
  bool mergedIdsAreFileIds = false;
  FileGeometry geometry = readNativeGeometry(path, mergedIdsAreFileIds);
  geometry.colors = {};  // info prints no colour
  return buildLoadedSummary(path, std::move(geometry), mergedIdsAreFileIds);
}

}  // namespace meshwire::core::io
