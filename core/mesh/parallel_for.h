// A minimal static-partition parallel loop over std::thread: fields are embarrassingly
// parallel per vertex and the machine has two cores, so nothing fancier pays off.
#pragma once

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace meshwire::core {

// Number of worker threads (hardware concurrency, at least 1; MESHWIRE_THREADS overrides).
int workerCount();

// Calls body(begin, end) on disjoint chunks of [0, n); rethrows the first exception.
template <typename Body>
void parallelFor(int n, Body&& body, int minChunk = 4096) {
  const int workers = std::min(workerCount(), std::max(1, n / std::max(1, minChunk)));
  if (workers <= 1) {
    body(0, n);
    return;
  }
  std::vector<std::thread> threads;
  std::vector<std::exception_ptr> errors(workers);
  const int chunk = (n + workers - 1) / workers;
  auto run = [&](int w) {
    const int begin = w * chunk, end = std::min(n, begin + chunk);
    try {
      if (begin < end) body(begin, end);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  // The caller takes the first chunk itself: one thread start fewer (~30 us here) per loop.
  for (int w = 1; w < workers; ++w) threads.emplace_back(run, w);
  run(0);
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace meshwire::core
