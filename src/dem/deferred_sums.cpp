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
  if (t == 0) early_.store(false, std::memory_order_relaxed);
}

void DeferredSums::wait_early_rows() const {
  for (int idle = 0; !early_.load(std::memory_order_acquire);) wait_a_turn(idle);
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
