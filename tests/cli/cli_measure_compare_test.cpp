// meshwire-cli measure and compare end to end, on inputs with answers worked out by hand: a
// straight trace on a flat strip, a polyline over a roof ridge, parallel CSV lines.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/cli_runner.h"

namespace meshwire::test {
namespace {

using nlohmann::json;

json ok(const CliRun& run) {
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << run.out;
  return json::parse(run.out);
}

void fails(const CliRun& run, int code, const std::string& message) {
  EXPECT_EQ(run.code, code) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  for (std::string line; std::getline(stream, line);) out.push_back(line);
  return out;
}

// A flat strip 3 x 1 (unit squares): the trace 0 -> 3 runs straight along y = 0.
const char* kStrip =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n0 1 0\n1 1 0\n2 1 0\n3 1 0\n"
    "3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n";
// A roof: ridge x in [0, 1] at y = 0, z = 1 (AC 1: its faces meet at 90 degrees), eaves at
// y = -1 and y = 1, z = 0 (AC 0: flat fans).
const char* kRoof =
    "OFF\n6 4 0\n0 -1 0\n1 -1 0\n0 0 1\n1 0 1\n0 1 0\n1 1 0\n3 0 1 3\n3 0 3 2\n3 2 3 5\n3 2 5 4\n";
// A polyline from another tool (no MeshWire arrays): eave, mid-slope, ridge, other eave.
const char* kRoofLine = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
<PolyData><Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="1" NumberOfStrips="0" NumberOfPolys="0">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
0.25 -1 0  0.25 -0.5 0.5  0.25 0 1  0.25 1 0
</DataArray></Points>
<Lines><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">4</DataArray></Lines>
</Piece></PolyData></VTKFile>
)";

// An export as ALGORITHMS.md section 7 lays it out, for feature 0 on the roof: the raw path
// 0 -> 3 (Kind 0), a refined curve (Kind 2) from the centroid of triangle 0 (FaceId with
// barycentric 1/3 each, whatever the corner order) to vertex 3, and a smoothed line (Kind 1)
// elsewhere, which measure must not take and compare must.
const char* kRoofExport = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
<PolyData><Piece NumberOfPoints="6" NumberOfVerts="0" NumberOfLines="3" NumberOfStrips="0" NumberOfPolys="0">
<PointData>
<DataArray type="Int64" Name="MeshVertexId" format="ascii">0 3 -1 3 -1 -1</DataArray>
<DataArray type="Int32" Name="IsSeed" format="ascii">1 1 0 1 0 0</DataArray>
<DataArray type="Int32" Name="FaceId" format="ascii">-1 -1 0 -1 -1 -1</DataArray>
<DataArray type="Float64" Name="Barycentric" NumberOfComponents="3" format="ascii">
0 0 0  0 0 0  0.33333333333333333 0.33333333333333333 0.33333333333333333  0 0 0  0 0 0  0 0 0
</DataArray>
</PointData>
<CellData>
<DataArray type="Int32" Name="FeatureId" format="ascii">0 0 0</DataArray>
<DataArray type="Int32" Name="Kind" format="ascii">0 2 1</DataArray>
<DataArray type="Int32" Name="Closed" format="ascii">0 0 0</DataArray>
<DataArray type="Int32" Name="Method" format="ascii">1 1 1</DataArray>
</CellData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 -1 0  1 0 1  0.66666666666666667 -0.66666666666666667 0.33333333333333333  1 0 1  5 5 5  6 5 5
</DataArray></Points>
<Lines><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 4 5</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">2 4 6</DataArray></Lines>
</Piece></PolyData></VTKFile>
)";

class CliMeasureCompare : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = cliScratch("measure");
    strip_ = writeBytes(dir_ + "/strip.off", kStrip);
    roof_ = writeBytes(dir_ + "/roof.off", kRoof);
    roofLine_ = writeBytes(dir_ + "/roof_line.vtp", kRoofLine);
    stripTrace_ = dir_ + "/strip.vtp";
    // The edge path only (--refine none): the hand-worked figures below are of the raw path.
    ok(runCli({"trace", strip_, "--seeds", "0,3", "--refine", "none", "-o", stripTrace_}));
  }
  static std::string dir_, strip_, roof_, roofLine_, stripTrace_;
};
std::string CliMeasureCompare::dir_, CliMeasureCompare::strip_, CliMeasureCompare::roof_,
    CliMeasureCompare::roofLine_, CliMeasureCompare::stripTrace_;

TEST_F(CliMeasureCompare, MeasureAStraightTrace) {
  const std::string csv = dir_ + "/strip.csv";
  const json j = ok(runCli({"measure", strip_, stripTrace_, "--csv", csv}));
  ASSERT_EQ(j.at("features").size(), 1u);
  const json& f = j.at("features")[0];
  EXPECT_EQ(f.at("curve"), "raw");
  EXPECT_EQ(f.at("kind"), 0);
  EXPECT_EQ(f.at("seeds"), 2);
  EXPECT_EQ(f.at("user_seeds"), 2);
  EXPECT_EQ(f.at("closed"), false);
  EXPECT_NEAR(f.at("length").get<double>(), 3.0, 1e-12);
  EXPECT_EQ(f.at("per_point").at("mesh_vertex"), json::parse("[0, 1, 2, 3]"));
  EXPECT_EQ(f.at("per_point").at("arc_length"), json::parse("[0.0, 1.0, 2.0, 3.0]"));
  EXPECT_EQ(f.at("per_point").at("turning_deg"), json::parse("[0.0, 0.0, 0.0, 0.0]"));
  // A flat mesh has AC 0 everywhere (normalising an all-zero field keeps it zero).
  EXPECT_EQ(f.at("ac").at("max"), 0.0);
  EXPECT_EQ(f.at("bac").at("max"), 0.0);
  const auto rows = lines(readBytes(csv));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0],
            "feature_id,kind,point,mesh_vertex_id,arc_length [model units],x [model units],"
            "y [model units],z [model units],ac [normalised 0-1],bac [normalised 0-1],"
            "turning_angle [deg]");
  EXPECT_EQ(rows[3], "0,raw,2,2,2,2,0,0,0,0,0");
}

// Points off the vertices are put on the surface by closest point; AC is the barycentric blend,
// so mid-slope (z = 0.5) reads 0.5 and the ridge 1. The slopes meet at 90 degrees.
TEST_F(CliMeasureCompare, MeasureAForeignPolylineOverARidge) {
  const json j = ok(runCli({"measure", roof_, roofLine_}));
  ASSERT_EQ(j.at("features").size(), 1u);
  const json& f = j.at("features")[0];
  EXPECT_EQ(f.at("curve"), "polyline");
  EXPECT_EQ(f.at("surface"), "closest-point");
  EXPECT_EQ(f.at("seeds"), 0);
  const json& p = f.at("per_point");
  const double r2 = std::sqrt(2.0);
  EXPECT_NEAR(p.at("arc_length")[1].get<double>(), r2 / 2, 1e-12);
  EXPECT_NEAR(p.at("arc_length")[3].get<double>(), 2 * r2, 1e-12);
  EXPECT_NEAR(f.at("length").get<double>(), 2 * r2, 1e-12);
  const std::vector<double> ac = p.at("ac");
  EXPECT_NEAR(ac[0], 0.0, 1e-12);
  EXPECT_NEAR(ac[1], 0.5, 1e-12);
  EXPECT_NEAR(ac[2], 1.0, 1e-12);
  EXPECT_NEAR(ac[3], 0.0, 1e-12);
  EXPECT_NEAR(p.at("turning_deg")[1].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(p.at("turning_deg")[2].get<double>(), 90.0, 1e-9);
  EXPECT_NEAR(f.at("total_turning_deg").get<double>(), 90.0, 1e-9);
}

TEST_F(CliMeasureCompare, MeasureTakesTheRefinedCurveAndItsSurfacePoints) {
  const std::string file = writeBytes(dir_ + "/roof_export.vtp", kRoofExport);
  const json j = ok(runCli({"measure", roof_, file}));
  ASSERT_EQ(j.at("features").size(), 1u);
  const json& f = j.at("features")[0];
  EXPECT_EQ(f.at("curve"), "refined");
  EXPECT_EQ(f.at("kind"), 2);
  EXPECT_EQ(f.at("surface"), "face-barycentric");
  EXPECT_EQ(f.at("seeds"), 2);  // from the raw path
  EXPECT_EQ(f.at("method"), "livewire");
  // Centroid (2/3, -2/3, 1/3) to (1, 0, 1): sqrt(1/9 + 4/9 + 4/9) = 1.
  EXPECT_NEAR(f.at("length").get<double>(), 1.0, 1e-12);
  // AC 0, 0, 1 at triangle 0's corners: 1/3 at its centroid; the ridge vertex reads 1.
  EXPECT_NEAR(f.at("per_point").at("ac")[0].get<double>(), 1.0 / 3, 1e-9);
  EXPECT_NEAR(f.at("per_point").at("ac")[1].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(f.at("per_point").at("mesh_vertex"), json::parse("[-1, 3]"));
  // compare takes the last stage applied: the smoothed line.
  const std::string csv = writeBytes(dir_ + "/far.csv", "x,y,z\n5,5,5\n6,5,5\n");
  const json c = ok(runCli({"compare", file, csv}));
  EXPECT_EQ(c.at("curve").at("lines"), "smoothed");
  EXPECT_EQ(c.at("hausdorff"), 0.0);
}

// measure reads AC and BAC with the options the export records, unless told otherwise.
TEST_F(CliMeasureCompare, MeasureUsesTheExportsFieldOptions) {
  const std::string block = dir_ + "/block.off", traced = dir_ + "/block_circle.vtp";
  ok(runCli({"sample", "crease-block", "-o", block, "--resolution", "8"}));
  ok(runCli({"trace", block, "--seeds", "0,40", "--curvature", "circle", "-o", traced}));
  const json fromExport = ok(runCli({"measure", block, traced}));
  EXPECT_EQ(fromExport.at("fields").at("from"), "export");
  EXPECT_EQ(fromExport.at("fields").at("curvature"), "circle");
  const json circle = ok(runCli({"measure", block, traced, "--curvature", "circle"}));
  EXPECT_EQ(circle.at("features")[0].at("per_point").at("bac"),
            fromExport.at("features")[0].at("per_point").at("bac"));
  const json normal = ok(runCli({"measure", block, traced, "--curvature", "normal"}));
  EXPECT_EQ(normal.at("fields").at("curvature"), "normal");
  EXPECT_EQ(normal.at("fields").at("from"), "export and command line");
  EXPECT_NE(normal.at("features")[0].at("per_point").at("bac"),
            fromExport.at("features")[0].at("per_point").at("bac"));
}

// A loop written without its first point repeated (Closed 1) is measured closed: the unit
// square on the strip is 4 long and turns a quarter at each of its 4 corners.
TEST_F(CliMeasureCompare, MeasureClosesALoop) {
  const std::string file = writeBytes(dir_ + "/square.vtp", R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
<PolyData><Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="1" NumberOfStrips="0" NumberOfPolys="0">
<CellData><DataArray type="Int32" Name="Closed" format="ascii">1</DataArray></CellData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 0  1 0 0  1 1 0  0 1 0
</DataArray></Points>
<Lines><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">4</DataArray></Lines>
</Piece></PolyData></VTKFile>
)");
  const json f = ok(runCli({"measure", strip_, file})).at("features")[0];
  EXPECT_EQ(f.at("closed"), true);
  EXPECT_EQ(f.at("points"), 5);
  EXPECT_NEAR(f.at("length").get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(f.at("total_turning_deg").get<double>(), 360.0, 1e-9);
  EXPECT_NEAR(f.at("per_point").at("turning_deg")[0].get<double>(), 90.0, 1e-9);
  // compare reads the same loop: its closing edge x = 0 holds the point (0, 0.5, 0).
  const std::string mid = writeBytes(dir_ + "/mid.csv", "x,y,z\n0,0.5,0\n");
  EXPECT_EQ(ok(runCli({"compare", mid, file})).at("curve_to_reference").at("max"), 0.0);
}

TEST_F(CliMeasureCompare, MeasureRejectsAnotherMeshAndBadFiles) {
  // The strip's trace names vertices 0..3, which the roof has elsewhere.
  fails(runCli({"measure", roof_, stripTrace_}), 3, "not where this mesh has it");
  fails(runCli({"measure", strip_, dir_ + "/missing.vtp"}), 3, "missing.vtp");
  fails(runCli({"measure", strip_, strip_}), 3, "strip.off");
  fails(runCli({"measure", strip_}), 2, "FEATURES");
  fails(runCli({"measure", strip_, stripTrace_, "--csv", dir_ + "/no/such/dir.csv"}), 5, "dir.csv");
}

TEST_F(CliMeasureCompare, CompareParallelCsvLines) {
  const std::string a = writeBytes(dir_ + "/a.csv", "x,y,z\n0,0,0\n1,0,0\n2,0,0\n3,0,0\n4,0,0\n");
  const std::string b = writeBytes(dir_ + "/b.csv", "X [mm],Y [mm],Z [mm]\n0,0.1,0\n4,0.1,0\n");
  const std::string csv = dir_ + "/ab.csv";
  const json j = ok(runCli({"compare", a, b, "--tolerance", "0.1", "--csv", csv}));
  for (const char* way : {"curve_to_reference", "reference_to_curve"}) {
    EXPECT_NEAR(j.at(way).at("mean").get<double>(), 0.1, 1e-15) << way;
    EXPECT_NEAR(j.at(way).at("rms").get<double>(), 0.1, 1e-15) << way;
    EXPECT_NEAR(j.at(way).at("max").get<double>(), 0.1, 1e-15) << way;
    EXPECT_EQ(j.at(way).at("within_tolerance"), 1.0) << way;
  }
  EXPECT_NEAR(j.at("hausdorff").get<double>(), 0.1, 1e-15);
  EXPECT_EQ(j.at("curve").at("points"), 5);
  EXPECT_EQ(j.at("reference").at("points"), 2);
  const auto rows = lines(readBytes(csv));
  ASSERT_EQ(rows.size(), 8u);  // header, 5 curve points, 2 reference points
  EXPECT_EQ(rows[0],
            "set,polyline,point,x [model units],y [model units],z [model units],"
            "distance [model units],within_tolerance [0/1]");
  EXPECT_EQ(rows[3].substr(0, 14), "curve,0,2,2,0,");
  EXPECT_EQ(rows[7].substr(0, 14), "reference,0,1,");
  const json tight = ok(runCli({"compare", a, b, "--tolerance", "0.05"}));
  EXPECT_EQ(tight.at("curve_to_reference").at("within_tolerance"), 0.0);
}

// A trace against itself and against its own measure CSV (positions read back by name).
TEST_F(CliMeasureCompare, CompareATraceWithItself) {
  const json self = ok(runCli({"compare", stripTrace_, stripTrace_, "--tolerance", "0"}));
  EXPECT_EQ(self.at("hausdorff"), 0.0);
  EXPECT_EQ(self.at("curve").at("lines"), "raw");
  EXPECT_EQ(self.at("curve_to_reference").at("within_tolerance"), 1.0);
  const std::string csv = dir_ + "/self.csv";
  ok(runCli({"measure", strip_, stripTrace_, "--csv", csv}));
  const json back = ok(runCli({"compare", stripTrace_, csv}));
  EXPECT_EQ(back.at("hausdorff"), 0.0);
  EXPECT_EQ(back.at("reference").at("points"), 4);
}

TEST_F(CliMeasureCompare, CompareExitCodes) {
  const std::string a = writeBytes(dir_ + "/c.csv", "x,y,z\n0,0,0\n1,0,0\n");
  fails(runCli({"compare", a}), 2, "REFERENCE");
  fails(runCli({"compare", a, a, "--tolerance", "-1"}), 2, "--tolerance");
  fails(runCli({"compare", a, dir_ + "/missing.csv"}), 3, "missing.csv");
  fails(runCli({"compare", a, writeBytes(dir_ + "/bad.csv", "x,y,z\n1,2\n")}), 3, "bad.csv:2");
  fails(runCli({"compare", a, strip_}), 3, "unknown curve format");
  const std::string meshVtp = dir_ + "/mesh.vtp";
  ok(runCli({"fields", strip_, "--mesh-out", meshVtp}));
  fails(runCli({"compare", a, meshVtp}), 3, "no polylines");
  fails(runCli({"compare", a, a, "--csv", dir_ + "/no/such/dir.csv"}), 5, "dir.csv");
}

}  // namespace
}  // namespace meshwire::test
