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
  q.size = q.shown = 0;
  q.overflow.clear();
  q.published.store(0, std::memory_order_relaxed);
  q.finished.store(false, std::memory_order_relaxed);
  if (t == 0) added_.store(false, std::memory_order_relaxed);
}

void DeferredSums::finish(int t) {
  publish(t);
  q_[t].finished.store(true, std::memory_order_release);
}

double DeferredSums::add_all(Vec3* force, Vec3* torque) {
  double busy = 0;
  const auto add = [&](const Deferred& e) {
    force[e.particle] += e.force;
    torque[e.particle] += e.torque;
  };
  for (int u = 1; u < nt_; ++u) {
    const Queue& q = q_[u];
    for (int added = 0, idle = 0;;) {
      // (finished is set after the last publish: once it reads true, published is final)
      const bool finished = q.finished.load(std::memory_order_acquire);
      const int n = q.published.load(std::memory_order_acquire);
      if (added < n) {
        const double start = omp_get_wtime();
        for (; added < n; ++added) add(q.items[added]);
        busy += omp_get_wtime() - start;
        continue;
      }
      if (finished) break;
      wait_a_turn(idle);
    }
    for (const Deferred& e : q.overflow) add(e);
  }
  added_.store(true, std::memory_order_release);
  return busy;
}

bool DeferredSums::all_finished() const {
  for (int u = 1; u < nt_; ++u)
    if (!q_[u].finished.load(std::memory_order_acquire)) return false;
  return true;
}

void DeferredSums::wait_all_added() const {
  for (int idle = 0; !added_.load(std::memory_order_acquire);) wait_a_turn(idle);
}

}  // namespace asbal::dem
