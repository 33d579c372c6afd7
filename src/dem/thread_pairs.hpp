// The pairs of one thread's particles [lo, hi) in the pair loop (forces.cpp), sorted out once per
// Verlet list. A particle whose first listed partner lies below lo has its sums begun by an earlier
// thread, and the thread defers its contributions to it (deferred_sums.hpp) — but for the tail:
// the particles ≥ tail_from whose partners below lo are all rows of thread 0 below `early`, and
// which no row of this thread below tail_from touches. Thread 0 signals once its pass is past row
// `early`; the thread waits for that before its row tail_from and then continues their sums in
// place, in the order of one thread. (In a spatially sorted packing the tail is the layer that the
// periodic wrap pairs with particle 0's: without it, its sums would wait for thread 0's whole pass.)
#pragma once

#include "dem/pair_store.hpp"

namespace asbal::dem {

struct ThreadPairs {
  long list = -1;  // the Verlet list build these are for
  int lo = -1, hi = -1, early = -1;
  int tail_from = 0;  // hi: no tail
  // the longest run of pairs with no deferral, and how many contributions the thread defers
  int own_from = 0, own_to = 0, defers = 0;
  // the longest run of particles whose sums are complete when the thread's pass is, and that no
  // other thread reads then: the thread moves them at once
  int done_from = 0, done_to = 0;

  bool is_for(long l, int from, int to, int e) const { return list == l && lo == from && hi == to && early == e; }
  // the thread (lo > 0) continues x's sums in place; else it defers its contributions to x
  bool begun_here(int x, const int* bfirst) const { return bfirst[x] >= lo || (x >= tail_from && x < hi); }
};

// Thread 0 (lo = 0) signals after its rows [0, early); every thread is given the same `early`.
ThreadPairs thread_pairs(const PairStore& st, long list, int lo, int hi, int early);

}  // namespace asbal::dem
