// VTP of the region a closed feature encloses (paper 3.4: cutting along a feature line),
// e.g. a crown lifted off its scan along the margin line; written atomically.
#pragma once

#include <string>
#include <vector>

#include "core/mesh/loaded_mesh.h"
#include "core/region/feature_region.h"

namespace meshwire::vtk {

// The given triangles with their own compact point set; point array FileId keeps the
// file's vertex ids. Throws core::IoError naming the path when it cannot be written.
void writeRegion(const std::string& path, const core::LoadedMesh& mesh,
                 const std::vector<int>& triangles);

// A traced feature's region (core::featureRegion): the edge-loop triangles as above, or the
// region cut along the refined curve. A cut region's new points (where the curve crosses edges
// or passes inside triangles) have FileId -1, and its cells carry FaceId, the mesh triangle
// (MeshWire's triangle order) each lies in. Throws core::InvalidArgument on a failed region.
void writeRegion(const std::string& path, const core::LoadedMesh& mesh,
                 const core::FeatureRegion& region);

}  // namespace meshwire::vtk
