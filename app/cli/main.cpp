// meshwire-cli: the headless front end (ARCHITECTURE.md, CLI contract). One JSON object on
// stdout on success, messages on stderr, the contract's exit codes on failure.
#include <iostream>

#include "app/huge_page_malloc.h"
#include "cli_support.h"
#include "core/mesh/errors.h"
#include "meshwire/version.h"

int main(int argc, char** argv) {
  using namespace meshwire::cli;
  // `bench` keeps glibc's default malloc: the VTK anchors it times in-process run as VTK's
  // users run them; the commands it times as whole processes (info, trace) use huge pages.
  if (!(argc > 1 && std::string(argv[1]) == "bench")) meshwire::app::useHugePageMalloc(argv);
  CLI::App app{"MeshWire: user-steered feature lines on triangle meshes (Yoo & Ha 2005)",
               "meshwire-cli"};
  app.set_version_flag("--version", std::string("meshwire-cli ") + MESHWIRE_VERSION);
  app.require_subcommand(1);
  CommandRunner runner;
  registerInfo(app, runner);
  registerFields(app, runner);
  registerSnap(app, runner);
  registerTrace(app, runner);
  registerSample(app, runner);
  registerBench(app, runner);
  registerMeasure(app, runner);
  registerCompare(app, runner);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints CLI11's message to stderr
    return kUsage;
  }
  try {
    const nlohmann::json result = runner();
    std::cout << result.dump() << std::endl;
    return kOk;
  } catch (const CliError& e) {
    std::cerr << "meshwire-cli: " << e.what() << '\n';
    return e.code();
  } catch (const meshwire::core::InvalidArgument& e) {
    std::cerr << "meshwire-cli: " << e.what() << '\n';
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "meshwire-cli: unexpected error: " << e.what() << '\n';
    return 1;
  }
}
