// The threads' deferred contributions: each thread adds its own once the thread before it has, so
// that they come in the order one thread would add them (thread 1's in order, then thread 2's), and
// the last sees the complete sums.
#include <gtest/gtest.h>

#include <chrono>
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

}  // namespace
}  // namespace asbal::dem
