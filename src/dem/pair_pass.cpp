// The scheduling of a pass over the Verlet pairs, apart from its physics: the split of the particles
// among the threads (thread_balance.hpp), each thread's pairs sorted out once per list
// (thread_pairs.hpp), their sums (pair_sums.hpp) and deferred contributions (deferred_sums.hpp),
// thread 0's "rows below early are done" signal and the later threads' wait for it before their
// tails, and the motion of the particles whose sums are complete, on the thread whose cache holds
// them. The physics runs on stretches of rows [from, to) with the sums to add into; it knows nothing
// of threads. Each particle's sums are in (a, b) order and the stress in block order, whatever the
// thread count.
#include <omp.h>

#include <algorithm>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::pair_pass(const PairPhysics& physics, const PairMotion& motion, std::vector<PairTrouble>& bad,
                             std::vector<MovedBounds>& moved) {
  Particles& p = s.p;
  const int np = p.size();
  const int nblocks = (np + kBlock - 1) / kBlock;
  const int nt = pair_threads();
  const std::vector<int>& bound = balance.bounds(nt, store.first.data(), np, kBlock, rebuilds);
  stress_parts.assign(nblocks, {});
  deferred.resize(nt);
  range_pairs.resize(nt);
  const int early = bound[1] / 2;  // (thread 0's rows below it have their pairs with the periodic wrap)
  bad.assign(nt, PairTrouble{});
  moved.assign(nt, MovedBounds{});

#pragma omp parallel num_threads(nt)
  {
    // (thread t takes the ranges t, t + T, ... should the runtime give fewer threads than asked)
    const int t0 = omp_get_thread_num(), T = omp_get_num_threads();
    for (int t = t0; t < nt; t += T) {
      const int lo = bound[t], hi = bound[t + 1];
      std::fill(p.force.begin() + lo, p.force.begin() + hi, Vec3::Zero());
      std::fill(p.torque.begin() + lo, p.torque.begin() + hi, Vec3::Zero());
      ThreadPairs& tp = range_pairs[t];
      if (!tp.is_for(rebuilds, lo, hi, early)) tp = thread_pairs(store, rebuilds, lo, hi, early);
      deferred.begin(t, tp.defers);
    }
#pragma omp barrier
    for (int t = t0; t < nt; t += T) {
      const int lo = bound[t], hi = bound[t + 1];
      const ThreadPairs& tp = range_pairs[t];
      const double start = omp_get_wtime();
      PairRows rows{&tp, t, stress_due ? stress_parts.data() : nullptr};
      if (t == 0) {  // thread 0 signals once its rows below `early` are done (if another thread waits)
        const int mid = std::min(early, hi);
        physics(lo, mid, rows, bad[t]);
        if (nt > 1) deferred.early_rows_done();
        physics(mid, hi, rows, bad[t]);
      } else {  // the others continue their tails' sums once thread 0 has signalled
        const int mid = tp.tail_from;
        physics(lo, mid, rows, bad[t]);
        if (mid < hi) deferred.wait_early_rows();
        physics(mid, hi, rows, bad[t]);
      }
      PairSums(p, store, rows, deferred).finish();
      // MOTION of the particles whose sums are complete and that no other thread reads (thread 0,
      // which defers nothing, lets the next thread add its deferred contributions first)
      double adding = t == 0 ? deferred.add_own(0, p.force.data(), p.torque.data()) : 0;
      motion(tp.done_from, tp.done_to, moved[t0]);
      const double waiting = omp_get_wtime();
      if (t > 0) adding = deferred.add_own(t, p.force.data(), p.torque.data());
      // then the rest, complete once this thread's deferred contributions are added
      const double moving = omp_get_wtime();
      motion(lo, tp.done_from, moved[t0]);
      motion(tp.done_to, hi, moved[t0]);
      balance.took(t0, waiting - start + adding + omp_get_wtime() - moving);
    }
  }
}

}  // namespace asbal::dem
