#include "ui/interaction/feature_scene.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include "core/wrap/shortest_path_tree.h"

namespace meshwire::ui {

namespace {

// Lines sit a little above the surface along the vertex normal so the mesh never hides them.
core::Vec3 lifted(const core::Mesh& mesh, VertexId v, double lift) {
  return mesh.point(v) + lift * mesh.vertexNormals()[static_cast<size_t>(v)];
}

// A surface point lifted along the barycentric mix of its triangle's vertex normals: the
// mix is continuous across edges, where face normals jump. A refined curve passing close to a
// vertex crosses every triangle of its fan within a hair of it; lifted by face normals those
// crossings fanned out into spikes of the tube drawn through them.
core::Vec3 lifted(const core::Mesh& mesh, const core::SurfacePoint& p, double lift) {
  if (p.triangle < 0) return p.position;
  const auto& corners = mesh.triangles()[static_cast<size_t>(p.triangle)];
  core::Vec3 n = core::Vec3::Zero();
  for (int k = 0; k < 3; ++k)
    n += p.barycentric[k] * mesh.vertexNormals()[static_cast<size_t>(corners[k])];
  const double norm = n.norm();
  n = norm > 0.0 ? core::Vec3(n / norm) : mesh.faceNormals()[static_cast<size_t>(p.triangle)];
  return p.position + lift * n;
}

void setPolyline(vtkPolyData* data, const core::Mesh& mesh, const std::vector<VertexId>& path,
                 double lift) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("MeshVertexId");
  points->SetNumberOfPoints(static_cast<vtkIdType>(path.size()));
  for (size_t i = 0; i < path.size(); ++i) {
    const core::Vec3 p = lifted(mesh, path[i], lift);
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
    ids->InsertNextValue(path[i]);
  }
  if (path.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(path.size()));
    for (size_t i = 0; i < path.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  data->Initialize();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetPointData()->AddArray(ids);
  data->Modified();
}

// A vertex field at a surface point: its barycentric mix over the point's triangle.
float interpolated(const core::Mesh& mesh, const std::vector<float>& field,
                   const core::SurfacePoint& p) {
  const auto& corners = mesh.triangles()[static_cast<size_t>(p.triangle)];
  double value = 0.0;
  for (int k = 0; k < 3; ++k) value += p.barycentric[k] * field[static_cast<size_t>(corners[k])];
  return static_cast<float>(value);
}

vtkSmartPointer<vtkPolyData> pointsPolyline(const std::vector<core::Vec3>& pts, bool closed) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const core::Vec3& p : pts) points->InsertNextPoint(p.x(), p.y(), p.z());
  if (pts.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(pts.size() + (closed ? 1 : 0)));
    for (size_t i = 0; i < pts.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
    if (closed) lines->InsertCellPoint(0);
  }
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

}  // namespace

FeatureScene::FeatureScene(vtkRenderer* renderer)
    : renderer_(renderer),
      liveData_(vtkSmartPointer<vtkPolyData>::New()),
      trajectoryData_(vtkSmartPointer<vtkPolyData>::New()),
      treeData_(vtkSmartPointer<vtkPolyData>::New()),
      regionData_(vtkSmartPointer<vtkPolyData>::New()) {
  static constexpr double kLive[3] = {1.0, 0.85, 0.1};
  static constexpr double kTrajectory[3] = {0.2, 1.0, 0.4};
  static constexpr double kTree[3] = {0.55, 0.75, 1.0};
  live_ = lineActor(liveData_, kLive, 3.0);
  trajectory_ = lineActor(trajectoryData_, kTrajectory, 2.0);
  tree_ = lineActor(treeData_, kTree, 1.0);
  tree_->GetProperty()->SetOpacity(0.6);

  marker_ = vtkSmartPointer<vtkActor>::New();
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    marker_->SetMapper(mapper);
    marker_->GetProperty()->SetColor(0.2, 1.0, 0.4);
    marker_->PickableOff();
  }
  window_ = vtkSmartPointer<vtkActor>::New();
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    window_->SetMapper(mapper);
    window_->GetProperty()->SetColor(0.3, 0.8, 1.0);
    window_->GetProperty()->SetOpacity(0.18);
    window_->PickableOff();
  }
  region_ = vtkSmartPointer<vtkActor>::New();
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(regionData_);
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2);
    region_->SetMapper(mapper);
    region_->GetProperty()->SetColor(1.0, 0.9, 0.3);
    region_->GetProperty()->SetOpacity(0.55);
    region_->PickableOff();
  }
  for (vtkActor* actor :
       {live_.Get(), trajectory_.Get(), tree_.Get(), marker_.Get(), window_.Get(), region_.Get()}) {
    actor->VisibilityOff();
    renderer_->AddActor(actor);
  }
}

FeatureScene::~FeatureScene() {
  removeFeatureActors();
  for (vtkActor* actor :
       {live_.Get(), trajectory_.Get(), tree_.Get(), marker_.Get(), window_.Get(), region_.Get()})
    renderer_->RemoveActor(actor);
}

vtkSmartPointer<vtkActor> FeatureScene::lineActor(vtkPolyData* data, const double rgb[3],
                                                  double width) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> FeatureScene::tubeActor(vtkPolyData* data, const double rgb[3],
                                                  double radius) {
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(data);
  tube->SetRadius(radius);
  tube->SetNumberOfSides(8);
  tube->CappingOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tube->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetAmbient(0.35);
  actor->PickableOff();
  return actor;
}

void FeatureScene::colorByBac(vtkActor* actor, vtkPolyData* data,
                              const std::vector<float>& bacAlong) {
  vtkNew<vtkFloatArray> values;
  values->SetName("BAC");
  values->SetNumberOfValues(static_cast<vtkIdType>(bacAlong.size()));
  for (size_t i = 0; i < bacAlong.size(); ++i)
    values->SetValue(static_cast<vtkIdType>(i), bacAlong[i]);
  data->GetPointData()->SetScalars(values);
  // Magenta (flat) to yellow (sharp): apart from the mesh's blue-to-red map, so a line coloured
  // by its own curvature still stands out on a BAC-coloured surface.
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.83, 0.17);
  table->SetSaturationRange(1.0, 1.0);
  table->SetValueRange(1.0, 1.0);
  table->SetTableRange(0.0, 1.0);
  table->Build();
  vtkMapper* mapper = actor->GetMapper();
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(0.0, 1.0);
  mapper->SetScalarModeToUsePointData();
  mapper->ScalarVisibilityOn();
}

double FeatureScene::lift(const Document& document) const {
  return 0.15 * document.mesh().meanEdgeLength();
}

vtkPolyData* FeatureScene::livePathData() const { return liveData_; }

void FeatureScene::removeFeatureActors() {
  for (auto* list : {&paths_, &curves_, &seeds_}) {
    for (auto& actor : *list) renderer_->RemoveActor(actor);
    list->clear();
  }
}

void FeatureScene::clear() {
  removeFeatureActors();
  for (vtkActor* actor :
       {live_.Get(), trajectory_.Get(), tree_.Get(), marker_.Get(), window_.Get(), region_.Get()})
    actor->VisibilityOff();
  treeRoot_ = -1;
}

void FeatureScene::updateFeatures(const Document& document) {
  removeFeatureActors();
  if (!document.hasMesh()) return;
  const core::Mesh& mesh = document.mesh();
  const double up = lift(document);
  const double L = mesh.meanEdgeLength();
  const auto& features = document.features();
  for (int f = 0; f < static_cast<int>(features.size()); ++f) {
    const Feature& feature = features[static_cast<size_t>(f)];
    const double rgb[3] = {feature.color[0] / 255.0, feature.color[1] / 255.0,
                           feature.color[2] / 255.0};
    // The feature's line: its refined curve (refinement on: the curve crosses triangles), as
    // trace and the export give it, else the edge path.
    const core::TracedFeature* traced = document.featureCurve(f);
    const core::RefinedCurve* refined =
        traced && traced->refined && traced->refined->points.size() >= 2 ? &*traced->refined
                                                                         : nullptr;
    vtkSmartPointer<vtkPolyData> data;
    std::vector<float> bacAlong;
    const bool byBac = document.toolSettings().colorLinesByBac && document.fieldsReady();
    if (refined) {
      std::vector<core::Vec3> pts;
      // Points a thousandth of an edge apart draw as one: the tube filter turns such hairs
      // into twisted caps. The curve itself (trace, the export) keeps every crossing.
      const double hair = 1e-3 * L;
      for (size_t i = 0; i < refined->points.size(); ++i) {
        const core::SurfacePoint& p = refined->points[i];
        const int v = refined->meshVertex[i];
        const core::Vec3 q = v >= 0 ? lifted(mesh, v, up) : lifted(mesh, p, up);
        const bool last = i + 1 == refined->points.size();
        if (!pts.empty() && (q - pts.back()).norm() < hair) {
          if (!last) continue;
          pts.back() = q;  // the curve still ends where it ends
          if (byBac) bacAlong.back() = interpolated(mesh, document.fields().bac, p);
          continue;
        }
        pts.push_back(q);
        if (byBac) bacAlong.push_back(interpolated(mesh, document.fields().bac, p));
      }
      // A closed curve may repeat its first point; the polyline closes it once.
      const bool repeatsFirst = refined->closed && pts.front() == pts.back();
      if (repeatsFirst) {
        pts.pop_back();
        if (byBac) bacAlong.pop_back();
      }
      data = pointsPolyline(pts, refined->closed);
    } else {
      data = vtkSmartPointer<vtkPolyData>::New();
      setPolyline(data, mesh, feature.path(), up);
      if (byBac)
        for (VertexId v : feature.path()) bacAlong.push_back(document.fields().bac[v]);
    }
    // Tubes: wide GL lines are not available everywhere (Mesa's core profile draws 1 px).
    auto path = tubeActor(data, rgb, 0.28 * L);
    if (byBac) colorByBac(path, data, bacAlong);
    path->SetVisibility(feature.visible);
    renderer_->AddActor(path);
    paths_.push_back(path);

    if (auto curve = document.smoothedCurve(f); curve && feature.visible) {
      std::vector<core::Vec3> pts;
      pts.reserve(curve->points.size());
      for (size_t i = 0; i < curve->points.size(); ++i) {
        // Lift the samples like the path: along the normal of the nearest vertex of the sample.
        const int v = curve->meshVertex[i];
        const core::Vec3 n =
            v >= 0 ? mesh.vertexNormals()[static_cast<size_t>(v)]
                   : mesh.faceNormals()[static_cast<size_t>(std::max(0, curve->triangle[i]))];
        pts.push_back(curve->points[i] + 1.5 * up * n);
      }
      const double light[3] = {0.5 + rgb[0] / 2, 0.5 + rgb[1] / 2, 0.5 + rgb[2] / 2};
      auto smooth = tubeActor(pointsPolyline(pts, curve->closed), light, 0.2 * L);
      renderer_->AddActor(smooth);
      curves_.push_back(smooth);
    }

    // Seeds as spheres: user seeds yellow, automatic (livelane) seeds cyan.
    vtkNew<vtkPolyData> seedPoints;
    vtkNew<vtkPoints> points;
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("SeedColor");
    colors->SetNumberOfComponents(3);
    // On the refined curve a snapped seed sits on the feature line, off its vertex; without
    // one (a feature of one seed, --refine none) a clicked seed shows at its picked point.
    const bool seedsOnCurve = refined && refined->seedPositions.size() >= feature.seeds.size();
    auto onSurface = [&](const core::SurfacePoint& q) { return lifted(mesh, q, up); };
    for (size_t k = 0; k < feature.seeds.size(); ++k) {
      const core::Seed& s = feature.seeds[k];
      const core::Vec3 p =
          seedsOnCurve ? onSurface(refined->points[static_cast<size_t>(refined->seedPositions[k])])
          : s.point    ? onSurface(*s.point)
                       : lifted(mesh, s.vertex, up);
      points->InsertNextPoint(p.x(), p.y(), p.z());
      const double* c = s.kind == core::SeedKind::Automatic ? kAutoSeed : kUserSeed;
      colors->InsertNextTuple3(c[0] * 255, c[1] * 255, c[2] * 255);
    }
    seedPoints->SetPoints(points);
    seedPoints->GetPointData()->SetScalars(colors);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.9 * L);
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(seedPoints);
    glyphs->SetSourceConnection(sphere->GetOutputPort());
    glyphs->SetScaleModeToDataScalingOff();
    glyphs->SetColorModeToColorByScalar();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(glyphs->GetOutputPort());
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUsePointData();
    auto seedActor = vtkSmartPointer<vtkActor>::New();
    seedActor->SetMapper(mapper);
    seedActor->PickableOff();
    seedActor->SetVisibility(feature.visible);
    renderer_->AddActor(seedActor);
    seeds_.push_back(seedActor);
  }

  // The selected region: its triangles over the mesh.
  const auto& region = document.selectedRegion();
  if (region.empty()) {
    region_->VisibilityOff();
  } else {
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(mesh.vertexCount());
    for (VertexId v = 0; v < mesh.vertexCount(); ++v)
      points->SetPoint(v, mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z());
    vtkNew<vtkCellArray> polys;
    for (int t : region) {
      const core::Triangle& tri = mesh.triangle(t);
      const vtkIdType ids[3] = {tri[0], tri[1], tri[2]};
      polys->InsertNextCell(3, ids);
    }
    regionData_->Initialize();
    regionData_->SetPoints(points);
    regionData_->SetPolys(polys);
    regionData_->Modified();
    region_->VisibilityOn();
  }
}

void FeatureScene::updateLive(Document& document) {
  if (!document.hasMesh()) return;
  const core::Mesh& mesh = document.mesh();
  const Document::Hover& hover = document.lastHover();
  const double up = lift(document);
  const double L = mesh.meanEdgeLength();

  if (hover.cursor >= 0) {
    const core::Vec3 p = lifted(mesh, hover.cursor, up);
    marker_->SetPosition(p.x(), p.y(), p.z());
    marker_->SetScale(0.8 * L);
    marker_->VisibilityOn();
  } else {
    marker_->VisibilityOff();
  }

  const bool showTrajectory = document.toolSettings().showTrajectory && hover.trajectory.size() > 1;
  if (showTrajectory) setPolyline(trajectoryData_, mesh, hover.trajectory, 2 * up);
  trajectory_->SetVisibility(showTrajectory);

  setPolyline(liveData_, mesh, hover.livePath, up);
  live_->SetVisibility(hover.livePath.size() >= 2);
  if (auto active = document.activeFeature()) {
    const auto& c = document.features()[static_cast<size_t>(*active)].color;
    live_->GetProperty()->SetColor(c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  }

  // Livelane window around the active seed; scissors tree rooted there.
  std::optional<VertexId> root;
  core::WrapMethod method = document.toolSettings().method;
  if (auto active = document.activeFeature()) {
    const Feature& feature = document.features()[static_cast<size_t>(*active)];
    if (!feature.seeds.empty()) root = feature.seeds.back().vertex;
    method = feature.method;
  }
  if (root && method == core::WrapMethod::Livelane) {
    const core::Vec3& p = mesh.point(*root);
    const double r = document.windowRadius();
    window_->SetPosition(p.x(), p.y(), p.z());
    window_->SetScale(2.0 * r);  // the unit sphere source has diameter 1
    window_->VisibilityOn();
  } else {
    window_->VisibilityOff();
  }

  const bool showTree = root && method == core::WrapMethod::Scissors &&
                        document.toolSettings().showTree && document.fieldsReady();
  if (showTree && (*root != treeRoot_ || treeRevision_ != document.revision())) {
    // The editor's own tree (the same one it routes with), grown whole for display.
    const core::ShortestPathTree& tree = *document.seeding().fullTree(*root);
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(mesh.vertexCount());
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) {
      const core::Vec3 q = lifted(mesh, v, 0.5 * up);
      points->SetPoint(v, q.x(), q.y(), q.z());
    }
    vtkNew<vtkCellArray> lines;
    for (VertexId v : tree.settledVertices()) {
      const VertexId parent = tree.parent(v);
      if (parent < 0) continue;
      const vtkIdType ids[2] = {parent, v};
      lines->InsertNextCell(2, ids);
    }
    treeData_->Initialize();
    treeData_->SetPoints(points);
    treeData_->SetLines(lines);
    treeData_->Modified();
    treeRoot_ = *root;
    treeRevision_ = document.revision();
  }
  tree_->SetVisibility(showTree);
}

}  // namespace meshwire::ui
