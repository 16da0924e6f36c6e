// Reads a feature VTP back (the export layout of ALGORITHMS.md section 7, or any VTP of
// polylines) for measurements and accuracy comparisons along the traced lines.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::vtk {

// One polyline cell and the export's arrays on it. Arrays the file lacks are empty (cell
// arrays: -1), so any VTP of polylines reads, MeshWire's own or another tool's.
struct FeatureLine {
  int featureId = -1;  // FeatureId, else the cell's index among the lines
  int kind = -1;       // Kind: 0 raw path, 1 smoothed, 2 refined
  int closed = -1;     // Closed
  int method = -1;     // Method
  core::Polyline points;
  std::vector<int64_t> meshVertexId;         // MeshVertexId (file ids, -1: not a vertex)
  std::vector<int> isSeed;                   // IsSeed
  std::vector<int> faceId;                   // FaceId
  std::vector<Eigen::Vector3d> barycentric;  // Barycentric
};

struct FeatureFile {
  std::vector<FeatureLine> lines;
  // The export's param.<option> field data (the CLI's spelling), keyed by option name.
  std::map<std::string, std::string> parameters;
};

// Every polyline cell in file order. A closed line (Closed 1) that does not repeat its first
// point gets it appended, arrays too, so every loop reads as raw paths write it (the closing
// segment is part of the curve). Throws core::IoError (missing, unreadable) or
// core::InvalidMesh naming the file (not a VTP, no polylines, non-finite points).
FeatureFile readFeatureFile(const std::string& path);
std::vector<FeatureLine> readFeatureLines(const std::string& path);

}  // namespace meshwire::vtk
