// The mesh's mapper: the triangle index buffer straight from the cell array, no CPU copies kept
// after the upload (see the header for what VTK's own build costs at scan size).
#include "ui/view/mesh_mapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include <algorithm>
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

void MeshMapper::ComputeBounds() {
  vtkPolyData* input = GetInput();
  if (input == nullptr || input->GetPoints() == nullptr) {
    vtkMath::UninitializeBounds(Bounds);
    return;
  }
  vtkMTimeType time = input->GetPoints()->GetMTime();
  for (vtkCellArray* cells :
       {input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips()})
    if (cells != nullptr) time = std::max(time, cells->GetMTime());
  if (input != boundsInput_ || time != boundsTime_) {
    ++boundsComputations_;
    auto* points = vtkDoubleArray::FastDownCast(input->GetPoints()->GetData());
    vtkCellArray* polys = input->GetPolys();
    bool others = false;
    for (vtkCellArray* cells : {input->GetVerts(), input->GetLines(), input->GetStrips()})
      others = others || (cells != nullptr && cells->GetNumberOfCells() > 0);
    if (points != nullptr && polys != nullptr && !polys->IsStorage64Bit() && !others &&
        polys->GetNumberOfCells() > 0) {
      // Every id of the connectivity, once per corner: the same bounds, no per-cell traversal.
      const double* p = points->GetPointer(0);
      vtkTypeInt32Array* connectivity = polys->GetConnectivityArray32();
      const vtkTypeInt32* ids = connectivity->GetPointer(0);
      const vtkIdType count = connectivity->GetNumberOfValues();
      double b[6] = {VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX,
                     VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN};
      for (vtkIdType k = 0; k < count; ++k) {
        const double* q = p + 3 * static_cast<vtkIdType>(ids[k]);
        for (int i = 0; i < 3; ++i) {
          b[2 * i] = std::min(b[2 * i], q[i]);
          b[2 * i + 1] = std::max(b[2 * i + 1], q[i]);
        }
      }
      std::copy(b, b + 6, cachedBounds_);
    } else {
      input->GetCellsBounds(cachedBounds_);
    }
    boundsInput_ = input;
    boundsTime_ = time;
  }
  std::copy(cachedBounds_, cachedBounds_ + 6, Bounds);
}

void MeshMapper::BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor) {
  Superclass::BuildBufferObjects(renderer, actor);
  // The packed floats were uploaded; VTK packs them again whenever it rebuilds a buffer.
  for (const char* attribute : {"vertexMC", "normalMC", "scalarColor", "tcoord"})
    if (vtkOpenGLVertexBufferObject* vbo = VBOs->GetVBO(attribute))
      std::vector<float>().swap(vbo->GetPackedVBO());
}

}  // namespace meshwire::ui
