#include "dem/deferred_sums.hpp"

#include <omp.h>

#include <thread>

namespace asbal::dem {

namespace {
// one turn of a busy wait for another thread (with more threads than cores, let it run)
void wait_a_turn(int& turns) {
  if (++turns % 4096 == 0) std::this_thread::yield();
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
}  // namespace

ThreadPairs thread_pairs(const PairStore& st, long list, int lo, int hi) {
  const int k_lo = st.first[lo], k_hi = st.first[hi];
  ThreadPairs tp{list, lo, hi, k_lo, k_hi, 0, lo, hi};
  if (lo == 0) return tp;
  const int* bfirst = st.bfirst.data();
  tp.done_to = lo;
  for (int i = lo, from = lo; i <= hi; ++i) {
    if (i < hi && bfirst[i] >= lo) continue;
    if (i - from > tp.done_to - tp.done_from) tp.done_from = from, tp.done_to = i;
    from = i + 1;
  }
  tp.own_to = k_lo;
  int from = k_lo;
  for (int k = k_lo; k <= k_hi; ++k) {
    const int defers = k == k_hi ? 1 : (bfirst[st.a[k]] < lo) + (bfirst[st.b[k]] < lo);
    if (defers == 0) continue;
    if (k - from > tp.own_to - tp.own_from) tp.own_from = from, tp.own_to = k;
    from = k + 1;
    if (k < k_hi) tp.defers += defers;
  }
  return tp;
}

void DeferredSums::resize(int nt) {
  if (nt == nt_) return;
  q_ = std::make_unique<Queue[]>(nt);
  nt_ = nt;
}

void DeferredSums::begin(int t, int defers) {
  Queue& q = q_[t];
  if (static_cast<int>(q.items.size()) < defers) q.items.resize(defers);
  q.size = 0;
  q.overflow.clear();
  q.added.store(false, std::memory_order_relaxed);
}

double DeferredSums::add_own(int t, Vec3* force, Vec3* torque) {
  Queue& q = q_[t];
  if (t == 0) {
    q.added.store(true, std::memory_order_release);
    return 0;
  }
  for (int idle = 0; !q_[t - 1].added.load(std::memory_order_acquire);) wait_a_turn(idle);
  const double start = omp_get_wtime();
  const auto add = [&](const Deferred& e) {
    force[e.particle] += e.force;
    torque[e.particle] += e.torque;
  };
  for (int i = 0; i < q.size; ++i) add(q.items[i]);
  for (const Deferred& e : q.overflow) add(e);
  q.added.store(true, std::memory_order_release);
  return omp_get_wtime() - start;
}

}  // namespace asbal::dem
