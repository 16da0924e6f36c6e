// `meshwire-cli info MESH`: the one definition of the command, registered by both executables
// (the launcher with the native readers only, the full binary with VTK's formats too).
#pragma once

#include <string>

#include "app/cli_common/cli_contract.h"
#include "core/io/load_mesh.h"

namespace meshwire::cli {

// Reads what `info` prints of a mesh file (vtk::readMeshSummary, core::io::readNativeSummary).
using SummaryReader = core::io::LoadedSummary (*)(const std::string& path);

nlohmann::json infoJson(const core::io::LoadedSummary& loaded);

// Adds the `info` subcommand; its callback makes `runner` read MESH with `read`. Returns the
// subcommand, whose MESH option the launcher reads to decide whether it can serve it.
CLI::App* registerInfo(CLI::App& app, CommandRunner& runner, SummaryReader read);

}  // namespace meshwire::cli
