// vtkMeshWireMeshReader: readMesh (any supported format, the OFF reader included) as a VTK
// source, so a pipeline can start from a file with MeshWire's validation and id map.
#pragma once

#include <vtkPolyDataAlgorithm.h>

#include <string>

// Output: toPolyData(LoadedMesh): merged points, triangles, "FileId" point array and "RGB"
// when the file has colours. A bad file gives vtkErrorMacro with readMesh's message (naming the
// file and element), an empty output and return 0.
class vtkMeshWireMeshReader : public vtkPolyDataAlgorithm {
 public:
  static vtkMeshWireMeshReader* New();
  vtkTypeMacro(vtkMeshWireMeshReader,
               vtkPolyDataAlgorithm) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireMeshReader(const vtkMeshWireMeshReader&) = delete;
  void operator=(const vtkMeshWireMeshReader&) = delete;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

 protected:
  vtkMeshWireMeshReader();
  ~vtkMeshWireMeshReader() override = default;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  std::string FileName;
};
