// The mesh's mapper: the triangle index buffer straight from the cell array, no CPU copies kept
// after the upload (see the header for what VTK's own build costs at scan size).
#include "ui/view/mesh_mapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include <vector>

namespace meshwire::ui {

vtkStandardNewMacro(MeshMapper);

bool MeshMapper::directPath(vtkActor* actor, vtkPolyData* poly) {
  vtkProperty* property = actor->GetProperty();
  vtkCellArray* polys = poly->GetPolys();
  if (property->GetRepresentation() != VTK_SURFACE || property->GetEdgeVisibility() ||
      property->GetVertexVisibility() || polys == nullptr || polys->IsStorage64Bit() ||
      polys->GetNumberOfCells() == 0 ||
      poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG) != nullptr)
    return false;
  for (vtkCellArray* other : {poly->GetVerts(), poly->GetLines(), poly->GetStrips()})
    if (other != nullptr && other->GetNumberOfCells() > 0) return false;
  if (direct_ && uploadedCells_ == polys && uploadedTime_ == polys->GetMTime()) return true;
  // Triangles alone: offsets 0, 3, 6, ...
  const vtkTypeInt32* offsets = polys->GetOffsetsArray32()->GetPointer(0);
  const vtkIdType cells = polys->GetNumberOfCells();
  for (vtkIdType i = 0; i <= cells; ++i)
    if (offsets[i] != 3 * i) return false;
  return true;
}

void MeshMapper::BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) {
  if (!directPath(actor, poly)) {
    direct_ = false;
    Superclass::BuildIBO(renderer, actor, poly);
    return;
  }
  vtkCellArray* polys = poly->GetPolys();
  if (direct_ && uploadedCells_ == polys && uploadedTime_ == polys->GetMTime()) return;
  vtkTypeInt32Array* connectivity = polys->GetConnectivityArray32();
  const size_t count = static_cast<size_t>(connectivity->GetNumberOfValues());
  // Non-negative int32 ids are their GL_UNSIGNED_INT values bit for bit.
  vtkOpenGLIndexBufferObject* triangles = Primitives[PrimitiveTris].IBO;
  triangles->Upload(reinterpret_cast<const unsigned int*>(connectivity->GetPointer(0)), count,
                    vtkOpenGLBufferObject::ElementArrayBuffer);
  triangles->IndexCount = count;
  for (int i = PrimitiveStart; i < PrimitiveEnd; ++i)
    if (i != PrimitiveTris) Primitives[i].IBO->IndexCount = 0;
  // VTK's own key no longer describes the buffers: its next build (another representation,
  // say) must not be skipped.
  IBOBuildState.Clear();
  direct_ = true;
  uploadedCells_ = polys;
  uploadedTime_ = polys->GetMTime();
  ++directUploads_;
}

void MeshMapper::BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor) {
  Superclass::BuildBufferObjects(renderer, actor);
  // The packed floats were uploaded; VTK packs them again whenever it rebuilds a buffer.
  for (const char* attribute : {"vertexMC", "normalMC", "scalarColor", "tcoord"})
    if (vtkOpenGLVertexBufferObject* vbo = VBOs->GetVBO(attribute))
      std::vector<float>().swap(vbo->GetPackedVBO());
}

}  // namespace meshwire::ui
