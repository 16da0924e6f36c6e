// A static-partition parallel loop: fields are embarrassingly parallel per vertex and the
// machine has two cores, so nothing fancier than a small pool of persistent workers pays off.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace meshwire::core {

// Number of worker threads (hardware concurrency, at least 1; MESHWIRE_THREADS overrides).
int workerCount();

namespace detail {
using ChunkJob = void (*)(void* context, int worker);
// Runs job(context, w) for w in [1, workers) on the pool's persistent threads and
// job(context, 0) on the caller, and returns when all are done. Returns false without running
// anything when the pool is taken (another thread's loop, or a loop nested in a pool job) or
// this process is a fork of the one that started it: the caller then starts threads itself.
bool runOnWorkerPool(int workers, ChunkJob job, void* context);
}  // namespace detail

// Calls body(begin, end) on disjoint chunks of [0, n); rethrows the first exception.
template <typename Body>
void parallelFor(int n, Body&& body, int minChunk = 4096) {
  const int workers = std::min(workerCount(), std::max(1, n / std::max(1, minChunk)));
  if (workers <= 1) {
    body(0, n);
    return;
  }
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
  // A thread start and join costs about 60 us on this machine's VM, a tenth of a small mesh's
  // field pass over its dozen loops: the pool's workers are woken instead.
  auto job = [](void* context, int w) { (*static_cast<decltype(run)*>(context))(w); };
  if (!detail::runOnWorkerPool(workers, job, &run)) {
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(run, w);
    run(0);
    for (auto& t : threads) t.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// The smallest i in [0, n) with found(i), or n: every core scans its chunk up to its first
// find, and the finds are compared, so the answer is the one a serial scan gives.
template <typename Predicate>
int parallelFindFirst(int n, Predicate&& found) {
  std::atomic<int> first{n};
  parallelFor(n, [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
      if (found(i)) {
        int seen = first.load();
        while (i < seen && !first.compare_exchange_weak(seen, i)) {
        }
        return;
      }
  });
  return first.load();
}

}  // namespace meshwire::core
