// LargeVector: storage of 2 MiB or more on its own 2 MiB-aligned mapping; a std::vector in behaviour.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "dem/large_vector.hpp"

namespace asbal::dem {
namespace {

constexpr std::size_t kTwoMiB = std::size_t{2} << 20;

TEST(LargeVector, LargeStorageIsHugePageAligned) {
  // 3 MiB and a bit: one whole huge page and a tail of small pages
  LargeVector<double> v(3 * kTwoMiB / 2 / sizeof(double) + 7, 0.0);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % kTwoMiB, 0u);
  std::iota(v.begin(), v.end(), 0.0);
  EXPECT_EQ(v.back(), static_cast<double>(v.size() - 1));  // every page, tail included, is writable
  LargeVector<double> w = v;  // a copy maps its own
  EXPECT_NE(w.data(), v.data());
  EXPECT_EQ(w, v);
}

TEST(LargeVector, GrowsAcrossTheThresholdKeepingItsValues) {
  LargeVector<int> v;
  const int n = static_cast<int>(kTwoMiB / sizeof(int)) * 2;
  for (int i = 0; i < n; ++i) v.push_back(i);  // small storage first, then mapped, then mapped again
  ASSERT_EQ(v.size(), static_cast<std::size_t>(n));
  long long sum = std::accumulate(v.begin(), v.end(), 0LL);
  EXPECT_EQ(sum, static_cast<long long>(n) * (n - 1) / 2);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % kTwoMiB, 0u);
}

}  // namespace
}  // namespace asbal::dem
