// `trace --closed --region-out` on a jittered plane: refined, the region is cut
// along the refined closed curve (area and boundary analytic); `--refine none` keeps the edge loop.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/cli/cli_runner.h"

namespace meshwire::test {
namespace {

using nlohmann::json;
using Point = Eigen::Vector2d;

constexpr int kN = 12;  // quads a side of the unit square

int vertexId(int i, int j) { return j * (kN + 1) + i; }

// Interior vertices jittered by up to a quarter of the spacing (a fixed formula, no RNG), so
// the straight pieces of the curve cross triangles rather than run along edges.
std::vector<Point> gridPoints() {
  std::vector<Point> points;
  const double h = 1.0 / kN;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      Point p(i * h, j * h);
      if (i > 0 && i < kN && j > 0 && j < kN)
        p += 0.25 * h *
             Point(std::sin(12.9898 * i + 78.233 * j), std::cos(39.3468 * i + 11.135 * j));
      points.push_back(p);
    }
  return points;
}

std::string gridOff(const std::vector<Point>& points) {
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << points.size() << ' ' << 2 * kN * kN << " 0\n";
  for (const Point& p : points) off << p.x() << ' ' << p.y() << " 0\n";
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const int a = vertexId(i, j), b = vertexId(i + 1, j), c = vertexId(i + 1, j + 1),
                d = vertexId(i, j + 1);
      if ((i + j) % 2 == 0)
        off << "3 " << a << ' ' << b << ' ' << c << "\n3 " << a << ' ' << c << ' ' << d << '\n';
      else
        off << "3 " << a << ' ' << b << ' ' << d << "\n3 " << b << ' ' << c << ' ' << d << '\n';
    }
  return off.str();
}

double shoelace(const std::vector<Point>& polygon) {
  double twice = 0.0;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Point& a = polygon[k];
    const Point& b = polygon[(k + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2.0;
}

vtkSmartPointer<vtkPolyData> readVtp(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

double regionArea(vtkPolyData* region) {
  double area = 0.0;
  for (vtkIdType c = 0; c < region->GetNumberOfCells(); ++c) {
    vtkIdType n;
    const vtkIdType* ids;
    region->GetCellPoints(c, n, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k) region->GetPoint(ids[k], p[k]);
    area += 0.5 * std::abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                           (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  }
  return area;
}

// The region's boundary vertices: endpoints of edges used by exactly one region triangle.
std::vector<Point> boundaryVertices(vtkPolyData* region) {
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (vtkIdType c = 0; c < region->GetNumberOfCells(); ++c) {
    vtkIdType n;
    const vtkIdType* ids;
    region->GetCellPoints(c, n, ids);
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(ids[k], ids[(k + 1) % 3])];
  }
  std::set<vtkIdType> onBoundary;
  for (const auto& [edge, count] : uses)
    if (count == 1) onBoundary.insert(edge.first), onBoundary.insert(edge.second);
  std::vector<Point> out;
  for (vtkIdType v : onBoundary) {
    double p[3];
    region->GetPoint(v, p);
    out.emplace_back(p[0], p[1]);
  }
  return out;
}

double distanceToClosedPolyline(const Point& q, const std::vector<Point>& curve) {
  double best = INFINITY;
  for (size_t k = 0; k < curve.size(); ++k) {
    const Point& a = curve[k];
    const Point& b = curve[(k + 1) % curve.size()];
    const double t =
        std::clamp((q - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - q).norm());
  }
  return best;
}

class CliRegionCut : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = cliScratch("region_cut");
    points_ = gridPoints();
    mesh_ = writeBytes(dir_ + "/plane.off", gridOff(points_));
    // A pentagon of interior vertices around the centre vertex (6, 6).
    for (auto [i, j] : {std::pair{3, 3}, {9, 3}, {10, 8}, {6, 10}, {2, 8}}) {
      if (!seeds_.empty()) seeds_ += ',';  // (a ternary "" / "," here trips GCC 12's -Wrestrict)
      seeds_ += std::to_string(vertexId(i, j));
      pentagon_.push_back(points_[vertexId(i, j)]);
    }
  }
  std::vector<std::string> trace(const std::string& out, const std::string& refine) const {
    return {"trace",
            mesh_,
            "--seeds",
            seeds_,
            "--closed",
            "--cost",
            "length",
            "--refine",
            refine,
            "--region-out",
            out,
            "--inside",
            std::to_string(vertexId(6, 6))};
  }
  std::string dir_, mesh_, seeds_;
  std::vector<Point> points_, pentagon_;
};

// Length cost on a plane: the refined curve is the pentagon of the seeds, straight pieces that
// cross triangles. The region cut along it has the curve's area, its boundary on the curve.
TEST_F(CliRegionCut, RefinedRegionIsBoundedByTheRefinedCurve) {
  const std::string out = dir_ + "/refined.vtp";
  const CliRun run = runCli(trace(out, "feature"));
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err.find("edge-loop"), std::string::npos) << run.err;  // no fallback
  const json j = json::parse(run.out);
  std::vector<Point> curve;
  for (const json& p : j.at("refined_points"))
    curve.emplace_back(p.at("position")[0].get<double>(), p.at("position")[1].get<double>());
  ASSERT_GE(curve.size(), 10u);
  if ((curve.front() - curve.back()).norm() == 0.0) curve.pop_back();

  const auto region = readVtp(out);
  EXPECT_EQ(region->GetNumberOfCells(), j.at("region_triangles").get<vtkIdType>());
  const double curveArea = shoelace(curve);
  EXPECT_NEAR(regionArea(region), curveArea, 1e-9 * curveArea);
  // The refined curve is near the seed pentagon (straight pieces on a plane): measured 0.55%
  // less area, the refined curve still passing through a few vertices up to 0.14 L off the
  // straight line; the edge loop is off by more (the next test).
  EXPECT_NEAR(curveArea, shoelace(pentagon_), 0.01 * shoelace(pentagon_));
  const std::vector<Point> boundary = boundaryVertices(region);
  ASSERT_GE(boundary.size(), curve.size());
  for (const Point& q : boundary)
    EXPECT_LT(distanceToClosedPolyline(q, curve), 1e-9) << q.transpose();

  // New points (where the curve crosses edges) carry FileId -1, the rest the file's ids; every
  // cell carries the mesh triangle it lies in.
  auto* fileIds = vtkIdTypeArray::SafeDownCast(region->GetPointData()->GetArray("FileId"));
  auto* faceIds = vtkIdTypeArray::SafeDownCast(region->GetCellData()->GetArray("FaceId"));
  ASSERT_TRUE(fileIds && faceIds);
  int added = 0;
  for (vtkIdType v = 0; v < region->GetNumberOfPoints(); ++v) {
    const vtkIdType id = fileIds->GetValue(v);
    if (id < 0) {
      ++added;
      continue;
    }
    ASSERT_LT(id, static_cast<vtkIdType>(points_.size()));
    double p[3];
    region->GetPoint(v, p);
    EXPECT_NEAR((Point(p[0], p[1]) - points_[id]).norm(), 0.0, 1e-12);
  }
  EXPECT_GT(added, 10);
  for (vtkIdType c = 0; c < region->GetNumberOfCells(); ++c) {
    EXPECT_GE(faceIds->GetValue(c), 0);
    EXPECT_LT(faceIds->GetValue(c), 2 * kN * kN);
  }
}

// --refine none: the edge loop's triangles, every vertex a file vertex, boundary on mesh edges;
// its area is off the pentagon's (the corners the loop cuts), which the refined cut is not.
TEST_F(CliRegionCut, RefineNoneKeepsTheEdgeLoopRegion) {
  const std::string out = dir_ + "/none.vtp";
  const CliRun run = runCli(trace(out, "none"));
  ASSERT_EQ(run.code, 0) << run.err;
  const auto region = readVtp(out);
  EXPECT_EQ(region->GetNumberOfCells(),
            json::parse(run.out).at("region_triangles").get<vtkIdType>());
  EXPECT_EQ(region->GetCellData()->GetArray("FaceId"), nullptr);
  auto* fileIds = vtkIdTypeArray::SafeDownCast(region->GetPointData()->GetArray("FileId"));
  ASSERT_TRUE(fileIds);
  for (vtkIdType v = 0; v < region->GetNumberOfPoints(); ++v) EXPECT_GE(fileIds->GetValue(v), 0);
  EXPECT_GT(std::abs(regionArea(region) - shoelace(pentagon_)), 0.01 * shoelace(pentagon_))
      << regionArea(region) << " against " << shoelace(pentagon_);
}

}  // namespace
}  // namespace meshwire::test
