// Optional wall-clock phase log of the mesh load (MESHWIRE_PHASES=1 prints each phase's
// milliseconds to stderr), so the load's remaining limit can be named with its share.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace meshwire::core {

class PhaseTimer {
 public:
  PhaseTimer() : enabled_(std::getenv("MESHWIRE_PHASES") != nullptr), last_(now()) {}
  // Logs the time since the previous mark (or construction) under `name`.
  void mark(const char* name) {
    if (!enabled_) return;
    const auto t = now();
    std::fprintf(stderr, "phase %-24s %8.1f ms\n", name,
                 std::chrono::duration<double, std::milli>(t - last_).count());
    last_ = t;
  }

 private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  bool enabled_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace meshwire::core
