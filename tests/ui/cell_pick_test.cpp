// SurfacePicker on a rendered sphere: picking at a vertex's projected pixel returns that vertex
// and a hit on the sphere; misses are empty; the locator is built once per mesh geometry.
#include "ui/view/cell_pick.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <QTest>
#include <cmath>

#include "gui_test_registry.h"
#include "gui_test_support.h"
#include "ui/view/vtk_view_widget.h"

using meshwire::ui::SurfacePicker;
using meshwire::ui::VtkViewWidget;

class SurfacePickerTest : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    view_ = std::make_unique<VtkViewWidget>();
    mesh_ = meshwire::test::sphereWithHeight(2.0, 24);
    mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper_->SetInputData(mesh_);
    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(mapper_);
    view_->renderer()->AddActor(actor_);
    view_->resize(500, 400);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->resetCamera();
    view_->grabFrame();  // camera clipping range and window size as the user sees them
  }

  void cleanup() { view_.reset(); }

  void pickAtProjectedVertexReturnsIt() {
    SurfacePicker picker;
    picker.setMesh(mesh_, actor_);
    vtkRenderer* renderer = view_->renderer();
    double cameraPos[3];
    renderer->GetActiveCamera()->GetPosition(cameraPos);
    int checked = 0;
    for (vtkIdType v = 0; v < mesh_->GetNumberOfPoints(); v += 7) {
      double p[3];
      mesh_->GetPoint(v, p);
      // Only vertices facing the camera squarely (normal = p / r on a sphere at the origin).
      double toCamera[3] = {cameraPos[0] - p[0], cameraPos[1] - p[1], cameraPos[2] - p[2]};
      vtkMath::Normalize(toCamera);
      double normal[3] = {p[0] / 2.0, p[1] / 2.0, p[2] / 2.0};
      if (vtkMath::Dot(normal, toCamera) < 0.5) {
        continue;
      }
      renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
      renderer->WorldToDisplay();
      double display[3];
      renderer->GetDisplayPoint(display);
      const auto hit = picker.pick(static_cast<int>(std::lround(display[0])),
                                   static_cast<int>(std::lround(display[1])), renderer);
      QVERIFY2(hit.has_value(), qPrintable(QString("vertex %1").arg(v)));
      QCOMPARE(hit->vertexId, v);
      QCOMPARE(hit->vertexPosition[0], p[0]);
      // The hit lies on the sphere's surface (within the facet's sagitta) near the vertex.
      const double r = std::sqrt(vtkMath::Dot(hit->position.data(), hit->position.data()));
      QVERIFY2(std::abs(r - 2.0) < 0.05, qPrintable(QString::number(r)));
      QVERIFY(std::sqrt(vtkMath::Distance2BetweenPoints(hit->position.data(), p)) < 0.1);
      // The picked cell contains the vertex.
      vtkIdType npts = 0;
      const vtkIdType* ids = nullptr;
      mesh_->GetCellPoints(hit->cellId, npts, ids);
      QVERIFY(std::find(ids, ids + npts, v) != ids + npts);
      ++checked;
    }
    QVERIFY2(checked >= 20, qPrintable(QString::number(checked)));
  }

  void trianglesArePickedWithoutACellMap() {
    // A mesh of polygons alone is picked from its cell array: no vtkPolyData cell map (8 bytes
    // a cell, 39 MB for a scan) is built, on the locator's thread or at the pick.
    auto mesh = meshwire::test::sphereWithHeight(2.0, 24);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    view_->renderer()->RemoveActor(actor_);
    view_->renderer()->AddActor(actor);
    view_->grabFrame();
    QVERIFY(mesh->NeedToBuildCells());
    SurfacePicker picker;
    picker.setMesh(mesh, actor, /*background=*/true);
    picker.waitUntilReady();
    const int cx = view_->renderWindow()->GetSize()[0] / 2;
    const int cy = view_->renderWindow()->GetSize()[1] / 2;
    const auto hit = picker.pick(cx, cy, view_->renderer());
    QVERIFY(hit.has_value());
    QVERIFY(mesh->NeedToBuildCells());
    // The same cell and points as the cell map gives.
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(hit->cellId, npts, ids);
    QCOMPARE(npts, vtkIdType{3});
    for (int k = 0; k < 3; ++k) QCOMPARE(hit->trianglePoints[static_cast<size_t>(k)], ids[k]);
    QVERIFY(std::find(ids, ids + npts, hit->vertexId) != ids + npts);
  }

  void missIsEmpty() {
    SurfacePicker picker;
    picker.setMesh(mesh_, actor_);
    QVERIFY(!picker.pick(2, 2, view_->renderer()).has_value());
    QVERIFY(!picker.pick(2, 2, nullptr).has_value());
    SurfacePicker empty;
    QVERIFY(!empty.pick(250, 200, view_->renderer()).has_value());
  }

  void locatorBuiltOncePerGeometry() {
    SurfacePicker picker;
    picker.setMesh(mesh_, actor_);
    QCOMPARE(picker.locatorBuilds(), 1);
    // The window centre, on the sphere (device pixels, whatever the device pixel ratio).
    const int cx = view_->renderWindow()->GetSize()[0] / 2;
    const int cy = view_->renderWindow()->GetSize()[1] / 2;
    for (int i = 0; i < 5; ++i) {
      QVERIFY(picker.pick(cx + i, cy, view_->renderer()).has_value());
    }
    picker.setMesh(mesh_, actor_);
    QCOMPARE(picker.locatorBuilds(), 1);
    // Moving the points invalidates the locator: the next pick rebuilds it.
    mesh_->GetPoints()->Modified();
    QVERIFY(picker.pick(cx, cy, view_->renderer()).has_value());
    QCOMPARE(picker.locatorBuilds(), 2);
    QVERIFY(picker.pick(cx, cy, view_->renderer()).has_value());
    QCOMPARE(picker.locatorBuilds(), 2);
  }

  void backgroundBuildPicksTheSameOnceReady() {
    // The locator built on its own thread (the GUI's open) gives the picks of one built at
    // once; while it runs, picks find nothing rather than block.
    const int cx = view_->renderWindow()->GetSize()[0] / 2;
    const int cy = view_->renderWindow()->GetSize()[1] / 2;
    SurfacePicker direct;
    direct.setMesh(mesh_, actor_);
    SurfacePicker background;
    background.setMesh(mesh_, actor_, /*background=*/true);
    const auto early = background.pick(cx, cy, view_->renderer());
    QVERIFY(!early.has_value() || background.ready());
    background.waitUntilReady();
    QVERIFY(background.ready());
    QCOMPARE(background.locatorBuilds(), 1);
    for (int i = -20; i <= 20; i += 4) {
      const auto a = direct.pick(cx + i, cy - i, view_->renderer());
      const auto b = background.pick(cx + i, cy - i, view_->renderer());
      QCOMPARE(a.has_value(), b.has_value());
      if (a) {
        QCOMPARE(b->cellId, a->cellId);
        QCOMPARE(b->vertexId, a->vertexId);
      }
    }
    QCOMPARE(background.locatorBuilds(), 1);
    // Setting the same mesh again (in the background) does not rebuild it.
    background.setMesh(mesh_, actor_, true);
    background.waitUntilReady();
    QVERIFY(background.pick(cx, cy, view_->renderer()).has_value());
  }

  void otherActorsDoNotHideTheMesh() {
    // A second sphere in front of the mesh (a cursor marker, say) is not pickable through
    // the pick list: the mesh under it is still found.
    auto marker = meshwire::test::sphereWithHeight(0.5, 12);
    vtkNew<vtkPolyDataMapper> markerMapper;
    markerMapper->SetInputData(marker);
    vtkNew<vtkActor> markerActor;
    markerActor->SetMapper(markerMapper);
    markerActor->SetPosition(0.0, 0.0, 3.0);
    view_->renderer()->AddActor(markerActor);
    view_->grabFrame();
    SurfacePicker picker;
    picker.setMesh(mesh_, actor_);
    double cameraPos[3];
    view_->renderer()->GetActiveCamera()->GetPosition(cameraPos);
    view_->renderer()->SetWorldPoint(0.0, 0.0, 2.0, 1.0);
    view_->renderer()->WorldToDisplay();
    double display[3];
    view_->renderer()->GetDisplayPoint(display);
    const auto hit = picker.pick(static_cast<int>(std::lround(display[0])),
                                 static_cast<int>(std::lround(display[1])), view_->renderer());
    QVERIFY(hit.has_value());
    QVERIFY(std::abs(hit->position[2] - 2.0) < 0.05);
  }

 private:
  std::unique_ptr<VtkViewWidget> view_;
  vtkSmartPointer<vtkPolyData> mesh_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

MESHWIRE_GUI_TEST(SurfacePickerTest);

#include "cell_pick_test.moc"
