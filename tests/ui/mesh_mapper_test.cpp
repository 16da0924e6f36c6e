// MeshMapper draws what vtkOpenGLPolyDataMapper draws, pixel for pixel (plain, coloured by a
// point array, wireframe, quads), and uploads a triangle surface's cells only when they change.
#include "ui/view/mesh_mapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QTest>

#include "gui_test_registry.h"
#include "gui_test_support.h"
#include "ui/view/vtk_view_widget.h"

using meshwire::ui::MeshMapper;
using meshwire::ui::VtkViewWidget;

namespace {

// As the core mesh's display copy is stored: double points, 32-bit cells (the direct paths).
vtkSmartPointer<vtkPolyData> sphere32(int resolution) {
  auto sphere = meshwire::test::sphereWithHeight(2.0, resolution);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(sphere->GetPoints());
  sphere->SetPoints(points);
  sphere->GetPolys()->ConvertTo32BitStorage();
  return sphere;
}

}  // namespace

class MeshMapperTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    view_ = std::make_unique<VtkViewWidget>();
    actor_ = vtkSmartPointer<vtkActor>::New();
    view_->renderer()->AddActor(actor_);
    view_->resize(400, 300);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  }

  void cleanup() { view_.reset(); }

  void trianglesDrawnAsVtkDrawsThem() {
    auto sphere = sphere32(40);
    const QImage reference = frameWith(vtkSmartPointer<vtkPolyDataMapper>::New(), sphere);
    vtkNew<MeshMapper> mapper;
    const QImage direct = frameWith(mapper.Get(), sphere);
    QCOMPARE(mapper->directIndexUploads(), 1);
    QVERIFY(meshwire::test::pixelStats(direct, view_->background()).foregroundShare > 0.1);
    QVERIFY(direct == reference);
  }

  void colouredByAPointArrayAsVtk() {
    auto sphere = sphere32(40);
    auto colour = [](vtkPolyDataMapper* m) {
      m->ScalarVisibilityOn();
      m->SetScalarModeToUsePointFieldData();
      m->SelectColorArray("height");
      m->SetScalarRange(-2.0, 2.0);
    };
    auto vtkMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    colour(vtkMapper);
    const QImage reference = frameWith(vtkMapper, sphere);
    vtkNew<MeshMapper> mapper;
    colour(mapper);
    const QImage direct = frameWith(mapper.Get(), sphere);
    const auto stats = meshwire::test::pixelStats(direct, view_->background());
    QVERIFY(stats.redDominant > 100 && stats.blueDominant > 100);
    QVERIFY(direct == reference);
  }

  void pointArraysDoNotReuploadTheCells() {
    // The GUI adds the fields' arrays once they are ready: the colours change, the cells not.
    auto sphere = sphere32(40);
    vtkNew<MeshMapper> mapper;
    const QImage plain = frameWith(mapper.Get(), sphere);
    QCOMPARE(mapper->directIndexUploads(), 1);
    vtkNew<vtkFloatArray> field;
    field->SetName("field");
    field->SetNumberOfValues(sphere->GetNumberOfPoints());
    for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
      field->SetValue(i, static_cast<float>(i % 7));
    sphere->GetPointData()->AddArray(field);
    sphere->Modified();
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("field");
    mapper->SetScalarRange(0.0, 6.0);
    const int boundsBefore = mapper->boundsComputations();
    const QImage coloured = view_->grabFrame();
    QVERIFY(coloured != plain);
    QCOMPARE(mapper->directIndexUploads(), 1);
    // Nor recompute the bounds, which are VTK's cell bounds.
    double bounds[6], cells[6];
    mapper->GetBounds(bounds);
    QCOMPARE(mapper->boundsComputations(), boundsBefore);
    sphere->GetCellsBounds(cells);
    for (int i = 0; i < 6; ++i) QCOMPARE(bounds[i], cells[i]);
    // New cells are uploaded again.
    sphere->GetPolys()->Modified();
    view_->grabFrame();
    QCOMPARE(mapper->directIndexUploads(), 2);
    QCOMPARE(mapper->boundsComputations(), boundsBefore + 1);
  }

  void wireframeAndBackAsVtk() {
    // VTK's own path draws the wireframe; back on the surface the triangles are uploaded again
    // (the wireframe's line indices replaced them).
    auto sphere = sphere32(24);
    const QImage referenceSurface = frameWith(vtkSmartPointer<vtkPolyDataMapper>::New(), sphere);
    actor_->GetProperty()->SetRepresentationToWireframe();
    const QImage referenceWire = view_->grabFrame();
    actor_->GetProperty()->SetRepresentationToSurface();
    vtkNew<MeshMapper> mapper;
    QVERIFY(frameWith(mapper.Get(), sphere) == referenceSurface);
    actor_->GetProperty()->SetRepresentationToWireframe();
    QVERIFY(view_->grabFrame() == referenceWire);
    QCOMPARE(mapper->directIndexUploads(), 1);
    actor_->GetProperty()->SetRepresentationToSurface();
    QVERIFY(view_->grabFrame() == referenceSurface);
    QCOMPARE(mapper->directIndexUploads(), 2);
    // And the wireframe once more: VTK must rebuild its lines, not trust its old key.
    actor_->GetProperty()->SetRepresentationToWireframe();
    QVERIFY(view_->grabFrame() == referenceWire);
  }

  void boundsIgnorePointsNoCellUses() {
    // A far point no triangle uses stays out of the bounds (VTK's GetCellsBounds too).
    auto sphere = sphere32(12);
    sphere->GetPoints()->InsertNextPoint(50.0, 0.0, 0.0);
    vtkNew<MeshMapper> mapper;
    mapper->SetInputData(sphere);
    double bounds[6], cells[6];
    mapper->GetBounds(bounds);
    sphere->GetCellsBounds(cells);
    for (int i = 0; i < 6; ++i) QCOMPARE(bounds[i], cells[i]);
    QVERIFY(bounds[1] < 2.01);
  }

  void sixtyFourBitCellsTakeVtksPath() {
    auto sphere = meshwire::test::sphereWithHeight(2.0, 24);
    sphere->GetPolys()->ConvertTo64BitStorage();
    const QImage reference = frameWith(vtkSmartPointer<vtkPolyDataMapper>::New(), sphere);
    vtkNew<MeshMapper> mapper;
    QVERIFY(frameWith(mapper.Get(), sphere) == reference);
    QCOMPARE(mapper->directIndexUploads(), 0);
  }

  void quadsTakeVtksPath() {
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(8, 6);
    plane->Update();
    vtkSmartPointer<vtkPolyData> quads = plane->GetOutput();
    const QImage reference = frameWith(vtkSmartPointer<vtkPolyDataMapper>::New(), quads);
    vtkNew<MeshMapper> mapper;
    const QImage drawn = frameWith(mapper.Get(), quads);
    QCOMPARE(mapper->directIndexUploads(), 0);
    QVERIFY(meshwire::test::pixelStats(drawn, view_->background()).foregroundShare > 0.1);
    QVERIFY(drawn == reference);
  }

 private:
  QImage frameWith(vtkPolyDataMapper* mapper, vtkPolyData* data) {
    mapper->SetInputData(data);
    actor_->SetMapper(mapper);
    view_->resetCamera();
    return view_->grabFrame();
  }

  std::unique_ptr<VtkViewWidget> view_;
  vtkSmartPointer<vtkActor> actor_;
};

MESHWIRE_GUI_TEST(MeshMapperTest);

#include "mesh_mapper_test.moc"
