// The threads of a pair loop take consecutive particles [lo, hi). A particle whose first listed
// partner lies below lo has its sums begun by an earlier thread: the later threads defer their
// contributions to it. Each thread publishes its deferred contributions as it goes, and thread 0,
// once its own pairs are done, adds them while the others still work: thread u's in order, after
// all of thread u − 1's, which is the order of one thread (so the sums do not depend on the count).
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
  void publish(int t) {
    Queue& q = q_[t];
    q.shown = q.size;
    q.published.store(q.size, std::memory_order_release);
  }
  // publish() once `batch` more have come (thread 0 then reads lines this thread has left)
  void publish_every(int t, int batch) {
    if (q_[t].size - q_[t].shown >= batch) publish(t);
  }
  void finish(int t);  // thread t has no more
  // Thread 0 after its own pairs: adds every other thread's contributions, waiting for them.
  // Returns the seconds spent adding (not waiting).
  double add_all(Vec3* force, Vec3* torque);
  bool all_finished() const;    // every thread but 0 has finished (add_all() would not wait)
  void wait_all_added() const;  // any thread: until add_all() has returned

 private:
  struct alignas(64) Queue {
    std::vector<Deferred> items;  // its size stays fixed while the threads run
    int size = 0, shown = 0;  // (shown: the last published size)
    std::vector<Deferred> overflow;
    std::atomic<int> published{0};
    std::atomic<bool> finished{false};
  };
  std::unique_ptr<Queue[]> q_;
  int nt_ = 0;
  alignas(64) std::atomic<bool> added_{false};
};

}  // namespace asbal::dem
