// The root command and the one place a command's result or failure reaches stdout and stderr.
#include "app/cli_common/cli_contract.h"

#include <iostream>

#include "core/mesh/errors.h"
#include "meshwire/version.h"

namespace meshwire::cli {

std::unique_ptr<CLI::App> makeRootApp() {
  auto app = std::make_unique<CLI::App>(
      "MeshWire: user-steered feature lines on triangle meshes (Yoo & Ha 2005)", "meshwire-cli");
  app->set_version_flag("--version", std::string("meshwire-cli ") + MESHWIRE_VERSION);
  app->require_subcommand(1);
  return app;
}

int runCommand(const CommandRunner& runner) {
  try {
    const nlohmann::json result = runner();
    std::cout << result.dump() << std::endl;
    return kOk;
  } catch (const CliError& e) {
    std::cerr << "meshwire-cli: " << e.what() << '\n';
    return e.code();
  } catch (const core::InvalidArgument& e) {
    std::cerr << "meshwire-cli: " << e.what() << '\n';
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "meshwire-cli: unexpected error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace meshwire::cli
