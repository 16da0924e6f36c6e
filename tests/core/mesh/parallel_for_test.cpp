// parallelFor on its pool of persistent workers: every index once per loop, loop after loop;
// concurrent callers and nested loops (which fall back to their own threads); exceptions; a
// forked child, which has the pool's memory but not its threads.
#include "core/mesh/parallel_for.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace meshwire::core {
namespace {

// Runs the test body with a fixed worker count, whatever the machine has.
class ParallelFor : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* old = std::getenv("MESHWIRE_THREADS")) saved_ = old;
    setenv("MESHWIRE_THREADS", "3", 1);
  }
  void TearDown() override {
    if (saved_.empty())
      unsetenv("MESHWIRE_THREADS");
    else
      setenv("MESHWIRE_THREADS", saved_.c_str(), 1);
  }

 private:
  std::string saved_;
};

// Sum of i over [0, n) computed by a parallel loop with small chunks (several workers).
long long parallelSum(int n) {
  std::atomic<long long> sum{0};
  parallelFor(
      n,
      [&](int begin, int end) {
        long long part = 0;
        for (int i = begin; i < end; ++i) part += i;
        sum += part;
      },
      16);
  return sum.load();
}

long long expectedSum(int n) { return static_cast<long long>(n) * (n - 1) / 2; }

TEST_F(ParallelFor, EveryIndexOnceLoopAfterLoop) {
  const int n = 10007;
  std::vector<std::atomic<int>> hits(n);
  for (int loop = 0; loop < 300; ++loop) {
    for (auto& h : hits) h = 0;
    parallelFor(
        n,
        [&](int begin, int end) {
          for (int i = begin; i < end; ++i) ++hits[i];
        },
        64);
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "loop " << loop << " index " << i;
  }
}

TEST_F(ParallelFor, ConcurrentCallersAndNestedLoops) {
  std::atomic<int> wrong{0};
  auto caller = [&] {
    for (int loop = 0; loop < 100; ++loop) {
      std::atomic<long long> nested{0};
      parallelFor(
          8,
          [&](int begin, int end) {
            for (int i = begin; i < end; ++i) nested += parallelSum(1000 + i);
          },
          1);
      long long want = 0;
      for (int i = 0; i < 8; ++i) want += expectedSum(1000 + i);
      if (nested.load() != want) ++wrong;
    }
  };
  std::thread a(caller), b(caller);
  a.join();
  b.join();
  EXPECT_EQ(wrong.load(), 0);
}

TEST_F(ParallelFor, RethrowsAndTheNextLoopStillRuns) {
  EXPECT_THROW(parallelFor(
                   3000,
                   [&](int begin, int) {
                     if (begin > 0) throw std::runtime_error("chunk after the first");
                   },
                   1000),
               std::runtime_error);
  EXPECT_EQ(parallelSum(5000), expectedSum(5000));
}

TEST_F(ParallelFor, ForkedChildRunsLoops) {
  ASSERT_EQ(parallelSum(5000), expectedSum(5000));  // the pool has its workers now
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(parallelSum(7000) == expectedSum(7000) ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(parallelSum(5000), expectedSum(5000));
}

}  // namespace
}  // namespace meshwire::core
