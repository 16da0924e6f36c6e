// What both meshwire-cli executables share of the CLI contract (ARCHITECTURE.md): the root
// command, the exit codes, CliError, and how a command's JSON or failure is printed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace meshwire::cli {

enum ExitCode { kOk = 0, kUsage = 2, kBadMesh = 3, kNoPath = 4, kNotWritable = 5 };

// An error that ends the command with a given exit code; the message goes to stderr.
class CliError : public std::runtime_error {
 public:
  CliError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

// Every command registers itself with a callback that runs it and returns the JSON result.
using CommandRunner = std::function<nlohmann::json()>;

// The root command: name, description, --version and exactly one subcommand. One definition,
// so the launcher's answers (meshwire-cli --version, `info`) are the full binary's.
std::unique_ptr<CLI::App> makeRootApp();

// Runs the parsed command: its JSON on stdout and exit 0, or its message on stderr and the
// contract's exit code.
int runCommand(const CommandRunner& runner);

// Runs a mesh loader; running out of memory or any reader error becomes exit code 3 with the
// reader's message.
template <typename Load>
auto loadOrExit(const std::string& path, Load&& load) -> decltype(load()) {
  try {
    return load();
  } catch (const std::bad_alloc&) {
    throw CliError(kBadMesh, path + ": not enough memory to load the mesh");
  } catch (const std::exception& e) {
    throw CliError(kBadMesh, e.what());
  }
}

}  // namespace meshwire::cli
