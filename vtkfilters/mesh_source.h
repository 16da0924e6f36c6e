// vtkMeshWireMeshSource: a core mesh as the head of a MeshWire filter chain (paper 3.2-3.3
// as a VTK pipeline): the output shares the core's arrays and carries its field cache.
#pragma once

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <memory>

#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"

// The output's points, triangles and FileId array wrap the loaded mesh's own arrays (no copy;
// each wrapped array keeps the mesh alive), "RGB" holds the scan's colours. Its information
// carries a vtkMeshWireFieldState over `fields`, so the curvature, blur and cost filters
// downstream read and extend that one cache: fields already computed (by the GUI's worker
// thread) are not computed again, and a stage is computed only for options it lacks.
// Not wrapped for Python: it is fed from C++ (the GUI session), not from a file.
class vtkMeshWireMeshSource : public vtkPolyDataAlgorithm {
 public:
  static vtkMeshWireMeshSource* New();
  vtkTypeMacro(vtkMeshWireMeshSource,
               vtkPolyDataAlgorithm) void PrintSelf(ostream& os, vtkIndent indent) override;
  vtkMeshWireMeshSource(const vtkMeshWireMeshSource&) = delete;
  void operator=(const vtkMeshWireMeshSource&) = delete;

  // `fields` must be a cache over mesh->mesh (or null: the chain then computes its own).
  void SetMesh(std::shared_ptr<const meshwire::core::LoadedMesh> mesh,
               std::shared_ptr<meshwire::core::MeshFields> fields);
  const meshwire::core::LoadedMesh* GetMesh() const { return Mesh.get(); }
  // The options the chain below starts from (those the filters take no parameter for, such
  // as the sigma table, come from here). Re-executes the source, but its points and cells
  // stay the same objects: the geometry key, and any locator built on it, stay valid.
  void SetFieldOptions(const meshwire::core::FieldOptions& options);

 protected:
  vtkMeshWireMeshSource();
  ~vtkMeshWireMeshSource() override = default;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override;

  std::shared_ptr<const meshwire::core::LoadedMesh> Mesh;
  std::shared_ptr<meshwire::core::MeshFields> Fields;
  meshwire::core::FieldOptions Options;
  // Built once per SetMesh: the wrapped geometry and point arrays.
  vtkSmartPointer<vtkPolyData> Geometry;
};
