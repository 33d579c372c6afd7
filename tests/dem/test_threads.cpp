// Thread count does not change results: the benchmark's dense packing in each bench mode (Type I and
// Type II contacts, exact and 1995 binder) is bitwise the same after 1000 cycles on 1 and 2 threads.
// (test_engine.cpp checks a sparse two-size sample; this one the dense periodic packing of the bench,
// 200 spheres: two blocks of 128, one per thread.)
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "dem/bench.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

const Packing& dense() {
  static const Packing p = testing::dense_packing(200);
  return p;
}

// The same packing in a shuffled order: nearly every particle has partners in the other thread's
// half, so most sums pass through the deferred contributions.
const Packing& shuffled() {
  static const Packing p = [] {
    Packing q = dense();
    std::mt19937_64 rng(7);
    for (int i = q.size() - 1; i > 0; --i) {
      const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
      std::swap(q.pos[i], q.pos[j]);
      std::swap(q.radius[i], q.radius[j]);
    }
    return q;
  }();
  return p;
}

void same_for_threads(BenchMode mode, const Packing& packing = dense(), int threads = 2) {
  const long cycles = testing::kSanitized ? 40 : 1000;  // sanitizer builds are ~100x slower
  Engine one = bench_engine(packing, mode);
  one.cycle(cycles);
  ASSERT_GT(one.measure().n_force, packing.size());  // a dense packing: the contact law is exercised
  if (mode != BenchMode::Elastic) {
    ASSERT_GT(one.measure().n_type2, 0);
  }
  Engine two = bench_engine(packing, mode);
  two.set_threads(threads);
  two.cycle(cycles);
  EXPECT_TRUE(two.serialize() == one.serialize());
}

TEST(Threads, ElasticBitwiseAfter1000Cycles) { same_for_threads(BenchMode::Elastic); }
TEST(Threads, BinderBitwiseAfter1000Cycles) { same_for_threads(BenchMode::Binder); }
TEST(Threads, Asbal1995BitwiseAfter1000Cycles) { same_for_threads(BenchMode::Asbal1995); }
TEST(Threads, ShuffledOrderElasticBitwise) { same_for_threads(BenchMode::Elastic, shuffled()); }
TEST(Threads, ShuffledOrderBinderBitwise) { same_for_threads(BenchMode::Binder, shuffled()); }
// more threads than this machine's two cores (four blocks of 128: three ranges, each deferring to
// the ones before; thread 0 waits for the others' contributions while they may not be running)
TEST(Threads, ThreeThreadsElasticBitwise) {
  static const Packing p = testing::dense_packing(400);
  same_for_threads(BenchMode::Elastic, p, 3);
}

}  // namespace
}  // namespace asbal::dem

namespace asbal::dem {
namespace {

// The thread count changed every 50 cycles (as bench --interleave does): still bitwise one thread's.
TEST(Threads, SwitchingThreadCountsBitwise) {
  const long block = testing::kSanitized ? 10 : 50;
  Engine one = bench_engine(dense(), BenchMode::Binder);
  one.cycle(6 * block);
  Engine mixed = bench_engine(dense(), BenchMode::Binder);
  for (int k = 0; k < 6; ++k) {
    mixed.set_threads(k % 3 == 0 ? 1 : k % 3 == 1 ? 2 : 3);
    mixed.cycle(block);
  }
  EXPECT_TRUE(mixed.serialize() == one.serialize());
}

// bench --interleave: every (mode, thread count) gets one block per round, and its ratios are over
// the first run's blocks of the same rounds.
TEST(Bench, InterleavedRoundsOfEachRun) {
  const InterleavedResult r =
      run_interleaved(dense(), {BenchMode::Elastic, BenchMode::Binder}, 5, 2, 3, std::vector<int>{1, 2});
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.n, dense().size());
  EXPECT_EQ(r.runs[1].mode, "elastic");
  EXPECT_EQ(r.runs[1].threads, 2);
  EXPECT_EQ(r.runs[2].mode, "binder");
  EXPECT_EQ(r.runs[2].threads, 1);
  for (const auto& run : r.runs) {
    ASSERT_EQ(run.seconds.size(), 3u);
    for (double t : run.seconds) EXPECT_GT(t, 0);
  }
  for (double x : r.ratios(0)) EXPECT_EQ(x, 1.0);
  const std::vector<double> q = r.ratios(3);
  ASSERT_EQ(q.size(), 3u);
  EXPECT_TRUE(std::is_sorted(q.begin(), q.end()));
  const auto& s0 = r.runs[0].seconds;
  const auto& s3 = r.runs[3].seconds;
  EXPECT_DOUBLE_EQ(q.front(), std::min({s0[0] / s3[0], s0[1] / s3[1], s0[2] / s3[2]}));
  EXPECT_DOUBLE_EQ(r.rate(3), dense().size() * 5.0 * 3 / (s3[0] + s3[1] + s3[2]));
}

}  // namespace
}  // namespace asbal::dem
