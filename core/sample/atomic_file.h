// Write-then-rename helper shared by the sample writers: output goes to path + ".tmp" and
// replaces path only once it is complete, so a failed write never destroys an old file.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace meshwire::core {

// Opens path + ".tmp", calls write(file), checks every error, renames onto path. On any
// failure removes the temporary file and throws IoError naming path. Exceptions from write
// propagate after the same clean-up.
void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& write);

}  // namespace meshwire::core
