// Conversion between core meshes and vtkPolyData (the one place the two layouts meet), and
// named VTK arrays from core's per-vertex and per-edge fields.
#pragma once

#include <vtkSmartPointer.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/loaded_mesh.h"
#include "core/mesh/mesh.h"

class vtkPolyData;
class vtkFloatArray;
class vtkUnsignedCharArray;

namespace meshwire::vtk {

// Points as doubles, the mesh's (consistently oriented) triangles as polys.
vtkSmartPointer<vtkPolyData> toPolyData(const core::Mesh& mesh);
// Same, plus the point array "FileId" (vtkIdTypeArray: the file's vertex index of each point)
// and, when the file had them, "RGB" colours as the active scalars.
vtkSmartPointer<vtkPolyData> toPolyData(const core::LoadedMesh& mesh);

// The polys of `data` (triangles only; other cells must have been triangulated) and its points
// as a core mesh. Throws core::InvalidMesh naming the cell on a non-triangle, a bad index or a
// non-finite point. Point ids are kept: core vertex v is VTK point v.
core::Mesh toCoreMesh(vtkPolyData* data);
// The points of `data` as doubles, each checked by core::pointProblem; a bad one throws
// core::InvalidMesh "<context><element> <i> has <problem>" (readMesh names the file).
std::vector<core::Vec3> checkedPoints(vtkPolyData* data, const std::string& context,
                                      const std::string& element);

vtkSmartPointer<vtkFloatArray> makeFloatArray(const std::string& name,
                                              const std::vector<float>& values);
vtkSmartPointer<vtkUnsignedCharArray> makeByteArray(const std::string& name,
                                                    const std::vector<uint8_t>& values);

}  // namespace meshwire::vtk
