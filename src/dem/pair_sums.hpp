// The sums of one thread's pass over its particles a ∈ [lo, hi): each contact's force and moments
// go to its two particles, every particle adding its contacts in (a, b) order (the order one thread
// would use), and the stress goes to the partial sum of a's block of kBlock particles (unless the
// stress is not due: stress = nullptr). A particle
// whose first listed partner lies below lo has its sum begun by an earlier thread: its
// contributions are deferred (deferred_sums.hpp: each thread adds its own, in thread order). (The vector pair loop,
// forces_lanes.cpp, does the same in place: a copy of these rules that keeps its sums in memory.)
#pragma once

#include <algorithm>
#include <array>

#include "dem/deferred_sums.hpp"
#include "dem/pair_store.hpp"
#include "dem/state.hpp"

namespace asbal::dem {

inline constexpr int kBlock = 128;  // particles a per stress partial sum

class PairSums {
 public:
  PairSums(Particles& p, const PairStore& st, const ThreadPairs& tp, DeferredSums& later, int t,
           std::array<double, 9>* stress)
      : force_(p.force.data()), torque_(p.torque.data()), bfirst_(st.bfirst.data()), tp_(tp), t_(t), later_(later),
        stress_(stress) {}

  // Particles in ascending order; those without contacts may be left out.
  void begin(int a) {
    if (stress_ && a / kBlock != block_) {
      if (block_ >= 0) std::copy(sum_, sum_ + 9, stress_[block_].begin());
      std::fill(sum_, sum_ + 9, 0.0);
      block_ = a / kBlock;
    }
    a_ = a;
    own_ = tp_.begun_here(a, bfirst_);
    fa_ = own_ ? force_[a] : Vec3::Zero();  // (another thread's to write, else)
    ta_ = own_ ? torque_[a] : Vec3::Zero();
  }

  // Force fb on b (−fb on a), moments ta on a and tb on b, stress arm from a to b.
  void add(int b, const Vec3& fb, const Vec3& ta, const Vec3& tb, const Vec3& arm) {
    if (stress_) stress(fb, arm);
    forces(b, fb, ta, tb);
  }
  void stress(const Vec3& fb, const Vec3& arm) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) sum_[3 * i + j] += fb[i] * arm[j];
  }

  void forces(int b, const Vec3& fb, const Vec3& ta, const Vec3& tb) {
    if (own_) {
      fa_ -= fb;
      ta_ += ta;
    } else {
      later_.push(t_, {a_, -fb, ta});
    }
    if (tp_.lo == 0 || tp_.begun_here(b, bfirst_)) {
      force_[b] += fb;
      torque_[b] += tb;
    } else {
      later_.push(t_, {b, fb, tb});
    }
  }

  void end() {
    if (own_) {
      force_[a_] = fa_;
      torque_[a_] = ta_;
    }
  }

  void finish() {
    if (block_ >= 0) std::copy(sum_, sum_ + 9, stress_[block_].begin());
  }

 private:
  Vec3* force_;
  Vec3* torque_;
  const int* bfirst_;
  const ThreadPairs& tp_;
  int t_;
  DeferredSums& later_;
  std::array<double, 9>* stress_;
  double sum_[9] = {};
  int a_ = 0, block_ = -1;
  bool own_ = true;
  Vec3 fa_ = Vec3::Zero(), ta_ = Vec3::Zero();
};

}  // namespace asbal::dem
