// The threads of a pair loop take consecutive particles [lo, hi). A particle whose first listed
// partner lies below lo has its sums begun by an earlier thread: the later threads defer their
// contributions to it. Each thread adds its own deferred contributions once its pass is done and the
// thread before it has added its own (thread 1 waits for thread 0's pass): thread u's in order, after
// all of thread u − 1's, which is the order of one thread (so the sums do not depend on the count).
// The contributions thus stay in the cache of the core that made them.
#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "dem/thread_pairs.hpp"
#include "dem/vec3.hpp"

namespace asbal::dem {

struct Deferred {
  int particle;
  Vec3 force, torque;
};

class DeferredSums {
 public:
  // scratch of each cycle: a copy starts empty
  DeferredSums() = default;
  DeferredSums(const DeferredSums&) {}
  DeferredSums& operator=(const DeferredSums&) { return *this; }

  // Serial, before the threads start: nt threads.
  void resize(int nt);
  // Thread t, before a barrier that precedes the pair loops: room for `defers` contributions
  // (more would go to an overflow list, added last).
  void begin(int t, int defers);
  void push(int t, const Deferred& e) {
    Queue& q = q_[t];
    if (q.size < static_cast<int>(q.items.size())) q.items[q.size++] = e;
    else q.overflow.push_back(e);
  }
  // Thread t once its pass is done: thread 0 marks its sums begun; a later thread waits for thread
  // t − 1 to have added its own, adds its own, and marks them added. Then every sum of a particle
  // ≥ lo of thread t whose pairs lie below hi is complete. Returns the seconds spent adding.
  double add_own(int t, Vec3* force, Vec3* torque);
  // Thread 0, once its pass is past its rows [0, early) (ThreadPairs); the others wait for it
  // before continuing their tails' sums.
  void early_rows_done() { early_.store(true, std::memory_order_release); }
  void wait_early_rows() const;

 private:
  struct alignas(64) Queue {
    std::vector<Deferred> items;  // its size stays fixed while the threads run
    int size = 0;
    std::vector<Deferred> overflow;
    alignas(64) std::atomic<bool> added{false};  // (on a line of its own: the next thread polls it)
  };
  std::unique_ptr<Queue[]> q_;
  int nt_ = 0;
  alignas(64) std::atomic<bool> early_{false};
};

}  // namespace asbal::dem
