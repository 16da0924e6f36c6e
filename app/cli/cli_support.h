// Shared plumbing of meshwire-cli: exit codes of the contract, the field options every
// computing command takes, file-id parsing and JSON output (ARCHITECTURE.md, CLI contract).
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli_common/cli_contract.h"
#include "core/fields/field_options.h"
#include "core/io/load_mesh.h"
#include "core/mesh/loaded_mesh.h"

namespace meshwire::cli {

// The field options of the contract, as CLI11 binds them.
struct FieldArgs {
  std::string curvature = "normal";
  std::string blur = "normalized";
  int blurRings = 1;
  std::optional<double> sigma;
  std::vector<double> sigmaTable = {0.85, 1.7, 2.5, 3.5};
  std::vector<double> weights = {core::Eq5Weights{}.wz, core::Eq5Weights{}.wd,
                                 core::Eq5Weights{}.wg};
  double threshold = 0.75;
  std::string cost = "default";
  std::optional<double> lengthWeight;
  double colorWeight = 0.0;
  std::optional<double> window;
  std::optional<double> windowEdges;

  void addTo(CLI::App& command);
  core::FieldOptions toOptions() const;
  // Livelane window radius in model units for this mesh.
  double windowRadius(const core::Mesh& mesh) const;
};

// Loads a mesh with readMesh; any failure becomes exit code 3 with the reader's message.
core::LoadedMesh loadMesh(const std::string& path);

// File id -> mesh vertex, exit code 2 when out of range.
core::VertexId toVertex(const core::LoadedMesh& mesh, long long fileId, const std::string& what);
std::vector<core::VertexId> toVertices(const core::LoadedMesh& mesh,
                                       const std::vector<long long>& fileIds,
                                       const std::string& what);
std::vector<long long> toFileIds(const core::LoadedMesh& mesh,
                                 const std::vector<core::VertexId>& vertices);

// Runs a writer; core::IoError (or any failure) becomes exit code 5 naming the file.
template <typename Write>
void writeOutput(const std::string& path, Write&& write) {
  try {
    write();
  } catch (const std::exception& e) {
    throw CliError(kNotWritable, std::string("cannot write ") + path + ": " + e.what());
  }
}

// {"min", "max", "mean"} of a float array (zeros for an empty one).
nlohmann::json stats(const std::vector<float>& values);

// A millisecond stopwatch for the timings_ms objects.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Every command but `info` (app/cli_common/command_info.h) registers itself here.
void registerFields(CLI::App& app, CommandRunner& runner);
void registerSnap(CLI::App& app, CommandRunner& runner);
void registerTrace(CLI::App& app, CommandRunner& runner);
void registerSample(CLI::App& app, CommandRunner& runner);
void registerBench(CLI::App& app, CommandRunner& runner);
void registerMeasure(CLI::App& app, CommandRunner& runner);
void registerCompare(CLI::App& app, CommandRunner& runner);

}  // namespace meshwire::cli
