// A lean cell locator for picking (paper Sec. 3.4): a uniform bin grid of 32-bit cell ids, built
// with a counting sort on the worker threads and walked cell by cell along the pick ray.
#include "ui/view/grid_cell_locator.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "core/mesh/parallel_for.h"

namespace meshwire::ui {

vtkStandardNewMacro(GridCellLocator);

namespace {

// A vtkPolyData of polygons alone: cell id = polygon index, and the bounds come straight from
// the connectivity and point arrays (thread-safe, unlike vtkDataSet::GetCellBounds).
vtkPolyData* polygonsOnly(vtkDataSet* data) {
  auto* poly = vtkPolyData::SafeDownCast(data);
  if (poly == nullptr || poly->GetPolys() == nullptr || poly->GetPoints() == nullptr)
    return nullptr;
  for (vtkCellArray* other : {poly->GetVerts(), poly->GetLines(), poly->GetStrips()})
    if (other != nullptr && other->GetNumberOfCells() > 0) return nullptr;
  return poly;
}

template <typename Offsets, typename Connectivity, typename Point>
void boundsOf(const Offsets* offsets, const Connectivity* connectivity, const Point* points,
              vtkIdType cellId, double bounds[6]) {
  bounds[0] = bounds[2] = bounds[4] = std::numeric_limits<double>::infinity();
  bounds[1] = bounds[3] = bounds[5] = -std::numeric_limits<double>::infinity();
  for (auto k = offsets[cellId]; k < offsets[cellId + 1]; ++k) {
    const Point* p = points + 3 * static_cast<vtkIdType>(connectivity[k]);
    for (int i = 0; i < 3; ++i) {
      bounds[2 * i] = std::min(bounds[2 * i], static_cast<double>(p[i]));
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], static_cast<double>(p[i]));
    }
  }
}

// Whether the segment p + s d, s in [0, sMax], meets the box (slabs).
bool segmentMeetsBox(const double p[3], const double d[3], const double box[6], double sMax) {
  double s0 = 0.0, s1 = sMax;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (p[i] < box[2 * i] || p[i] > box[2 * i + 1]) return false;
      continue;
    }
    double a = (box[2 * i] - p[i]) / d[i], b = (box[2 * i + 1] - p[i]) / d[i];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
    if (s0 > s1) return false;
  }
  return true;
}

}  // namespace

// vtkStaticCellLocator's default density: a pick tests a few hundred bounds at most.
GridCellLocator::GridCellLocator() { NumberOfCellsPerNode = 10; }

vtkMTimeType GridCellLocator::geometryTime() const {
  auto* poly = vtkPolyData::SafeDownCast(DataSet);
  if (poly == nullptr) return DataSet->GetMTime();
  vtkMTimeType t = poly->GetPoints() != nullptr ? poly->GetPoints()->GetMTime() : 0;
  for (vtkCellArray* cells :
       {poly->GetVerts(), poly->GetLines(), poly->GetPolys(), poly->GetStrips()})
    if (cells != nullptr) t = std::max(t, cells->GetMTime());
  return t;
}

void GridCellLocator::BuildLocator() {
  if (DataSet == nullptr) return;
  if (!binStart_.empty() && BuildTime > geometryTime()) return;
  build();
}

void GridCellLocator::FreeSearchStructure() {
  binStart_ = {};
  cells_ = {};
}

size_t GridCellLocator::structureBytes() const {
  return binStart_.capacity() * sizeof(int64_t) + cells_.capacity() * sizeof(int32_t);
}

bool GridCellLocator::cellBounds(vtkIdType cellId, double bounds[6]) const {
  vtkPolyData* poly = polygonsOnly(DataSet);
  if (poly == nullptr) {
    DataSet->GetCellBounds(cellId, bounds);
    return true;
  }
  vtkCellArray* polys = poly->GetPolys();
  vtkDataArray* pointData = poly->GetPoints()->GetData();
  auto withPoints = [&](const auto* offsets, const auto* connectivity) {
    if (auto* d = vtkDoubleArray::FastDownCast(pointData)) {
      boundsOf(offsets, connectivity, d->GetPointer(0), cellId, bounds);
    } else if (auto* f = vtkFloatArray::FastDownCast(pointData)) {
      boundsOf(offsets, connectivity, f->GetPointer(0), cellId, bounds);
    } else {
      poly->GetCellBounds(cellId, bounds);
    }
  };
  if (polys->IsStorage64Bit())
    withPoints(polys->GetOffsetsArray64()->GetPointer(0),
               polys->GetConnectivityArray64()->GetPointer(0));
  else
    withPoints(polys->GetOffsetsArray32()->GetPointer(0),
               polys->GetConnectivityArray32()->GetPointer(0));
  return true;
}

void GridCellLocator::loadCell(vtkIdType cellId, vtkGenericCell* cell) const {
  vtkPolyData* poly = polygonsOnly(DataSet);
  if (poly == nullptr) {
    DataSet->GetCell(cellId, cell);
    return;
  }
  // Read from the cell array itself: vtkPolyData::GetCell would build the polydata's cell map
  // (8 bytes a cell) for a lookup that is the identity here.
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  poly->GetPolys()->GetCellAtId(cellId, size, ids);
  cell->SetCellType(size == 3 ? VTK_TRIANGLE : (size == 4 ? VTK_QUAD : VTK_POLYGON));
  cell->PointIds->SetNumberOfIds(size);
  cell->Points->SetNumberOfPoints(size);
  vtkPoints* points = poly->GetPoints();
  for (vtkIdType i = 0; i < size; ++i) {
    cell->PointIds->SetId(i, ids[i]);
    cell->Points->SetPoint(i, points->GetPoint(ids[i]));
  }
}

void GridCellLocator::binRange(const double bounds[6], int lo[3], int hi[3]) const {
  // Clamped before the cast (which then truncates a non-negative value, as floor would): no
  // floor call, and no undefined cast of a far point's huge bin index.
  for (int i = 0; i < 3; ++i) {
    const double last = divisions_[i] - 1;
    const double a = (bounds[2 * i] - binTol_ - origin_[i]) * inverseBinSize_[i];
    const double b = (bounds[2 * i + 1] + binTol_ - origin_[i]) * inverseBinSize_[i];
    lo[i] = static_cast<int>(std::clamp(a, 0.0, last));
    hi[i] = static_cast<int>(std::clamp(b, 0.0, last));
  }
}

void GridCellLocator::build() {
  FreeSearchStructure();
  const vtkIdType n = DataSet->GetNumberOfCells();
  if (n <= 0 || n > std::numeric_limits<int32_t>::max()) return;
  double bounds[6];
  DataSet->GetBounds(bounds);
  double extent[3], largest = 0.0;
  for (int i = 0; i < 3; ++i) {
    extent[i] = bounds[2 * i + 1] - bounds[2 * i];
    largest = std::max(largest, extent[i]);
  }
  if (largest <= 0.0) largest = 1.0;
  // About NumberOfCellsPerNode cells per bin of the box; a flat dimension gets one division.
  const double targetBins =
      std::max(1.0, static_cast<double>(n) / std::max(1, NumberOfCellsPerNode));
  int active = 0;
  double volume = 1.0;
  for (double e : extent)
    if (e > 1e-9 * largest) {
      ++active;
      volume *= e;
    }
  const double h = active > 0 ? std::pow(volume / targetBins, 1.0 / active) : largest;
  for (int i = 0; i < 3; ++i) {
    const bool flat = extent[i] <= 1e-9 * largest;
    divisions_[i] = flat ? 1 : std::clamp(static_cast<int>(std::ceil(extent[i] / h)), 1, 1 << 10);
    const double e = flat ? largest * 1e-6 : extent[i];
    origin_[i] = bounds[2 * i] - (flat ? e / 2 : 0.0);
    binSize_[i] = e / divisions_[i];
    inverseBinSize_[i] = 1.0 / binSize_[i];
  }
  binTol_ = 0.01 * std::sqrt(binSize_[0] * binSize_[0] + binSize_[1] * binSize_[1] +
                             binSize_[2] * binSize_[2]);
  const int64_t bins = int64_t{divisions_[0]} * divisions_[1] * divisions_[2];
  const int64_t dx = divisions_[0], dxy = int64_t{divisions_[0]} * divisions_[1];

  // Counting sort of the (cell, bin) fragments: each worker counts its chunk of cells per bin,
  // then writes them at its own cursor, so a bin lists its cells in ascending order.
  const bool threadSafe = polygonsOnly(DataSet) != nullptr;
  const int workers = threadSafe ? std::max(1, std::min<int>(core::workerCount(), n / 65536)) : 1;
  const vtkIdType chunk = (n + workers - 1) / workers;
  std::vector<std::vector<int64_t>> counts(workers, std::vector<int64_t>(bins + 1, 0));
  // The common case read straight (32-bit cells, double points): the dispatch of cellBounds()
  // per cell cost as much as the binning itself at 4.8M triangles.
  const vtkTypeInt32* offsets32 = nullptr;
  const vtkTypeInt32* connectivity32 = nullptr;
  const double* points64 = nullptr;
  if (vtkPolyData* poly = polygonsOnly(DataSet)) {
    auto* points = vtkDoubleArray::FastDownCast(poly->GetPoints()->GetData());
    if (points != nullptr && !poly->GetPolys()->IsStorage64Bit()) {
      offsets32 = poly->GetPolys()->GetOffsetsArray32()->GetPointer(0);
      connectivity32 = poly->GetPolys()->GetConnectivityArray32()->GetPointer(0);
      points64 = points->GetPointer(0);
    }
  }
  auto forCells = [&](auto&& body) {
    auto run = [&](int w) {
      const vtkIdType begin = w * chunk, end = std::min(n, begin + chunk);
      double b[6];
      int lo[3], hi[3];
      for (vtkIdType c = begin; c < end; ++c) {
        if (points64 != nullptr)
          boundsOf(offsets32, connectivity32, points64, c, b);
        else
          cellBounds(c, b);
        binRange(b, lo, hi);
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i) body(w, c, i + j * dx + k * dxy);
      }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(run, w);
    run(0);
    for (auto& t : threads) t.join();
  };
  forCells([&](int w, vtkIdType, int64_t bin) { ++counts[w][bin]; });
  binStart_.assign(bins + 1, 0);
  int64_t total = 0;
  for (int64_t b = 0; b < bins; ++b) {
    binStart_[b] = total;
    for (int w = 0; w < workers; ++w) {
      const int64_t c = counts[w][b];
      counts[w][b] = total;  // now the worker's cursor in that bin
      total += c;
    }
  }
  binStart_[bins] = total;
  cells_.resize(total);
  forCells(
      [&](int w, vtkIdType c, int64_t bin) { cells_[counts[w][bin]++] = static_cast<int32_t>(c); });
  BuildTime.Modified();
}

int GridCellLocator::IntersectWithLine(const double p1[3], const double p2[3], double tol,
                                       double& t, double x[3], double pcoords[3], int& subId,
                                       vtkIdType& cellId, vtkGenericCell* cell) {
  cellId = -1;
  if (binStart_.empty() || DataSet == nullptr) return 0;
  vtkNew<vtkGenericCell> own;
  if (cell == nullptr) cell = own;
  const double d[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  // The part of the segment inside the grid.
  double grid[6];
  for (int i = 0; i < 3; ++i) {
    grid[2 * i] = origin_[i] - binTol_;
    grid[2 * i + 1] = origin_[i] + divisions_[i] * binSize_[i] + binTol_;
  }
  double s0 = 0.0, s1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (p1[i] < grid[2 * i] || p1[i] > grid[2 * i + 1]) return 0;
      continue;
    }
    double a = (grid[2 * i] - p1[i]) / d[i], b = (grid[2 * i + 1] - p1[i]) / d[i];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
  }
  if (s0 > s1) return 0;
  // Walk the bins the segment crosses, nearest first (Amanatides and Woo); a hit no farther
  // than the current bin's far side is the nearest: a nearer one lies in a bin already seen.
  int ijk[3], step[3];
  double next[3], delta[3];
  for (int i = 0; i < 3; ++i) {
    const double q = p1[i] + s0 * d[i];
    ijk[i] = std::clamp(static_cast<int>(std::floor((q - origin_[i]) / binSize_[i])), 0,
                        divisions_[i] - 1);
    step[i] = d[i] > 0.0 ? 1 : (d[i] < 0.0 ? -1 : 0);
    if (step[i] == 0) {
      next[i] = delta[i] = std::numeric_limits<double>::infinity();
    } else {
      const double boundary = origin_[i] + (ijk[i] + (step[i] > 0 ? 1 : 0)) * binSize_[i];
      next[i] = (boundary - p1[i]) / d[i];
      delta[i] = binSize_[i] / std::abs(d[i]);
    }
  }
  double best = std::numeric_limits<double>::infinity();
  vtkIdType bestId = -1;
  double bestX[3], bestPcoords[3];
  int bestSub = 0;
  for (;;) {
    const int64_t bin =
        ijk[0] + ijk[1] * int64_t{divisions_[0]} + ijk[2] * int64_t{divisions_[0]} * divisions_[1];
    for (int64_t k = binStart_[bin]; k < binStart_[bin + 1]; ++k) {
      const vtkIdType id = cells_[k];
      double box[6];
      cellBounds(id, box);
      for (int i = 0; i < 3; ++i) {
        box[2 * i] -= tol;
        box[2 * i + 1] += tol;
      }
      if (!segmentMeetsBox(p1, d, box, std::min(1.0, best))) continue;
      loadCell(id, cell);
      double tc, xc[3], pc[3];
      int sc = 0;
      if (cell->IntersectWithLine(p1, p2, tol, tc, xc, pc, sc) != 0 && tc < best) {
        best = tc;
        bestId = id;
        bestSub = sc;
        std::copy(xc, xc + 3, bestX);
        std::copy(pc, pc + 3, bestPcoords);
      }
    }
    const int axis = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    const double farSide = next[axis];
    if (best <= farSide || farSide > s1) break;
    ijk[axis] += step[axis];
    if (ijk[axis] < 0 || ijk[axis] >= divisions_[axis]) break;
    next[axis] += delta[axis];
  }
  if (bestId < 0) return 0;
  t = best;
  std::copy(bestX, bestX + 3, x);
  std::copy(bestPcoords, bestPcoords + 3, pcoords);
  subId = bestSub;
  cellId = bestId;
  loadCell(bestId, cell);
  return 1;
}

}  // namespace meshwire::ui
