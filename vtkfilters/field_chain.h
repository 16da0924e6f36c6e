// The GUI's display pipeline as MeshWire's own filters (paper 3.2-3.3): mesh source ->
// curvature (AC) -> blur (BAC) -> costs (FeatureMask) -> the mapper, over one field cache.
#pragma once

#include <vtkNew.h>

#include <memory>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"
#include "vtkfilters/blur_filter.h"
#include "vtkfilters/cost_filter.h"
#include "vtkfilters/curvature_filter.h"
#include "vtkfilters/mesh_source.h"

class vtkPolyData;

namespace meshwire::vtk {

// The chain reads the session's cache (MeshState over it): once the session has computed the
// fields for the options given to configure(), updating the chain computes nothing again; it
// only adds the AC, BAC and FeatureMask arrays. The mesh output is ready at once (the mesh
// is shown before the fields exist); fieldOutput() only after the fields are computed.
// GUI thread only, and never while another thread updates the session's fields.
class FieldChain {
 public:
  FieldChain();
  void setMesh(std::shared_ptr<const core::LoadedMesh> mesh,
               std::shared_ptr<core::MeshFields> fields);
  // The filters' parameters from `options`, and the source's for what no filter takes (the
  // sigma table): the chain then asks the cache for exactly these options.
  void configure(const core::FieldOptions& options);
  // The mesh alone (points, triangles, FileId, RGB): updated, never null.
  vtkPolyData* meshOutput();
  // The mesh with AC, BAC and FeatureMask: updated; empty if a stage failed.
  vtkPolyData* fieldOutput();

  vtkMeshWireMeshSource* source() { return source_; }
  vtkMeshWireCostFilter* costFilter() { return cost_; }

 private:
  vtkNew<vtkMeshWireMeshSource> source_;
  vtkNew<vtkMeshWireCurvatureFilter> curvature_;
  vtkNew<vtkMeshWireBlurFilter> blur_;
  vtkNew<vtkMeshWireCostFilter> cost_;
};

}  // namespace meshwire::vtk
