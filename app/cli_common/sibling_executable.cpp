// Candidates relative to /proc/self/exe (symlinks resolved, so a linked meshwire-cli still
// finds its own install); the installed directories come from CMake (app/CMakeLists.txt).
#include "app/cli_common/sibling_executable.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace meshwire::cli {
namespace {

std::filesystem::path selfDirectory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

std::vector<std::string> candidates(const std::string& name, const char* installedDir) {
  const std::filesystem::path dir = selfDirectory();
  if (dir.empty()) return {};
  return {(dir / name).string(), (dir / installedDir / name).lexically_normal().string()};
}

}  // namespace

std::vector<std::string> fullExecutableCandidates() {
  return candidates("meshwire-cli-full", MESHWIRE_CLI_FULL_FROM_LAUNCHER);
}

std::vector<std::string> launcherExecutableCandidates() {
  return candidates("meshwire-cli", MESHWIRE_CLI_LAUNCHER_FROM_FULL);
}

std::string firstExecutable(const std::vector<std::string>& candidates) {
  for (const std::string& path : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(path, error) && access(path.c_str(), X_OK) == 0)
      return path;
  }
  return "";
}

}  // namespace meshwire::cli
