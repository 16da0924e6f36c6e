// Sizing of the large per-vertex and per-edge arrays (scan scale: tens of MB each) so their
// first touch maps transparent huge pages where the OS offers them on request.
#pragma once

#include <cstddef>
#include <vector>

namespace meshwire::core {

// Asks the OS to back [data, data + bytes) with huge pages when the range is large; a no-op
// elsewhere and for small ranges. Call before the memory is first written.
void adviseHugePages(const void* data, size_t bytes);

// v = n copies of value, in fresh memory advised for huge pages. Measured on this project's
// VM: the page faults of first-touching a 58 MB array took ~250 ms with 4 KiB pages, ~17 ms
// with 2 MiB pages, and they were most of the fields' time at 2.4M vertices.
template <typename T>
void assignLarge(std::vector<T>& v, size_t n, const T& value = T()) {
  std::vector<T> fresh;
  fresh.reserve(n);
  adviseHugePages(fresh.data(), n * sizeof(T));
  fresh.assign(n, value);
  v.swap(fresh);
}

}  // namespace meshwire::core
