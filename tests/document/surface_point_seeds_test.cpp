// Seeds at picked surface points (ARCHITECTURE.md, picking): a GUI feature
// clicked at points inside triangles equals `meshwire-cli trace --seed-points` point for point,
// its curve passes through every user seed point, and edits, undo/redo and sessions keep them.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/mesh/errors.h"
#include "core/retrace/profile_retrace.h"
#include "tests/document/document_test_util.h"
#include "ui/session/session_file.h"

namespace meshwire {
namespace {

using core::SurfacePoint;
using core::VertexId;
using core::WrapMethod;

// A point well inside the lowest triangle around v (weights 0.6 on v, 0.25 and 0.15 on the
// other corners, in corner order): off every vertex and every edge.
SurfacePoint pointNear(const core::Mesh& mesh, VertexId v) {
  const int t = core::lowestTriangleOfVertex(mesh, v);
  const core::Triangle& corners = mesh.triangle(t);
  Eigen::Vector3d w;
  double other = 0.25;
  for (int k = 0; k < 3; ++k) {
    if (corners[static_cast<size_t>(k)] == v) {
      w[k] = 0.6;
    } else {
      w[k] = other;
      other = 0.15;
    }
  }
  return SurfacePoint::inTriangle(mesh, t, w);
}

std::vector<SurfacePoint> pointsNear(const core::Mesh& mesh, const std::vector<int>& fractions) {
  std::vector<SurfacePoint> out;
  for (int f : fractions) out.push_back(pointNear(mesh, (mesh.vertexCount() * f) / 10));
  return out;
}

// Least distance from p to the polyline of the refined curve (its points and segments).
double distanceToCurve(const core::RefinedCurve& curve, const core::Vec3& p) {
  const std::vector<core::Vec3> x = curve.positions();
  double best = (x.front() - p).norm();
  for (size_t i = 1; i < x.size(); ++i) {
    const core::Vec3 d = x[i] - x[i - 1];
    const double len2 = d.squaredNorm();
    const double s = len2 > 0 ? std::clamp((p - x[i - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (x[i - 1] + s * d - p).norm());
  }
  return best;
}

struct Case {
  std::string name;
  core::LoadedMesh mesh;
  std::vector<int> fractions;  // seeds at vertexCount * f / 10
};

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"molar", test::generatedMolar(), {2, 5, 8}});
  out.push_back({"crease-block", test::generatedCreaseBlock(), {1, 6}});
  return out;
}

// The GUI's clicks at surface points and trace --seed-points give the same feature (seeds
// with their points, routes) and the same refined curve, point for point; without snapping
// that curve passes within 1e-9 L of every user seed point.
TEST(SurfacePointSeeds, GuiFeatureEqualsCliSeedPointsTrace) {
  int compared = 0, exactSeeds = 0;
  for (Case& c : cases()) {
    const core::Mesh& mesh = c.mesh.mesh;
    const double L = mesh.meanEdgeLength();
    const std::vector<SurfacePoint> points = pointsNear(mesh, c.fractions);
    for (const SurfacePoint& p : points) ASSERT_FALSE(p.vertex(mesh, 1e-6).has_value());
    ui::Document document;
    test::openInDocument(document, c.mesh);
    for (WrapMethod method : {WrapMethod::Scissors, WrapMethod::Livewire, WrapMethod::Livelane})
      for (bool closed : {false, true})
        for (bool snap : {false, true}) {
          const std::string what = c.name + " " + core::toString(method) +
                                   (closed ? " closed" : " open") + (snap ? " snap" : "");
          const core::TracedFeature cli = test::traceAsCliAt(mesh, method, snap, closed, points);
          document.cancelFeature();
          const bool traced = test::traceInDocumentAt(document, method, snap, closed, points);
          ASSERT_EQ(traced, cli.trace.found) << what << ": " << document.lastError();
          if (!traced) continue;
          const ui::Feature& gui = document.features().back();
          EXPECT_EQ(gui.method, cli.trace.feature.method) << what;
          EXPECT_EQ(gui.segments, cli.trace.feature.segments) << what;
          ASSERT_EQ(gui.seeds.size(), cli.trace.feature.seeds.size()) << what;
          for (size_t s = 0; s < gui.seeds.size(); ++s)
            EXPECT_TRUE(gui.seeds[s] == cli.trace.feature.seeds[s])
                << what << " seed " << s << ": " << gui.seeds[s].vertex << " "
                << gui.seeds[s].point.has_value() << " / " << cli.trace.feature.seeds[s].vertex
                << " " << cli.trace.feature.seeds[s].point.has_value();
          EXPECT_EQ(gui.core(), cli.trace.feature) << what;
          const core::TracedFeature* curve =
              document.featureCurve(static_cast<int>(document.features().size()) - 1);
          ASSERT_TRUE(curve && curve->refined && cli.refined) << what;
          ASSERT_EQ(curve->refined->points.size(), cli.refined->points.size()) << what;
          for (size_t i = 0; i < cli.refined->points.size(); ++i) {
            EXPECT_EQ(curve->refined->points[i].triangle, cli.refined->points[i].triangle) << what;
            EXPECT_EQ(curve->refined->points[i].position, cli.refined->points[i].position) << what;
          }
          // Without snapping, the first and the last user seed keep their clicked point (the
          // corner is where snapping left them); with snapping (not livelane) every user seed
          // holds its snapped point on the feature instead (core::snapsSeedPoints). Either way
          // the curve runs through every stored point.
          if (!snap) {
            EXPECT_TRUE(gui.seeds.front().point.has_value()) << what;
          }
          const bool snappedPoints = core::snapsSeedPoints(snap, method, core::RefineMode::Feature);
          for (const core::Seed& seed : gui.seeds) {
            if (seed.kind != core::SeedKind::User) continue;
            if (snappedPoints) {
              EXPECT_TRUE(seed.point.has_value()) << what;
            }
            if (!seed.point) continue;
            if (snappedPoints) {
              EXPECT_FALSE(points.end() != std::find_if(points.begin(), points.end(),
                                                        [&](const SurfacePoint& p) {
                                                          return p.position == seed.point->position;
                                                        }))
                  << what << ": a snapped seed stores the click";
            }
            EXPECT_LE(distanceToCurve(*curve->refined, seed.point->position), 1e-9 * L) << what;
            ++exactSeeds;
          }
          ++compared;
        }
  }
  EXPECT_GE(compared, 20);
  EXPECT_GE(exactSeeds, 20);
}

// --refine none: the clicked points change nothing in the edge path; it is today's path of
// their nearest corners, vertex for vertex, with no refined curve.
TEST(SurfacePointSeeds, RefineNoneGivesTodaysEdgePaths) {
  for (Case& c : cases()) {
    const core::Mesh& mesh = c.mesh.mesh;
    const std::vector<SurfacePoint> points = pointsNear(mesh, c.fractions);
    std::vector<VertexId> corners;
    for (const SurfacePoint& p : points) corners.push_back(p.nearestCorner(mesh));
    ui::Document document;
    test::openInDocument(document, c.mesh);
    ui::ToolSettings tools = document.toolSettings();
    tools.refine = core::RefineMode::None;
    document.setToolSettings(tools);
    for (WrapMethod method : {WrapMethod::Livewire, WrapMethod::Livelane})
      for (bool closed : {false, true}) {
        const std::string what = c.name + " " + core::toString(method) + (closed ? " closed" : "");
        const core::TracedFeature byVertex = test::traceAsCli(mesh, method, false, closed, corners);
        const core::TracedFeature byPoint =
            test::traceAsCliAt(mesh, method, false, closed, points, core::RefineMode::None);
        document.cancelFeature();
        ASSERT_TRUE(test::traceInDocumentAt(document, method, false, closed, points)) << what;
        const ui::Feature& gui = document.features().back();
        EXPECT_EQ(gui.path(), byVertex.trace.vertexPath) << what;
        EXPECT_EQ(byPoint.trace.vertexPath, byVertex.trace.vertexPath) << what;
        EXPECT_FALSE(byPoint.refined.has_value()) << what;
        const core::TracedFeature* curve =
            document.featureCurve(static_cast<int>(document.features().size()) - 1);
        ASSERT_NE(curve, nullptr);
        EXPECT_FALSE(curve->refined.has_value()) << what;
        EXPECT_EQ(curve->trace.vertexPath, byVertex.trace.vertexPath) << what;
      }
  }
}

class SurfacePointEdits : public ::testing::Test {
 protected:
  void SetUp() override {
    molar_ = test::generatedMolar();
    test::openInDocument(document_, molar_);
    ui::ToolSettings tools = document_.toolSettings();
    tools.snap = false;  // the points stay where they were clicked
    document_.setToolSettings(tools);
    points_ = pointsNear(molar_.mesh, {2, 4, 6, 8});
    ASSERT_TRUE(test::traceInDocumentAt(document_, WrapMethod::Livewire, false, false, points_))
        << document_.lastError();
  }
  const ui::Feature& feature() const { return document_.features().back(); }
  // The curve passes within 1e-9 L of every user seed point of the feature.
  void expectCurveThroughSeeds(const std::string& what) {
    const core::TracedFeature* curve = document_.featureCurve(0);
    ASSERT_TRUE(curve && curve->refined) << what;
    const double L = molar_.mesh.meanEdgeLength();
    for (const core::Seed& seed : feature().seeds)
      if (seed.point) {
        EXPECT_LE(distanceToCurve(*curve->refined, seed.point->position), 1e-9 * L) << what;
      }
  }

  core::LoadedMesh molar_;
  ui::Document document_;
  std::vector<SurfacePoint> points_;
};

TEST_F(SurfacePointEdits, PlacedSeedsKeepTheirPointsThroughUndoAndRedo) {
  ASSERT_EQ(feature().seeds.size(), points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    ASSERT_TRUE(feature().seeds[i].point.has_value());
    EXPECT_EQ(feature().seeds[i].point->position, points_[i].position);
    EXPECT_EQ(feature().seeds[i].vertex, points_[i].nearestCorner(molar_.mesh));
  }
  expectCurveThroughSeeds("placed");
  const core::FeaturePath placed = feature().core();
  ASSERT_TRUE(document_.undo());  // the finish
  ASSERT_TRUE(document_.undo());  // the last seed
  EXPECT_EQ(feature().seeds.size(), points_.size() - 1);
  EXPECT_EQ(feature().seeds.back().point->position, points_[points_.size() - 2].position);
  ASSERT_TRUE(document_.redo());
  ASSERT_TRUE(document_.redo());
  EXPECT_EQ(feature().core(), placed);
}

TEST_F(SurfacePointEdits, MoveDragAndInsertTakeTheNewPoint) {
  const core::Mesh& mesh = molar_.mesh;
  const core::FeaturePath before = feature().core();
  // Move seed 1 to a point near another vertex: core's editor given the same point agrees.
  const SurfacePoint moved = pointNear(mesh, (mesh.vertexCount() * 3) / 10);
  const VertexId to = moved.nearestCorner(mesh);
  core::LivePath editor(mesh, document_.fields().weight);
  editor.load(before);
  ASSERT_TRUE(editor.moveSeed(1, to, moved));
  ASSERT_TRUE(document_.moveSeed(0, 1, to, moved)) << document_.lastError();
  // The moved segments get the second pass (auto), the others were re-traced at the finish.
  ASSERT_TRUE(before.finished);
  EXPECT_EQ(feature().core(), core::retraceFeature(mesh, editor.feature(), {}, before.segments));
  EXPECT_EQ(feature().seeds[1].point->position, moved.position);
  expectCurveThroughSeeds("moved");
  const core::FeaturePath afterMove = feature().core();
  ASSERT_TRUE(document_.undo());
  EXPECT_EQ(feature().core(), before);
  ASSERT_TRUE(document_.redo());
  EXPECT_EQ(feature().core(), afterMove);

  // A drag ends on a point: the released seed carries it, one undo step restores the move.
  const SurfacePoint dropped = pointNear(mesh, (mesh.vertexCount() * 7) / 10);
  ASSERT_TRUE(document_.beginSeedDrag(0, 2));
  ASSERT_TRUE(document_.dragSeedTo(dropped.nearestCorner(mesh), dropped));
  document_.endSeedDrag();
  EXPECT_EQ(feature().seeds[2].point->position, dropped.position);
  expectCurveThroughSeeds("dragged");
  ASSERT_TRUE(document_.undo());
  EXPECT_EQ(feature().core(), afterMove);
  ASSERT_TRUE(document_.redo());

  // Insert at an interior vertex of segment 0, at a point of one of its triangles.
  const std::vector<VertexId>& segment = feature().segments[0];
  ASSERT_GE(segment.size(), 3u);
  const VertexId onPath = segment[segment.size() / 2];
  const SurfacePoint inserted = pointNear(mesh, onPath);
  const auto at = document_.insertSeed(0, onPath, inserted);
  ASSERT_TRUE(at.has_value()) << document_.lastError();
  EXPECT_EQ(feature().seeds[static_cast<size_t>(*at)].point->position, inserted.position);
  expectCurveThroughSeeds("inserted");

  // A point that is not on a triangle of the vertex is refused, and nothing changes.
  const core::FeaturePath kept = feature().core();
  EXPECT_FALSE(document_.moveSeed(0, 0, onPath, points_[3]));
  EXPECT_EQ(feature().core(), kept);
}

// The VTP export (ALGORITHMS.md section 7): on the refined polyline (Kind 2) each user seed is
// a point with IsSeed 1 whose FaceId and Barycentric are the seed point's own.
TEST_F(SurfacePointEdits, ExportCarriesTheSeedPointsOnTheRefinedPolyline) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "meshwire_surface_point_seeds.vtp").string();
  document_.exportVtp(path);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* read = reader->GetOutput();
  std::filesystem::remove(path);
  auto* kind = vtkIntArray::SafeDownCast(read->GetCellData()->GetArray("Kind"));
  auto* isSeed = vtkIntArray::SafeDownCast(read->GetPointData()->GetArray("IsSeed"));
  auto* faceId = vtkIdTypeArray::SafeDownCast(read->GetPointData()->GetArray("FaceId"));
  auto* bary = vtkDoubleArray::SafeDownCast(read->GetPointData()->GetArray("Barycentric"));
  ASSERT_TRUE(kind && isSeed && faceId && bary);
  std::vector<vtkIdType> seedPoints;
  for (vtkIdType c = 0; c < read->GetNumberOfCells(); ++c) {
    if (kind->GetValue(c) != 2) continue;
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    read->GetCellPoints(c, n, pts);
    for (vtkIdType i = 0; i < n; ++i)
      if (isSeed->GetValue(pts[i]) == 1) seedPoints.push_back(pts[i]);
  }
  ASSERT_EQ(seedPoints.size(), feature().seeds.size());
  for (size_t s = 0; s < seedPoints.size(); ++s) {
    const core::SurfacePoint& p = *feature().seeds[s].point;
    EXPECT_EQ(faceId->GetValue(seedPoints[s]), p.triangle) << "seed " << s;
    double b[3];
    bary->GetTuple(seedPoints[s], b);
    EXPECT_LE((Eigen::Vector3d(b[0], b[1], b[2]) - p.barycentric).norm(), 1e-12) << "seed " << s;
    double x[3];
    read->GetPoint(seedPoints[s], x);
    EXPECT_LE((core::Vec3(x[0], x[1], x[2]) - p.position).norm(),
              1e-9 * molar_.mesh.meanEdgeLength())
        << "seed " << s;
  }
}

TEST_F(SurfacePointEdits, SessionRoundTripKeepsTheSeedPoints) {
  const nlohmann::json json = ui::sessionToJson(document_);
  ui::Session session = ui::sessionFromJson(nlohmann::json::parse(json.dump()));
  ui::resolveSession(session, molar_);
  ASSERT_EQ(session.features.size(), 1u);
  const ui::Feature& loaded = session.features[0];
  ASSERT_EQ(loaded.seeds.size(), feature().seeds.size());
  EXPECT_EQ(loaded.segments, feature().segments);
  for (size_t i = 0; i < loaded.seeds.size(); ++i) {
    const core::Seed& a = loaded.seeds[i];
    const core::Seed& b = feature().seeds[i];
    EXPECT_EQ(a.vertex, b.vertex);
    ASSERT_TRUE(a.point && b.point);
    EXPECT_EQ(a.point->triangle, b.point->triangle);
    EXPECT_LE((a.point->barycentric - b.point->barycentric).norm(), 1e-15);
    EXPECT_LE((a.point->position - b.point->position).norm(), 1e-12 * molar_.mesh.meanEdgeLength());
  }
  // Reopened, its curve still passes through the points.
  ui::Document reopened;
  test::openInDocument(reopened, molar_);
  ui::applySession(reopened, session);
  const core::TracedFeature* curve = reopened.featureCurve(0);
  ASSERT_TRUE(curve && curve->refined);
  for (const core::Seed& seed : loaded.seeds)
    EXPECT_LE(distanceToCurve(*curve->refined, seed.point->position),
              1e-9 * molar_.mesh.meanEdgeLength());

  // A seed point on a triangle away from its vertex is bad input, named.
  nlohmann::json bad = json;
  bad["features"][0]["seeds"][0]["point"]["triangle"] = points_[3].triangle;
  ui::Session broken = ui::sessionFromJson(bad);
  try {
    ui::resolveSession(broken, molar_);
    ADD_FAILURE() << "a misplaced seed point was accepted";
  } catch (const core::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("seed 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace meshwire
