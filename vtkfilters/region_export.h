// VTP of the region a closed feature encloses (paper 3.4: cutting along a feature line),
// e.g. a crown lifted off its scan along the margin line; written atomically.
#pragma once

#include <string>
#include <vector>

#include "core/mesh/loaded_mesh.h"

namespace meshwire::vtk {

// The given triangles with their own compact point set; point array FileId keeps the
// file's vertex ids. Throws core::IoError naming the path when it cannot be written.
void writeRegion(const std::string& path, const core::LoadedMesh& mesh,
                 const std::vector<int>& triangles);

}  // namespace meshwire::vtk
