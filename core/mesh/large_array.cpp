// madvise(MADV_HUGEPAGE) on the page-aligned interior of a large range (Linux only; the
// kernel then maps 2 MiB pages on first touch when THP is in `madvise` or `always` mode).
#include "core/mesh/large_array.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "core/mesh/parallel_for.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace meshwire::core {

void adviseHugePages(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr size_t kMinBytes = size_t{4} << 20;  // below two huge pages there is nothing to gain
  if (!data || bytes < kMinBytes) return;
  const uintptr_t page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + page - 1) & ~(page - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(page - 1);
  if (end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin,
            MADV_HUGEPAGE);  // advice only: failure is harmless
#else
  (void)data;
  (void)bytes;
#endif
}

void touchPagesInParallel(void* data, size_t bytes) {
  // Below this one thread start costs more than the faults it shares (a 4 MiB array is two
  // huge pages or a thousand small ones).
  constexpr size_t kMinBytes = size_t{4} << 20;
  constexpr size_t kBlock = size_t{1} << 20;
  if (!data || bytes < kMinBytes || workerCount() < 2) return;
  const int blocks = static_cast<int>((bytes + kBlock - 1) / kBlock);
  char* const bytesOf = static_cast<char*>(data);
  parallelFor(
      blocks,
      [&](int b, int e) {
        // Zero bytes, one a 4 KiB page: the fault maps (and the kernel zeroes) the page;
        // the caller's fill then runs at memory speed.
        const size_t end = std::min(bytes, static_cast<size_t>(e) * kBlock);
        for (size_t i = static_cast<size_t>(b) * kBlock; i < end; i += 4096) bytesOf[i] = 0;
      },
      1);
}

void* allocateHugeAligned(size_t bytes) {
  constexpr size_t kHugePage = size_t{2} << 20;
  const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* data = std::aligned_alloc(kHugePage, rounded);
  if (!data) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(data, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
  return data;
}

void freeHugeAligned(void* data) { std::free(data); }

void keepFreedMemoryInProcess() {
#if defined(__GLIBC__)
  // glibc maps every block above 32 MiB on its own and unmaps it on free; with mmap off
  // they come from the heap, and a high trim threshold keeps the heap's top.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

void releaseFreedMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace meshwire::core
