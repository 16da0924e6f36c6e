// fork + exec of meshwire-cli with stdout and stderr redirected to files; wait4 gives the
// exit status and the peak RSS (the huge-count cases must not allocate what they claim).
#include "tests/cli/cli_runner.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace meshwire::test {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

std::string cliScratch(const std::string& name) {
  const auto root =
      std::filesystem::temp_directory_path() / ("meshwire-cli-test-" + std::to_string(getpid()));
  // One scratch tree per test process, removed when it exits (hundreds piled up in /tmp).
  static const bool cleanupRegistered = [] {
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                      ("meshwire-cli-test-" + std::to_string(getpid())),
                                  ignored);
    });
    return true;
  }();
  (void)cleanupRegistered;
  const auto dir = root / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CliRun runCli(const std::vector<std::string>& args) {
  return runExecutable(MESHWIRE_CLI_PATH, args);
}

CliRun runExecutable(const std::string& executable, const std::vector<std::string>& args) {
  static int counter = 0;
  const std::string base = cliScratch("run") + "/" + std::to_string(++counter);
  const std::string outPath = base + ".out", errPath = base + ".err";
  std::vector<std::string> argv{executable};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  CliRun run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readBytes(outPath);
  run.err = readBytes(errPath);
  run.peakRssKb = usage.ru_maxrss;
  return run;
}

}  // namespace meshwire::test
