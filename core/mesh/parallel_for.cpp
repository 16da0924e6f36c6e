// Worker count for parallelFor (hardware threads unless MESHWIRE_THREADS says otherwise: tests
// compare one and two threads for identical results) and the pool of persistent workers.
#include "core/mesh/parallel_for.h"

#include <unistd.h>

#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <mutex>

namespace meshwire::core {

int workerCount() {
  if (const char* env = std::getenv("MESHWIRE_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1) return n;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

namespace {

// Workers sleep on a condition variable between loops; one loop runs at a time (a second
// caller, or a loop nested in a job, finds the pool taken and starts its own threads, as every
// loop did before the pool). Never destroyed: the workers outlive static destruction, blocked.
class WorkerPool {
 public:
  bool run(int workers, detail::ChunkJob job, void* context) {
    if (getpid() != owner_) return false;  // a fork has the pool's memory but not its threads
    std::unique_lock taken(taken_, std::try_to_lock);
    if (!taken.owns_lock()) return false;
    std::unique_lock lock(mutex_);
    while (static_cast<int>(threads_.size()) < workers - 1) {
      const int index = static_cast<int>(threads_.size()) + 1;
      // It starts waiting from the round before this one, so it cannot miss this loop.
      threads_.emplace_back([this, index, seen = round_] { serve(index, seen); });
      threads_.back().detach();
    }
    job_ = job;
    context_ = context;
    active_ = workers - 1;
    pending_ = workers - 1;
    ++round_;
    lock.unlock();
    wake_.notify_all();
    job(context, 0);
    lock.lock();
    done_.wait(lock, [this] { return pending_ == 0; });
    return true;
  }

 private:
  void serve(int index, uint64_t seen) {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return round_ != seen; });
      seen = round_;
      if (index > active_) continue;
      const detail::ChunkJob job = job_;
      void* const context = context_;
      lock.unlock();
      job(context, index);  // never throws: parallelFor's job keeps its exceptions
      lock.lock();
      if (--pending_ == 0) done_.notify_one();
    }
  }

  const pid_t owner_ = getpid();
  std::mutex taken_;  // held by the loop running on the pool
  std::mutex mutex_;  // guards everything below
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  detail::ChunkJob job_ = nullptr;
  void* context_ = nullptr;
  int active_ = 0, pending_ = 0;
  uint64_t round_ = 0;
};

}  // namespace

bool detail::runOnWorkerPool(int workers, ChunkJob job, void* context) {
  static WorkerPool* const pool = new WorkerPool;
  return pool->run(workers, job, context);
}

}  // namespace meshwire::core
