// VTP export of feature lines and of the mesh with its fields, exactly as ALGORITHMS.md
// section 7 lays out (paper 3.4: the extracted features), written atomically.
#pragma once

#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "core/mesh/loaded_mesh.h"

class vtkPolyData;
class vtkFieldData;

namespace meshwire::vtk {

inline constexpr int kExportSchemaVersion = 1;

// Samples of a smoothed curve (core::SmoothedCurve carries the same; see exportCurveOf).
struct ExportCurve {
  std::vector<core::Vec3> points;
  std::vector<int> meshVertex;               // mesh vertex of a sample that is one, else -1
  std::vector<uint8_t> isSeed;               // 0 none, 1 user, 2 automatic
  std::vector<int> triangle;                 // surface triangle of a projected sample (-1: none)
  std::vector<Eigen::Vector3d> barycentric;  // weights of triangle's corners 0..2
};

// One traced feature as the CLI and the GUI hold it. Vertex ids are MESH vertex ids; the
// export writes file ids (LoadedMesh::toFileId) in MeshVertexId.
struct ExportFeature {
  std::vector<core::VertexId> path;  // raw vertex path, first seed first (as traced)
  std::vector<int> seedPositions;    // indices into path of the seeds
  std::vector<uint8_t> seedKinds;    // per seedPositions entry: 1 user, 2 automatic
  bool closed = false;
  int method = 1;  // 0 scissors, 1 livewire, 2 livelane (core::WrapMethod)
  std::optional<ExportCurve> smoothed;
  std::optional<ExportCurve> refined;  // the refined curve (Kind 2), points off vertices too
};

// Everything needed to reproduce an export, written as field data param.<option>.
struct ExportParameters {
  core::FieldOptions fields;
  // Livelane window: absolute model units if set, else windowEdges * L (--window-edges).
  std::optional<double> window;
  double windowEdges = 8.0;
  std::string smooth = "none";   // --smooth: none, bspline, seed-spline
  std::string refine = "none";   // --refine: feature, none
  std::string retrace = "auto";  // --retrace: auto, on, off
};

// Feature polylines: per feature the raw path (Kind 0), the refined curve (Kind 2) when
// refined and the smoothed curve (Kind 1) when smoothed; point arrays also FaceId, Barycentric
// (3 components, a vertex on its lowest-id triangle) and ArcLength along its polyline.
// Cell arrays FeatureId, Kind, Closed, Method (vtkIntArray); point arrays MeshVertexId
// (vtkIdTypeArray: file id, -1 for samples that are not vertices), IsSeed (vtkIntArray 0/1/2),
// BAC (vtkFloatArray, barycentric on the surface for samples); field data SchemaVersion,
// MeshWireVersion, MethodNames and param.*. `fileIdOfVertex` maps mesh ids to file ids
// (empty: identity). Throws core::InvalidArgument on ids or arrays of the wrong size.
vtkSmartPointer<vtkPolyData> buildFeaturePolyData(const core::Mesh& mesh,
                                                  std::span<const int64_t> fileIdOfVertex,
                                                  const std::vector<float>& bac,
                                                  const std::vector<ExportFeature>& features,
                                                  const ExportParameters& parameters);

// buildFeaturePolyData + writePolyDataAtomically (meshwire-cli trace -o).
void writeFeatureExport(const std::string& path, const core::LoadedMesh& mesh,
                        const core::FieldSet& fields, const std::vector<ExportFeature>& features,
                        const ExportParameters& parameters);

// The mesh with point arrays AC, BAC (vtkFloatArray), FeatureMask (vtkUnsignedCharArray),
// FileId (vtkIdTypeArray) and field data SchemaVersion, MeshWireVersion and the field param.*.
vtkSmartPointer<vtkPolyData> buildMeshWithFields(const core::LoadedMesh& mesh,
                                                 const core::FieldSet& fields,
                                                 const core::FieldOptions& options);
// buildMeshWithFields + writePolyDataAtomically (--mesh-out).
void writeMeshWithFields(const std::string& path, const core::LoadedMesh& mesh,
                         const core::FieldSet& fields, const core::FieldOptions& options);

// Writes a .vtp next to `path` under a temporary name, flushes it, then renames it over
// `path`, so `path` is either the old file or the complete new one. Throws core::IoError
// naming the path (a directory at `path`, a parent that is not a directory, unwritable, VTK
// writer errors); the temporary file is removed. `beforeRename` (tests) runs on the finished
// temporary file; if it throws, the write is abandoned the same way.
void writePolyDataAtomically(const std::string& path, vtkPolyData* data,
                             const std::function<void(const std::string&)>& beforeRename = {});

// Field data shared by both exports.
void addVersionFieldData(vtkFieldData* fieldData);
void addParameterFieldData(vtkFieldData* fieldData, const core::FieldOptions& options);
void addParameterFieldData(vtkFieldData* fieldData, const ExportParameters& parameters);

}  // namespace meshwire::vtk
