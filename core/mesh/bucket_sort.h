// Stable counting sort into buckets on every core (the vertex -> faces table and the triangle
// order of the mesh build): each worker counts and places one slice of the items.
#pragma once

#include <algorithm>
#include <vector>

#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core {

// Items [0, count) each name their buckets through keysOf(item, emit) (emit(bucket) once per
// bucket entry, in order). Returns bucket offsets (buckets + 1); allocate(total) is called once
// the entries are counted, then place(item, slot) for every entry with its slot, so that
// within a bucket the entries keep the order of a serial pass over the items.
template <typename KeysOf, typename Allocate, typename Place>
std::vector<int> stableBucketSort(int count, int buckets, KeysOf&& keysOf, Allocate&& allocate,
                                  Place&& place) {
  const int parts = std::max(1, std::min(workerCount(), count / 65536));
  auto sliceBegin = [&](int p) { return static_cast<int>(int64_t{count} * p / parts); };
  std::vector<std::vector<int>> cursor(static_cast<size_t>(parts));
  parallelFor(
      parts,
      [&](int pb, int pe) {
        for (int p = pb; p < pe; ++p) {
          assignLarge(cursor[p], static_cast<size_t>(buckets), 0);
          int* counts = cursor[p].data();
          for (int i = sliceBegin(p); i < sliceBegin(p + 1); ++i)
            keysOf(i, [&](int bucket) { ++counts[bucket]; });
        }
      },
      1);
  // Bucket b holds slice 0's entries, then slice 1's...: each slice's cursor starts there.
  std::vector<int> offsets;
  assignLarge(offsets, static_cast<size_t>(buckets) + 1, 0);
  int at = 0;
  for (int b = 0; b < buckets; ++b) {
    offsets[b] = at;
    for (int p = 0; p < parts; ++p) {
      const int c = cursor[p][b];
      cursor[p][b] = at;
      at += c;
    }
  }
  offsets[buckets] = at;
  allocate(static_cast<size_t>(at));
  parallelFor(
      parts,
      [&](int pb, int pe) {
        for (int p = pb; p < pe; ++p) {
          int* next = cursor[p].data();
          for (int i = sliceBegin(p); i < sliceBegin(p + 1); ++i)
            keysOf(i, [&](int bucket) { place(i, next[bucket]++); });
        }
      },
      1);
  return offsets;
}

}  // namespace meshwire::core
