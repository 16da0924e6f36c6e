// How meshwire-cli's two executables find each other: beside each other in the build tree
// (build/app/), and bin/ and lib/meshwire/ when installed (cmake/MeshWirePackage.cmake).
#pragma once

#include <string>
#include <vector>

namespace meshwire::cli {

// The places meshwire-cli-full is looked for, from the running launcher (/proc/self/exe).
std::vector<std::string> fullExecutableCandidates();
// The places meshwire-cli (the launcher) is looked for, from the running full binary.
std::vector<std::string> launcherExecutableCandidates();

// The first candidate that is an executable regular file, or "" when there is none.
std::string firstExecutable(const std::vector<std::string>& candidates);

}  // namespace meshwire::cli
