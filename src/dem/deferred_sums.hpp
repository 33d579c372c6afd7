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

#include "dem/pair_store.hpp"
#include "dem/vec3.hpp"

namespace asbal::dem {

struct Deferred {
  int particle;
  Vec3 force, torque;
};

// The pairs of a thread's particles [lo, hi): how many of their contributions it defers, and the
// longest run [own_from, own_to) of pairs with none (the head and the tail of the pairs have them:
// the boxes next to the thread before, and the periodic wrap to particle 0). The longest run of
// particles [done_from, done_to) whose sums the thread began has no pair with an earlier thread's
// particle: their sums are complete when the thread's pairs are, and no other thread reads them.
struct ThreadPairs {
  long list = -1;  // the Verlet list build these are for
  int lo = -1, hi = -1;
  int own_from = 0, own_to = 0, defers = 0;
  int done_from = 0, done_to = 0;
  bool is_for(long l, int from, int to) const { return list == l && lo == from && hi == to; }
};
ThreadPairs thread_pairs(const PairStore& st, long list, int lo, int hi);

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

 private:
  struct alignas(64) Queue {
    std::vector<Deferred> items;  // its size stays fixed while the threads run
    int size = 0;
    std::vector<Deferred> overflow;
    alignas(64) std::atomic<bool> added{false};  // (on a line of its own: the next thread polls it)
  };
  std::unique_ptr<Queue[]> q_;
  int nt_ = 0;
};

}  // namespace asbal::dem
