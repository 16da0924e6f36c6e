// meshwire-cli, the executable users run: it links no VTK (the full binary's 83 shared objects
// cost 130-190 ms a start here), serves `info` on the formats core reads natively, and execs
// meshwire-cli-full for everything else with the same argv, so every other answer is its own.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include "app/cli_common/cli_contract.h"
#include "app/cli_common/command_info.h"
#include "app/cli_common/sibling_executable.h"
#include "app/huge_page_malloc.h"
#include "core/io/load_mesh.h"

namespace {

// Replaces this process by meshwire-cli-full; argv[0] is kept, so nothing it prints changes.
// Returns only when there is no full binary to run.
int execFull(char** argv) {
  using namespace meshwire::cli;
  const std::vector<std::string> candidates = fullExecutableCandidates();
  const std::string full = firstExecutable(candidates);
  if (full.empty()) {
    std::cerr << "meshwire-cli: cannot find meshwire-cli-full, which runs every command but "
                 "`info` on OFF, OBJ, PLY and STL (looked for";
    for (size_t i = 0; i < candidates.size(); ++i)
      std::cerr << (i == 0 ? " " : " and ") << candidates[i];
    std::cerr << ")\n";
    return 1;
  }
  execv(full.c_str(), argv);
  std::cerr << "meshwire-cli: cannot run " << full << ": " << std::strerror(errno) << '\n';
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace meshwire::cli;
  // As meshwire-cli-full does (app/cli/main.cpp); done here first, the exec below carries the
  // setting into the full binary, which then does not re-exec itself a second time.
  if (!(argc > 1 && std::string(argv[1]) == "bench")) meshwire::app::useHugePageMalloc(argv);
  // `--version` alone parses the same in both (one root definition); anything else around it
  // might not, since the full binary knows subcommands this parse does not.
  const bool versionOnly = argc == 2 && std::string(argv[1]) == "--version";
  const auto app = makeRootApp();
  CommandRunner runner;
  CLI::App* info = registerInfo(*app, runner, meshwire::core::io::readNativeSummary);
  try {
    app->parse(argc, argv);
  } catch (const CLI::CallForVersion& e) {
    return versionOnly ? app->exit(e) : execFull(argv);
  } catch (const std::exception&) {
    // Help, usage errors and every other subcommand: the full binary answers them all.
    return execFull(argv);
  }
  // Served here only when the full binary would read the file with the same native reader
  // (vtk::readMeshSummary dispatches on the extension exactly so).
  if (!info->parsed() || !runner ||
      !meshwire::core::io::isNativeFormat(info->get_option("MESH")->as<std::string>()))
    return execFull(argv);
  return runCommand(runner);
}
