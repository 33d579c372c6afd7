// How a thread's pairs are sorted out (thread_pairs.hpp), against a count over every pair: its
// deferrals, the longest run of pairs without, its tail, and its particles no other thread reads
// once its pass is done.
#include <gtest/gtest.h>

#include <climits>
#include <random>

#include "dem/thread_pairs.hpp"

namespace asbal::dem {
namespace {

// pairs (a, b), a < b, of np particles with partners up to 40 ahead and some periodic-wrap ones
// from the first 30 particles to the last 30
PairStore pairs_with_a_wrap(int np) {
  std::mt19937 rng(3);
  PairStore st;
  st.bfirst.assign(np, INT_MAX);
  for (int a = 0; a < np; ++a)
    for (int j = 0; j < 4; ++j) {
      const int b = (j == 3 && a < 30) ? np - 1 - static_cast<int>(rng() % 30) : a + 1 + static_cast<int>(rng() % 40);
      if (b >= np || b <= a) continue;
      st.a.push_back(a);
      st.b.push_back(b);
      st.bfirst[b] = std::min(st.bfirst[b], a);
    }
  st.first.assign(np + 1, 0);
  for (int a : st.a) ++st.first[a + 1];
  for (int i = 0; i < np; ++i) st.first[i + 1] += st.first[i];
  return st;
}

// The tail counted over every pair: the first row of [lo, hi) touching a particle begun below lo
// that lies above every particle paired with a row in [early, lo); hi if none, or if that row is in
// the first half of [lo, hi).
int tail_by_count(const PairStore& st, int lo, int hi, int early) {
  const int n = static_cast<int>(st.a.size());
  int late = lo;
  for (int k = 0; k < n; ++k)
    if (st.a[k] >= early && st.a[k] < lo && st.b[k] >= lo && st.b[k] < hi) late = std::max(late, st.b[k] + 1);
  const auto in_tail_set = [&](int x) { return x >= late && x < hi && st.bfirst[x] < lo; };
  int s = hi;
  for (int x = late; x < hi; ++x)
    if (in_tail_set(x)) s = std::min(s, x);
  for (int k = 0; k < n; ++k)
    if (st.a[k] >= lo && in_tail_set(st.b[k])) s = std::min(s, st.a[k]);
  return s >= late && s >= lo + (hi - lo) / 2 ? s : hi;
}

TEST(ThreadPairs, DeferralsTailAndLongestRunsAgreeWithACountOverEveryPair) {
  const int np = 400, lo = 200;
  const PairStore st = pairs_with_a_wrap(np);
  const int k_hi = static_cast<int>(st.a.size());
  int k_lo = 0;
  while (st.a[k_lo] < lo) ++k_lo;
  std::vector<int> defers_by_early;
  // early 0: every partner below lo is a late row (no tail); 100: the wrap's rows are early; lo:
  // all of thread 0's rows are, and the tail would take in the head (no tail: it would start in
  // the first half of the range)
  for (int early : {0, 100, lo}) {
    const ThreadPairs tp = thread_pairs(st, 7, lo, np, early);
    EXPECT_EQ(tp.tail_from, tail_by_count(st, lo, np, early)) << "early " << early;
    // what makes the tail safe: its particles begun below lo are paired with no row in [early, lo)
    // (thread 0 has signalled when this thread starts its tail) nor with a row of [lo, tail_from)
    for (int k = 0; k < k_hi; ++k)
      if (st.b[k] >= tp.tail_from && st.bfirst[st.b[k]] < lo) {
        EXPECT_TRUE(st.a[k] < early || st.a[k] >= tp.tail_from) << st.a[k] << " " << st.b[k];
      }
    const auto here = [&](int x) { return st.bfirst[x] >= lo || x >= tp.tail_from; };
    int defers = 0, best = 0;
    for (int k = k_lo, run = 0; k < k_hi; ++k) {
      const int n = !here(st.a[k]) + !here(st.b[k]);
      defers += n;
      run = n ? 0 : run + 1;
      best = std::max(best, run);
    }
    defers_by_early.push_back(defers);
    EXPECT_TRUE(tp.is_for(7, lo, np, early));
    EXPECT_FALSE(tp.is_for(8, lo, np, early));  // another list
    EXPECT_FALSE(tp.is_for(7, lo + 128, np, early));
    EXPECT_FALSE(tp.is_for(7, lo, np, early + 1));
    EXPECT_EQ(tp.defers, defers);
    EXPECT_EQ(tp.own_to - tp.own_from, best);
    for (int k = tp.own_from; k < tp.own_to; ++k) EXPECT_TRUE(here(st.a[k]) && here(st.b[k])) << k;
    // the longest run of particles whose sums the thread continues in place: the thread's pass done,
    // none is paired with a row below lo that has not been passed by then
    int best_particles = 0;
    for (int i = lo, run = 0; i < np; ++i) {
      run = here(i) ? run + 1 : 0;
      best_particles = std::max(best_particles, run);
    }
    EXPECT_EQ(tp.done_to - tp.done_from, best_particles);
    for (std::size_t k = 0; k < st.a.size(); ++k)
      if (st.a[k] < lo && st.b[k] >= tp.done_from && st.b[k] < tp.done_to) {
        EXPECT_TRUE(st.a[k] < early && st.b[k] >= tp.tail_from) << st.a[k] << " " << st.b[k];
      }
  }
  EXPECT_EQ(defers_by_early[0], [&] {  // no tail: every contribution to a particle begun below lo
    int n = 0;
    for (int k = k_lo; k < k_hi; ++k) n += (st.bfirst[st.a[k]] < lo) + (st.bfirst[st.b[k]] < lo);
    return n;
  }());
  EXPECT_GT(defers_by_early[0], 0);
  EXPECT_LT(defers_by_early[1], defers_by_early[0]);  // the wrap's deferrals gone
  EXPECT_EQ(defers_by_early[2], defers_by_early[0]);
  // a thread before the last continues in place no sum of a later thread's particle begun below lo
  const ThreadPairs middle = thread_pairs(st, 7, 100, 300, 50);
  for (int x = 300; x < np; ++x) EXPECT_EQ(middle.begun_here(x, st.bfirst.data()), st.bfirst[x] >= 100) << x;
  // the first thread defers nothing
  const ThreadPairs first = thread_pairs(st, 7, 0, lo, 100);
  EXPECT_EQ(first.defers, 0);
  EXPECT_EQ(first.tail_from, lo);
  EXPECT_EQ(first.own_from, 0);
  EXPECT_EQ(first.own_to, k_lo);
  EXPECT_EQ(first.done_from, 0);
  EXPECT_EQ(first.done_to, lo);
}

}  // namespace
}  // namespace asbal::dem
