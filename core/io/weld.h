// Exact welding of coincident points (equal coordinates, -0 == +0) in order of first appearance:
// the merge rule of the CLI contract (a merged vertex reports its smallest file id), in parallel.
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "core/mesh/large_array.h"
#include "core/mesh/parallel_for.h"

namespace meshwire::core::io {

struct WeldResult {
  std::vector<int> idOf;     // per input point: its merged id (ids in order of first appearance)
  std::vector<int> firstOf;  // per merged id: the first (smallest) input index with that point
};

namespace detail {

template <typename Scalar>
uint64_t coordinateBits(Scalar x) {
  // + 0 folds -0 into +0 so the two hash equally (they compare equal).
  if constexpr (sizeof(Scalar) == 4)
    return std::bit_cast<uint32_t>(static_cast<float>(x + Scalar(0)));
  else
    return std::bit_cast<uint64_t>(static_cast<double>(x + Scalar(0)));
}

template <typename Point>
uint64_t hashPoint(const Point& p) {
  uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int k = 0; k < 3; ++k) {
    h ^= coordinateBits(p[k]) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
  }
  return h;
}

template <typename Point>
bool samePoint(const Point& a, const Point& b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// Calls body(chunk, begin, end) for `chunks` fixed, contiguous ranges of [0, n).
template <typename Body>
void forChunks(int chunks, int n, Body&& body) {
  const int size = (n + chunks - 1) / chunks;
  parallelFor(
      chunks,
      [&](int b, int e) {
        for (int c = b; c < e; ++c) body(c, std::min(n, c * size), std::min(n, (c + 1) * size));
      },
      1);
}

}  // namespace detail

// Points are partitioned by hash between the workers, each owning one open-addressing table:
// no locks, and each table is filled in input order, so the first point of a position is the
// one it keeps (the merge rule), whatever the thread count.
// `expectedDistinct` sizes the tables (they grow past it): the point count for indexed
// formats, a fraction of the corners for STL.
template <typename Point>
WeldResult weldExact(std::span<const Point> points, size_t expectedDistinct) {
  const int n = static_cast<int>(points.size());
  // Small inputs stay on one thread (a thread start costs more than they do); the result does
  // not depend on the number of parts.
  const int parts = n < 65536 ? 1 : std::max(1, workerCount());
  // Fresh arrays of scan size go through assignLarge: on this VM first-touch page faults
  // of 4 KiB pages cost more than the welding itself.
  std::vector<uint64_t> hashes;
  assignLarge(hashes, points.size());
  parallelFor(n, [&](int b, int e) {
    for (int i = b; i < e; ++i) hashes[i] = detail::hashPoint(points[i]);
  });
  std::vector<int> first;
  assignLarge(first, points.size());
  parallelFor(
      parts,
      [&](int pb, int pe) {
        for (int part = pb; part < pe; ++part) {
          struct Slot {
            uint32_t tag;
            int index;  // -1: empty
          };
          // At most half full: a probe then stays about two slots long.
          size_t capacity = 1024;
          while (capacity < 2 * expectedDistinct / static_cast<size_t>(parts)) capacity *= 2;
          std::vector<Slot> table;
          assignLarge(table, capacity, Slot{0, -1});
          size_t used = 0;
          auto insert = [&](std::vector<Slot>& t, size_t mask, uint64_t h, int i) -> int {
            size_t s = h & mask;
            const uint32_t tag = static_cast<uint32_t>(h >> 32);
            while (t[s].index >= 0) {
              if (t[s].tag == tag && detail::samePoint(points[t[s].index], points[i]))
                return t[s].index;
              s = (s + 1) & mask;
            }
            t[s] = Slot{tag, i};
            return i;
          };
          for (int i = 0; i < n; ++i) {
            const uint64_t h = hashes[i];
            if (static_cast<int>((h >> 40) % static_cast<uint64_t>(parts)) != part) continue;
            if (2 * (used + 1) > capacity) {
              std::vector<Slot> bigger;
              assignLarge(bigger, capacity * 2, Slot{0, -1});
              for (const Slot& slot : table)
                if (slot.index >= 0)
                  insert(bigger, capacity * 2 - 1, hashes[slot.index], slot.index);
              table.swap(bigger);
              capacity *= 2;
            }
            const int kept = insert(table, capacity - 1, h, i);
            if (kept == i) ++used;
            first[i] = kept;
          }
        }
      },
      1);
  std::vector<uint64_t>().swap(hashes);
  // Ids in order of first appearance: a prefix sum of the "first of its position" flags.
  WeldResult result;
  assignLarge(result.idOf, points.size());
  const int chunks = std::max(1, std::min(parts * 4, n / 65536 + 1));
  std::vector<int> offsets(static_cast<size_t>(chunks) + 1, 0);
  detail::forChunks(chunks, n, [&](int c, int b, int e) {
    int count = 0;
    for (int i = b; i < e; ++i) count += first[i] == i;
    offsets[c + 1] = count;
  });
  for (int c = 0; c < chunks; ++c) offsets[c + 1] += offsets[c];
  assignLarge(result.firstOf, static_cast<size_t>(offsets[chunks]));
  detail::forChunks(chunks, n, [&](int c, int b, int e) {
    int next = offsets[c];
    for (int i = b; i < e; ++i)
      if (first[i] == i) {
        result.idOf[i] = next;
        result.firstOf[next++] = i;
      }
  });
  parallelFor(n, [&](int b, int e) {
    for (int i = b; i < e; ++i)
      if (first[i] != i) result.idOf[i] = result.idOf[first[i]];
  });
  return result;
}

}  // namespace meshwire::core::io
