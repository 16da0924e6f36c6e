// Serialises a sample's ground-truth feature polylines as JSON (the `OUT.off.json` beside a
// generated mesh, ARCHITECTURE.md CLI contract `sample`); a tiny writer keeps core Eigen-only.
#pragma once

#include <string>

#include "core/sample/sample_mesh.h"

namespace meshwire::core {

// {"schema":1,"features":[{"name":"...","closed":true|false,"points":[[x,y,z],...]},...]}
// with numbers printed as %.9g. Throws InvalidArgument on a non-finite coordinate (JSON has
// no NaN) or when the feature vectors of the sample differ in length.
std::string groundTruthJson(const SampleMesh& sample);

// Writes groundTruthJson(sample) plus a newline to path via path + ".tmp" and a rename, so a
// failed write never destroys an existing file. Throws IoError naming the path.
void writeGroundTruthJson(const std::string& path, const SampleMesh& sample);

}  // namespace meshwire::core
