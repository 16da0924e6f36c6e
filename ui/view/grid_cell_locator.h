// A lean cell locator for picking (paper Sec. 3.4, the cursor on the surface): a uniform grid of
// bins holding 32-bit cell ids, walked along the pick ray; only IntersectWithLine is supported.
#pragma once

#include <vtkAbstractCellLocator.h>

#include <cstdint>
#include <vector>

namespace meshwire::ui {

// Why not vtkStaticCellLocator: at 4.8M triangles it keeps every cell's bounds as six doubles,
// a 64-bit count per cell and (cell, bin) pairs, about 330 MB (137 bytes per vertex of a scan),
// and fills them while the first frame is drawn. This one keeps a bin's start (64 bits) and a
// 32-bit id per (cell, bin) fragment, about 30 MB, and recomputes a candidate's bounds from its
// points when a ray reaches it. A hit is VTK's own: every candidate whose bounds the segment
// meets is intersected by the cell's IntersectWithLine, and the nearest hit wins, so the
// picks are vtkStaticCellLocator's (tested against it).
// Building reads the points and cells only (from several threads for a vtkPolyData of polygons
// alone), so it may run on a thread of its own while the mesh is drawn.
class GridCellLocator : public vtkAbstractCellLocator {
 public:
  static GridCellLocator* New();
  vtkTypeMacro(GridCellLocator, vtkAbstractCellLocator)
      GridCellLocator(const GridCellLocator&) = delete;
  void operator=(const GridCellLocator&) = delete;

  // Builds when never built or when the points or cells changed since (not the point data).
  void BuildLocator() override;
  void FreeSearchStructure() override;
  void GenerateRepresentation(int, vtkPolyData*) override {}

  // The nearest intersection of the segment p1-p2 with a cell (t in [0, 1] along it).
  int IntersectWithLine(const double p1[3], const double p2[3], double tol, double& t, double x[3],
                        double pcoords[3], int& subId, vtkIdType& cellId,
                        vtkGenericCell* cell) override;
  int IntersectWithLine(const double p1[3], const double p2[3], double tol, double& t, double x[3],
                        double pcoords[3], int& subId) override {
    return Superclass::IntersectWithLine(p1, p2, tol, t, x, pcoords, subId);
  }
  int IntersectWithLine(const double p1[3], const double p2[3], double tol, double& t, double x[3],
                        double pcoords[3], int& subId, vtkIdType& cellId) override {
    return Superclass::IntersectWithLine(p1, p2, tol, t, x, pcoords, subId, cellId);
  }
  int IntersectWithLine(const double p1[3], const double p2[3], vtkPoints* points,
                        vtkIdList* cellIds) override {
    return Superclass::IntersectWithLine(p1, p2, points, cellIds);
  }

  // Bytes held by the search structure (the memory test reads it).
  size_t structureBytes() const;
  const int* divisions() const { return divisions_; }

 protected:
  GridCellLocator();
  ~GridCellLocator() override = default;

 private:
  void build();
  vtkMTimeType geometryTime() const;
  bool cellBounds(vtkIdType cellId, double bounds[6]) const;
  void loadCell(vtkIdType cellId, vtkGenericCell* cell) const;
  void binRange(const double bounds[6], int lo[3], int hi[3]) const;

  double origin_[3]{};
  double binSize_[3]{1.0, 1.0, 1.0};
  double inverseBinSize_[3]{1.0, 1.0,
                            1.0};  // multiplied, not divided: the build bins 4.8M cells twice
  double binTol_ = 0.0;
  int divisions_[3]{1, 1, 1};
  std::vector<int64_t> binStart_;  // bins + 1 entries into cells_
  std::vector<int32_t> cells_;     // cell ids, bin by bin, ascending within a bin
};

}  // namespace meshwire::ui
