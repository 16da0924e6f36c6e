// Medians, /proc/self/status memory figures and a child run with wait4's rusage.
#include "bench_stats.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace meshwire::cli {
namespace {

// "VmHWM:    1234 kB" -> 1234 * 1024.
int64_t statusKilobytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key, 0) == 0 && line.size() > key.size() && line[key.size()] == ':')
      return std::stoll(line.substr(key.size() + 1)) * 1024;
  }
  return 0;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  if (values.size() % 2 == 1) return values[mid];
  const double upper = values[mid];
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (lower + upper);
}

void warmPageCache(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  std::vector<char> buffer(size_t{1} << 20);
  for (;;) {
    const ssize_t got = ::read(fd, buffer.data(), buffer.size());
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
  }
  ::close(fd);
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(p, 0.0, 1.0) * values.size());
  const size_t index = static_cast<size_t>(std::max(1.0, rank)) - 1;
  return values[std::min(index, values.size() - 1)];
}

int64_t currentRssBytes() { return statusKilobytes("VmRSS"); }
int64_t peakRssBytes() { return statusKilobytes("VmHWM"); }

bool resetPeakRss() {
  std::ofstream clear("/proc/self/clear_refs");
  if (!clear) return false;
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

ChildRun runChild(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("runChild: no command");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot run " + argv[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw std::runtime_error("wait4 failed for " + argv[0]);
  }
  ChildRun run;
  run.wallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.maxRssBytes = static_cast<int64_t>(usage.ru_maxrss) * 1024;  // Linux: kilobytes
  return run;
}

namespace {

bool writeAll(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool readAll(int fd, void* data, size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// The helper's loop: a command is a count of strings, each a length and its bytes; count 0 ends.
[[noreturn]] void serveCommands(int in, int out) {
  for (;;) {
    uint32_t count = 0;
    if (!readAll(in, &count, sizeof count) || count == 0) _exit(0);
    std::vector<std::string> argv(count);
    for (std::string& a : argv) {
      uint32_t size = 0;
      if (!readAll(in, &size, sizeof size)) _exit(1);
      a.resize(size);
      if (size > 0 && !readAll(in, a.data(), size)) _exit(1);
    }
    ChildRun result;
    try {
      result = runChild(argv);
    } catch (const std::exception&) {
      result.exitCode = -1;
    }
    if (!writeAll(out, &result, sizeof result)) _exit(1);
  }
}

}  // namespace

ChildSpawner::ChildSpawner() {
  int down[2], up[2];
  if (pipe2(down, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  if (pipe2(up, O_CLOEXEC) != 0) {
    close(down[0]), close(down[1]);
    throw std::runtime_error("pipe failed");
  }
  helperRss_ = currentRssBytes();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(down[1]);
    close(up[0]);
    serveCommands(down[0], up[1]);
  }
  close(down[0]);
  close(up[1]);
  toHelper_ = down[1];
  fromHelper_ = up[0];
  pid_ = pid;
}

ChildSpawner::~ChildSpawner() {
  const uint32_t stop = 0;
  writeAll(toHelper_, &stop, sizeof stop);
  close(toHelper_);
  close(fromHelper_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

ChildRun ChildSpawner::run(const std::vector<std::string>& argv) {
  const uint32_t count = static_cast<uint32_t>(argv.size());
  bool ok = count > 0 && writeAll(toHelper_, &count, sizeof count);
  for (const std::string& a : argv) {
    const uint32_t size = static_cast<uint32_t>(a.size());
    ok = ok && writeAll(toHelper_, &size, sizeof size) && writeAll(toHelper_, a.data(), a.size());
  }
  ChildRun result;
  if (!ok || !readAll(fromHelper_, &result, sizeof result))
    throw std::runtime_error("the spawner helper process is gone");
  if (result.exitCode == -1) throw std::runtime_error("cannot run " + argv[0]);
  return result;
}

}  // namespace meshwire::cli
