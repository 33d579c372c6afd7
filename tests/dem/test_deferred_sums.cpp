// The threads' deferred contributions: each thread adds its own once the thread before it has, so
// that they come in the order one thread would add them (thread 1's in order, then thread 2's), and
// the last sees the complete sums; the pairs of a thread that defer nothing, and its particles no
// earlier thread pairs.
#include <gtest/gtest.h>

#include <chrono>
#include <climits>
#include <random>
#include <thread>

#include "dem/deferred_sums.hpp"

namespace asbal::dem {
namespace {

// Thread u pushes, for particles 0..2, values whose sum depends on the order of the additions
// (±1e16 among small ones: the small ones added before or after it round away differently).
Deferred entry(int u, int i) {
  const double v = (i % 7 == 0) ? ((i / 7) % 2 == 0 ? 1e16 : -1e16) : u + 0.25 * i;
  return {i % 3, Vec3(v, -v, 0.5 * v), Vec3(v, 2 * v, -v)};
}

TEST(DeferredSums, EachThreadAddsItsOwnAfterTheThreadBeforeInThreadOrder) {
  constexpr int kThreads = 4, kEach = 5000;
  for (int room : {kEach, 100}) {  // room for all, and most of them in the overflow list
    DeferredSums d;
    d.resize(kThreads);
    for (int t = 0; t < kThreads; ++t) d.begin(t, room);
    std::vector<Vec3> force(3, Vec3(1, 2, 3)), torque(3, Vec3::Zero());
    std::vector<Vec3> seen(2, Vec3::Zero());  // what the last thread reads once it has added
    std::vector<std::thread> others;
    for (int u = kThreads - 1; u >= 1; --u)  // (the last first: it would add first, were it not to wait)
      others.emplace_back([&d, &force, &torque, &seen, u] {
        for (int i = 0; i < kEach; ++i) d.push(u, entry(u, i));
        EXPECT_GE(d.add_own(u, force.data(), torque.data()), 0.0);
        if (u == kThreads - 1) seen = {force[u % 3], torque[u % 3]};
      });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the others wait for thread 0
    EXPECT_EQ(d.add_own(0, force.data(), torque.data()), 0.0);  // (it has nothing to add)
    for (auto& th : others) th.join();

    std::vector<Vec3> f(3, Vec3(1, 2, 3)), q(3, Vec3::Zero());  // one thread's order
    for (int u = 1; u < kThreads; ++u)
      for (int i = 0; i < kEach; ++i) {
        const Deferred e = entry(u, i);
        f[e.particle] += e.force;
        q[e.particle] += e.torque;
      }
    for (int p = 0; p < 3; ++p) {
      EXPECT_EQ(force[p], f[p]) << "room " << room << ", particle " << p;
      EXPECT_EQ(torque[p], q[p]) << "room " << room << ", particle " << p;
    }
    EXPECT_EQ(seen[0], f[(kThreads - 1) % 3]);
    EXPECT_EQ(seen[1], q[(kThreads - 1) % 3]);
  }
}

TEST(ThreadPairs, DeferralsAndTheLongestRunWithoutAgreeWithACount) {
  // pairs (a, b), a < b, of 400 particles with partners up to 40 ahead and some periodic-wrap ones
  std::mt19937 rng(3);
  PairStore st;
  const int np = 400;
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
  const int k_hi = static_cast<int>(st.a.size());
  int k_lo = 0;
  const int lo = 200;
  while (st.a[k_lo] < lo) ++k_lo;
  const ThreadPairs tp = thread_pairs(st, 7, lo, np);
  int defers = 0, best = 0;
  for (int k = k_lo, run = 0; k < k_hi; ++k) {
    const int here = (st.bfirst[st.a[k]] < lo) + (st.bfirst[st.b[k]] < lo);
    defers += here;
    run = here ? 0 : run + 1;
    best = std::max(best, run);
  }
  EXPECT_TRUE(tp.is_for(7, lo, np));
  EXPECT_FALSE(tp.is_for(8, lo, np));  // another list
  EXPECT_FALSE(tp.is_for(7, lo + 128, np));
  EXPECT_EQ(tp.defers, defers);
  EXPECT_GT(defers, 0);
  EXPECT_EQ(tp.own_to - tp.own_from, best);
  for (int k = tp.own_from; k < tp.own_to; ++k) {
    EXPECT_GE(st.bfirst[st.a[k]], lo);
    EXPECT_GE(st.bfirst[st.b[k]], lo);
  }
  // the longest run of particles whose sums the thread began: none is paired with a particle below lo
  int best_particles = 0;
  for (int i = lo, run = 0; i < np; ++i) {
    run = st.bfirst[i] >= lo ? run + 1 : 0;
    best_particles = std::max(best_particles, run);
  }
  EXPECT_EQ(tp.done_to - tp.done_from, best_particles);
  EXPECT_LT(best_particles, np - lo);  // (the head and the periodic wrap are paired below lo)
  for (std::size_t k = 0; k < st.a.size(); ++k)
    if (st.a[k] < lo) {
      EXPECT_TRUE(st.b[k] < tp.done_from || st.b[k] >= tp.done_to) << st.a[k] << " " << st.b[k];
    }
  // the first thread defers nothing
  const ThreadPairs first = thread_pairs(st, 7, 0, lo);
  EXPECT_EQ(first.defers, 0);
  EXPECT_EQ(first.own_from, 0);
  EXPECT_EQ(first.own_to, k_lo);
  EXPECT_EQ(first.done_from, 0);
  EXPECT_EQ(first.done_to, lo);
}

}  // namespace
}  // namespace asbal::dem
