// readMesh as a pipeline source.
#include "vtkfilters/mesh_reader.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "vtkfilters/polydata_convert.h"
#include "vtkfilters/read_mesh.h"

// The filters are global classes (VTK's Python wrapper skips namespaced ones); their
// helpers stay in meshwire::vtk.
namespace core = meshwire::core;
using namespace meshwire::vtk;

vtkStandardNewMacro(vtkMeshWireMeshReader);

vtkMeshWireMeshReader::vtkMeshWireMeshReader() { SetNumberOfInputPorts(0); }

void vtkMeshWireMeshReader::PrintSelf(ostream& os, vtkIndent indent) {
  Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (FileName.empty() ? "(none)" : FileName) << "\n";
}

int vtkMeshWireMeshReader::RequestData(vtkInformation*, vtkInformationVector**,
                                       vtkInformationVector* outputVector) {
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (FileName.empty()) {
    vtkErrorMacro(<< "no file name set");
    return 0;
  }
  try {
    output->ShallowCopy(toPolyData(readMesh(FileName)));
    return 1;
  } catch (const std::exception& e) {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    return 0;
  }
}

