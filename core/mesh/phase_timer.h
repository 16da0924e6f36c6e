// Optional wall-clock phase log of the mesh load (MESHWIRE_PHASES=1 prints each phase's
// milliseconds and the resident set to stderr), so the load's remaining limit can be named.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace meshwire::core {

class PhaseTimer {
 public:
  PhaseTimer() : enabled_(std::getenv("MESHWIRE_PHASES") != nullptr), last_(now()) {}
  // Logs the time since the previous mark (or construction) under `name`, with the resident
  // set and its peak so far (Linux; 0 elsewhere): the phase whose mark raises the peak is the
  // one holding the transient to cut.
  void mark(const char* name) {
    if (!enabled_) return;
    const auto t = now();
    long residentKiB = 0, peakKiB = 0;
    if (std::FILE* status = std::fopen("/proc/self/status", "r")) {
      char line[256];
      while (std::fgets(line, sizeof line, status)) {
        std::sscanf(line, "VmRSS: %ld", &residentKiB);
        std::sscanf(line, "VmHWM: %ld", &peakKiB);
      }
      std::fclose(status);
    }
    std::fprintf(stderr, "phase %-24s %8.1f ms  rss %7.1f MiB  peak %7.1f MiB\n", name,
                 std::chrono::duration<double, std::milli>(t - last_).count(), residentKiB / 1024.0,
                 peakKiB / 1024.0);
    last_ = t;
  }

 private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  bool enabled_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace meshwire::core
