// The mesh's mapper (the view of paper Sec. 3, not an algorithm): VTK's OpenGL polydata mapper
// with the triangle index buffer uploaded straight from the cell array and no CPU copies kept.
#pragma once

#include <vtkOpenGLPolyDataMapper.h>

namespace meshwire::ui {

// A scan's first frame spends most of its CPU in the buffer build: VTK copies the 14.4M indices
// of 4.8M triangles one cell at a time into a growing std::vector (58 MB, reallocated on the
// way) and keeps the packed vertex buffer's memory after the upload. For the common case, a
// surface of triangles alone with 32-bit cell storage, the connectivity array already is the
// GL index buffer: it is uploaded as it is, and again only when the cells change (VTK's own
// path is kept for every other representation, cell kind and storage). After each build the
// packed vertex buffers' CPU copies are released (the GPU, here llvmpipe, holds its own).
class MeshMapper : public vtkOpenGLPolyDataMapper {
 public:
  static MeshMapper* New();
  vtkTypeMacro(MeshMapper, vtkOpenGLPolyDataMapper) MeshMapper(const MeshMapper&) = delete;
  void operator=(const MeshMapper&) = delete;

  // How many times the triangles were uploaded straight from the cell array (tests).
  int directIndexUploads() const { return directUploads_; }
  // How many times the bounds were computed (tests).
  int boundsComputations() const { return boundsComputations_; }

 protected:
  MeshMapper() = default;
  ~MeshMapper() override = default;
  void BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor) override;
  void BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) override;
  // The bounds of the points the cells use, as VTK's (vtkPolyData::GetCellsBounds), but kept
  // until the points or cells change: VTK recomputes them whenever a point array is added
  // (the fields' arrays, once they are ready), 0.3 s at 4.8M triangles, and reads the
  // connectivity straight for triangles alone.
  void ComputeBounds() override;

 private:
  bool directPath(vtkActor* actor, vtkPolyData* poly);

  vtkCellArray* uploadedCells_ = nullptr;
  vtkMTimeType uploadedTime_ = 0;
  bool direct_ = false;
  int directUploads_ = 0;
  vtkPolyData* boundsInput_ = nullptr;
  vtkMTimeType boundsTime_ = 0;
  double cachedBounds_[6]{};
  int boundsComputations_ = 0;
};

}  // namespace meshwire::ui
