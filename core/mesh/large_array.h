// Sizing of the large per-vertex and per-edge arrays (scan scale: tens of MB each) so their
// first touch maps transparent huge pages where the OS offers them on request.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace meshwire::core {

// Asks the OS to back [data, data + bytes) with huge pages when the range is large; a no-op
// elsewhere and for small ranges. Call before the memory is first written.
void adviseHugePages(const void* data, size_t bytes);

// Writes every page of [data, data + bytes) once, split over the worker threads, so the
// kernel's zeroing of fresh pages (a quarter of the CPU time of `info` at 2.4M vertices) runs
// on every core instead of in the one thread that fills the array. Call on raw storage only.
void touchPagesInParallel(void* data, size_t bytes);

// v = n copies of value, in fresh memory advised for huge pages. Measured on this project's
// VM: the page faults of first-touching a 58 MB array took ~250 ms with 4 KiB pages, ~17 ms
// with 2 MiB pages, and they were most of the fields' time at 2.4M vertices.
template <typename T>
void assignLarge(std::vector<T>& v, size_t n, const T& value = T()) {
  std::vector<T> fresh;
  fresh.reserve(n);
  adviseHugePages(fresh.data(), n * sizeof(T));
  touchPagesInParallel(fresh.data(), n * sizeof(T));  // before any element lives there
  fresh.assign(n, value);
  v.swap(fresh);
}

// Process-wide: large allocations come from the heap and freed memory stays in the process,
// so the next scan-sized array reuses pages already faulted in instead of mapping and zeroing
// fresh ones. Measured on `info` of a 2.4M-vertex PLY: system time 0.55 s -> 0.3 s, the same
// peak. A process that goes on allocating after its load peaks higher this way (a scissors
// trace: 253 instead of 233 B/vertex), so only `info` asks for it. A no-op outside glibc.
void keepFreedMemoryInProcess();

// Returns the free memory the heap still holds (the transients of a computation just done,
// kept resident by glibc below its mmap threshold) to the OS; a no-op outside glibc.
void releaseFreedMemory();

// Memory for a transient array of `bytes` (at least 1 MiB): 2 MiB aligned and advised, so
// even a 1-2 MB array costs one huge-page fault instead of hundreds of 4 KiB ones.
void* allocateHugeAligned(size_t bytes);
void freeHugeAligned(void* data);

// Allocator of HugePageVector: huge-page memory from 1 MiB on, the ordinary heap below.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kMinBytes = size_t{1} << 20;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(size_t n) {
    if (n * sizeof(T) < kMinBytes) return std::allocator<T>().allocate(n);
    return static_cast<T*>(allocateHugeAligned(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) {
    if (n * sizeof(T) < kMinBytes)
      std::allocator<T>().deallocate(p, n);
    else
      freeHugeAligned(p);
  }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace meshwire::core
