// GridCellLocator against vtkStaticCellLocator: the same nearest hits (t, point, cell) for
// random segments through a sphere and a flat grid, with a fraction of the memory.
#include "ui/view/grid_cell_locator.h"

#include <vtkCellArray.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>
#include <vtkTriangleFilter.h>

#include <QTest>
#include <cmath>
#include <random>

#include "gui_test_registry.h"
#include "gui_test_support.h"

using meshwire::ui::GridCellLocator;

namespace {

struct Hit {
  int found = 0;
  double t = 0.0;
  double x[3]{};
  vtkIdType cell = -1;
};

template <typename Locator>
Hit cast(Locator* locator, const double a[3], const double b[3]) {
  Hit hit;
  double pcoords[3];
  int subId = 0;
  vtkNew<vtkGenericCell> cell;
  hit.found = locator->IntersectWithLine(a, b, 1e-9, hit.t, hit.x, pcoords, subId, hit.cell, cell);
  return hit;
}

// Every segment from outside the mesh's box through a random point near the mesh.
int compareOnRandomSegments(vtkPolyData* mesh, int count, int cellsPerBin = 10) {
  vtkNew<vtkStaticCellLocator> reference;
  reference->SetDataSet(mesh);
  reference->BuildLocator();
  vtkNew<GridCellLocator> grid;
  grid->SetNumberOfCellsPerNode(cellsPerBin);
  grid->SetDataSet(mesh);
  grid->BuildLocator();
  double bounds[6];
  mesh->GetBounds(bounds);
  std::mt19937 random(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < count; ++i) {
    double target[3], dir[3];
    for (int k = 0; k < 3; ++k) {
      const double c = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
      const double h = 0.5 * (bounds[2 * k + 1] - bounds[2 * k]) + 0.1;
      target[k] = c + 1.1 * h * unit(random);
      dir[k] = unit(random);
    }
    const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    double a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = target[k] - 6.0 * dir[k] / len;
      b[k] = target[k] + 6.0 * dir[k] / len;
    }
    const Hit expected = cast(reference.Get(), a, b);
    const Hit got = cast(grid.Get(), a, b);
    if (expected.found != got.found) return -1 - i;
    if (!expected.found) continue;
    ++hits;
    if (std::abs(expected.t - got.t) > 1e-12) return -1 - i;
    for (int k = 0; k < 3; ++k)
      if (std::abs(expected.x[k] - got.x[k]) > 1e-9) return -1 - i;
    // Cells sharing the hit (an edge, a vertex) tie: then the grid's cell is hit at that t too.
    if (expected.cell != got.cell) {
      vtkNew<vtkGenericCell> cell;
      mesh->GetCell(got.cell, cell);
      double t, x[3], pcoords[3];
      int subId;
      if (cell->IntersectWithLine(a, b, 1e-9, t, x, pcoords, subId) == 0 ||
          std::abs(t - expected.t) > 1e-12)
        return -1 - i;
    }
  }
  return hits;
}

// As the GUI's mesh is stored: double points, 32-bit cells (the build reads those straight).
void storeAsTheGuiDoes(vtkPolyData* mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(mesh->GetPoints());
  mesh->SetPoints(points);
  mesh->GetPolys()->ConvertTo32BitStorage();
}

}  // namespace

class GridCellLocatorTest : public QObject {
  Q_OBJECT

 private slots:
  void sameNearestHitsAsVtkStaticCellLocatorOnASphere() {
    auto sphere = meshwire::test::sphereWithHeight(2.0, 48);
    const int hits = compareOnRandomSegments(sphere, 3000);
    QVERIFY2(hits > 1000, qPrintable(QString("first mismatch or hit count: %1").arg(hits)));
    storeAsTheGuiDoes(sphere);
    QCOMPARE(sphere->GetPoints()->GetDataType(), VTK_DOUBLE);
    QVERIFY(!sphere->GetPolys()->IsStorage64Bit());
    QCOMPARE(compareOnRandomSegments(sphere, 3000), hits);
  }

  void sameNearestHitsWhenTrianglesSpanManyBins() {
    // A coarse sphere in a fine grid: a triangle met in the first bin may be hit farther on
    // than a nearer triangle met later, so the walk must not stop at the first hit.
    auto sphere = meshwire::test::sphereWithHeight(2.0, 6);
    const int hits = compareOnRandomSegments(sphere, 3000, /*cellsPerBin=*/1);
    QVERIFY2(hits > 1000, qPrintable(QString("first mismatch or hit count: %1").arg(hits)));
  }

  void sameNearestHitsInATriangleSoup() {
    // Large triangles crossing each other at random: a ray meets many, in any order of bins.
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int t = 0; t < 200; ++t) {
      const double c[3] = {unit(random), unit(random), unit(random)};
      vtkIdType ids[3];
      for (vtkIdType& id : ids)
        id = points->InsertNextPoint(c[0] + 0.6 * unit(random), c[1] + 0.6 * unit(random),
                                     c[2] + 0.6 * unit(random));
      cells->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> soup;
    soup->SetPoints(points);
    soup->SetPolys(cells);
    const int hits = compareOnRandomSegments(soup, 3000, /*cellsPerBin=*/1);
    QVERIFY2(hits > 1000, qPrintable(QString("first mismatch or hit count: %1").arg(hits)));
    storeAsTheGuiDoes(soup);
    QCOMPARE(compareOnRandomSegments(soup, 3000, /*cellsPerBin=*/1), hits);
  }

  void sameNearestHitsOnAFlatGrid() {
    // One flat dimension: the grid gets a single division there.
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(60, 40);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(plane->GetOutputPort());
    triangles->Update();
    const int hits = compareOnRandomSegments(triangles->GetOutput(), 2000);
    QVERIFY2(hits > 500, qPrintable(QString("first mismatch or hit count: %1").arg(hits)));
  }

  void missesAndEmptyMeshes() {
    auto sphere = meshwire::test::sphereWithHeight(2.0, 24);
    vtkNew<GridCellLocator> grid;
    grid->SetDataSet(sphere);
    grid->BuildLocator();
    const double a[3] = {5.0, 5.0, -5.0}, b[3] = {5.0, 5.0, 5.0};
    QCOMPARE(cast(grid.Get(), a, b).found, 0);
    // A segment ending before the surface does not reach it.
    const double c[3] = {0.0, 0.0, 5.0}, d[3] = {0.0, 0.0, 2.5};
    QCOMPARE(cast(grid.Get(), c, d).found, 0);
    const double e[3] = {0.0, 0.0, 1.5};
    const Hit inside = cast(grid.Get(), c, e);
    QCOMPARE(inside.found, 1);
    QVERIFY(std::abs(inside.x[2] - 2.0) < 0.01);
    vtkNew<vtkPolyData> empty;
    vtkNew<GridCellLocator> none;
    none->SetDataSet(empty);
    none->BuildLocator();
    QCOMPARE(cast(none.Get(), c, e).found, 0);
  }

  void structureIsAFewBytesPerCell() {
    // The point of the class: vtkStaticCellLocator keeps 48 bytes of bounds, 8 of counts and
    // 8+ of fragments per cell; this one 4 bytes per fragment and 8 per bin.
    auto sphere = meshwire::test::sphereWithHeight(2.0, 200);
    vtkNew<GridCellLocator> grid;
    grid->SetDataSet(sphere);
    grid->BuildLocator();
    const double perCell = static_cast<double>(grid->structureBytes()) /
                           static_cast<double>(sphere->GetNumberOfCells());
    QVERIFY2(perCell < 16.0, qPrintable(QString::number(perCell)));
    // Rebuilt only when the geometry changes, not when a point array is added.
    const vtkMTimeType built = grid->GetBuildTime();
    grid->BuildLocator();
    QCOMPARE(grid->GetBuildTime(), built);
    sphere->GetPoints()->Modified();
    grid->BuildLocator();
    QVERIFY(grid->GetBuildTime() > built);
  }
};

MESHWIRE_GUI_TEST(GridCellLocatorTest);

#include "grid_cell_locator_test.moc"
