#include "core/sample/atomic_file.h"

#include <cerrno>
#include <cstring>

#include "core/mesh/errors.h"

namespace meshwire::core {

void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
  const std::string tmp = path + ".tmp";
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw IoError("cannot write " + path + ": " + std::strerror(errno));
  try {
    write(file);
  } catch (...) {
    std::fclose(file);
    std::remove(tmp.c_str());
    throw;
  }
  const bool failed = std::ferror(file) != 0;
  // fclose flushes: a full disk may only show up here.
  if (std::fclose(file) != 0 || failed) {
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + reason);
  }
}

}  // namespace meshwire::core
