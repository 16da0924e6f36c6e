// `meshwire-cli bench MESH`: placeholder until the benchmark suite lands (issue 6).
#include "cli_support.h"

namespace meshwire::cli {

void registerBench(CLI::App& app, CommandRunner& runner) {
  auto* command = app.add_subcommand("bench", "time every stage against its VTK anchor");
  auto path = std::make_shared<std::string>();
  command->add_option("MESH", *path, "mesh file")->required();
  command->callback([&runner] {
    runner = [] () -> nlohmann::json { throw CliError(kUsage, "bench is not built yet"); };
  });
}

}  // namespace meshwire::cli
