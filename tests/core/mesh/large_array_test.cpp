// Large-array helpers: contents as asked, huge-page alignment from 1 MiB on, and growth
// across the small/large threshold keeps the values (the allocator frees each block its way).
#include "core/mesh/large_array.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

namespace meshwire::core {
namespace {

TEST(LargeArray, AssignLargeReplacesTheContents) {
  std::vector<float> v = {1.0f, 2.0f};
  assignLarge(v, size_t{3} << 20, 0.5f);  // 12 MB: advised
  ASSERT_EQ(v.size(), size_t{3} << 20);
  EXPECT_EQ(v.front(), 0.5f);
  EXPECT_EQ(v.back(), 0.5f);
  assignLarge(v, 5, 2.0f);  // small: the ordinary heap
  EXPECT_EQ(v, std::vector<float>(5, 2.0f));
}

TEST(LargeArray, HugePageVectorIsAlignedAndKeepsValuesWhenGrowing) {
  HugePageVector<int> v(1000);
  std::iota(v.begin(), v.end(), 0);
  v.resize(size_t{1} << 20);  // 4 MB: reallocated into huge-page memory
  EXPECT_EQ(reinterpret_cast<uintptr_t>(v.data()) % (uintptr_t{2} << 20), 0u);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(v[i], i);
  EXPECT_EQ(v.back(), 0);
  HugePageVector<int>().swap(v);
  EXPECT_TRUE(v.empty());
}

}  // namespace
}  // namespace meshwire::core
