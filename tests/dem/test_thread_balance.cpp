// The pair loop's split among threads: even by pairs at first, then moved halfway towards the
// rates the threads showed, when the list is rebuilt, and only then.
#include <gtest/gtest.h>

#include <vector>

#include "dem/thread_balance.hpp"

namespace asbal::dem {
namespace {

TEST(ThreadBalance, SplitFollowsTheMeasuredRatesAtTheNextList) {
  // 1024 particles of 3 pairs each: first[a] = 3a; blocks of 16 particles (48 pairs)
  const int np = 1024, block = 16;
  std::vector<int> first(np + 1);
  for (int a = 0; a <= np; ++a) first[a] = 3 * a;
  ThreadBalance b;
  std::vector<int> bound = b.bounds(2, first.data(), np, block, 1);
  EXPECT_EQ(bound, (std::vector<int>{0, 512, np}));  // even: 1536 pairs each

  // thread 1 takes twice as long per pair: measured share of thread 0 is 2/3, halfway from 1/2 is
  // 7/12 of 3072 pairs = 1792 pairs = particle 597.3, up to the next block: 608
  for (int cycle = 0; cycle < 10; ++cycle) {
    bound = b.bounds(2, first.data(), np, block, 1);
    b.took(0, 1.0);
    b.took(1, 2.0);
  }
  EXPECT_EQ(bound[1], 512);  // the same list: the split holds
  bound = b.bounds(2, first.data(), np, block, 2);
  EXPECT_EQ(bound, (std::vector<int>{0, 608, np}));
  // a run on one thread between: two threads take up the split they had
  EXPECT_EQ(b.bounds(1, first.data(), np, block, 3), (std::vector<int>{0, np}));
  EXPECT_EQ(b.bounds(2, first.data(), np, block, 4), (std::vector<int>{0, 608, np}));

  // no thread goes below half an even share, whatever it showed
  for (int list = 3; list < 20; ++list) {
    b.took(0, 1.0);
    b.took(1, 1000.0);
    bound = b.bounds(2, first.data(), np, block, list);
  }
  EXPECT_LE(bound[1], 768 + block);
  EXPECT_GE(bound[1], 768);
}

TEST(ThreadBalance, OneThreadTakesAll) {
  std::vector<int> first{0, 2, 4, 6};
  ThreadBalance b;
  EXPECT_EQ(b.bounds(1, first.data(), 3, 128, 1), (std::vector<int>{0, 3}));
}

}  // namespace
}  // namespace asbal::dem
