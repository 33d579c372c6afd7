// Thread count does not change results: the benchmark's dense packing in each bench mode (Type I and
// Type II contacts, exact and 1995 binder) is bitwise the same after 1000 cycles on 1 and 2 threads.
// (test_engine.cpp checks a sparse two-size sample; this one the dense periodic packing of the bench.)
#include <gtest/gtest.h>

#include "dem/bench.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

const Packing& dense() {
  static const Packing p = [] {
    PackingProtocol q;
    q.n = 200;
    q.compaction_cycles = testing::kSanitized ? 60 : 400;
    q.relaxation_cycles = testing::kSanitized ? 20 : 100;
    return build_packing(q);
  }();
  return p;
}

void same_for_threads(BenchMode mode) {
  const long cycles = testing::kSanitized ? 40 : 1000;  // sanitizer builds are ~100x slower
  Engine one = bench_engine(dense(), mode);
  one.cycle(cycles);
  ASSERT_GT(one.measure().n_force, dense().size());  // a dense packing: the contact law is exercised
  if (mode != BenchMode::Elastic) {
    ASSERT_GT(one.measure().n_type2, 0);
  }
  Engine two = bench_engine(dense(), mode);
  two.set_threads(2);
  two.cycle(cycles);
  EXPECT_TRUE(two.serialize() == one.serialize());
}

TEST(Threads, ElasticBitwiseAfter1000Cycles) { same_for_threads(BenchMode::Elastic); }
TEST(Threads, BinderBitwiseAfter1000Cycles) { same_for_threads(BenchMode::Binder); }
TEST(Threads, Asbal1995BitwiseAfter1000Cycles) { same_for_threads(BenchMode::Asbal1995); }

}  // namespace
}  // namespace asbal::dem
