// vtkMeshWireMeshReader: readMesh as a source (ids and FileId kept), errors observed, not thrown.
#include "vtkfilters/mesh_reader.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "tests/vtkfilters/vtk_test_util.h"
#include "vtkfilters/curvature_filter.h"

namespace meshwire {
namespace {

TEST(MeshReaderSource, ReadsOffWithFileIdsIntoAPipeline) {
  const std::string path = test::writeFile("source.off",
                                           "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n1 1 0\n"
                                           "3 0 1 2\n3 2 3 4\n");
  vtkNew<vtkMeshWireMeshReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMeshWireCurvatureFilter> curvature;
  curvature->SetInputConnection(reader->GetOutputPort());
  curvature->Update();
  vtkPolyData* out = curvature->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  ASSERT_EQ(out->GetNumberOfPolys(), 2);
  vtkDataArray* ids = out->GetPointData()->GetArray("FileId");
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetTuple1(3), 4);  // file vertex 3 merged into 1; vertex 3 is file vertex 4
  EXPECT_NE(out->GetPointData()->GetArray("AC"), nullptr);
}

TEST(MeshReaderSource, BadFileIsAnObservedError) {
  const std::string path = test::writeFile("source_bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  vtkNew<vtkMeshWireMeshReader> reader;
  vtkNew<test::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_NE(errors->all().find(path), std::string::npos) << errors->all();
  EXPECT_NE(errors->all().find("ends after 2 of 3 vertices"), std::string::npos) << errors->all();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
}

}  // namespace
}  // namespace meshwire
