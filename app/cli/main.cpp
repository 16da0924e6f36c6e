// meshwire-cli-full: every command of the headless front end (ARCHITECTURE.md, CLI contract),
// run by the meshwire-cli launcher (app/cli_launcher) with its argv. One JSON object on stdout
// on success, messages on stderr, the contract's exit codes on failure.
#include "app/cli_common/command_info.h"
#include "app/huge_page_malloc.h"
#include "cli_support.h"
#include "vtkfilters/read_mesh.h"

int main(int argc, char** argv) {
  using namespace meshwire::cli;
  // `bench` keeps glibc's default malloc: the VTK anchors it times in-process run as VTK's
  // users run them; the commands it times as whole processes (info, trace) use huge pages.
  if (!(argc > 1 && std::string(argv[1]) == "bench")) meshwire::app::useHugePageMalloc(argv);
  const auto app = makeRootApp();
  CommandRunner runner;
  registerInfo(*app, runner, meshwire::vtk::readMeshSummary);
  registerFields(*app, runner);
  registerSnap(*app, runner);
  registerTrace(*app, runner);
  registerSample(*app, runner);
  registerBench(*app, runner);
  registerMeasure(*app, runner);
  registerCompare(*app, runner);
  try {
    app->parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app->exit(e);
  } catch (const CLI::ParseError& e) {
    app->exit(e);  // prints CLI11's message to stderr
    return kUsage;
  }
  return runCommand(runner);
}
