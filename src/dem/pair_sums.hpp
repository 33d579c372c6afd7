// The sums of one thread's pass over its particles a ∈ [lo, hi), pair by pair in pair order: each
// contact's force and moments go to its two particles, every particle adding its contacts in (a, b)
// order (the order one thread would use), and the stress goes to the partial sum of a's block of
// kBlock particles (unless the stress is not due: stress = nullptr). A particle whose first listed
// partner lies below lo has its sum begun by an earlier thread: its contributions are deferred
// (deferred_sums.hpp: each thread adds its own, in thread order). Both pair loops (forces.cpp,
// forces_lanes.cpp) sum through it.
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
      : force_(p.force.data()->data()), torque_(p.torque.data()->data()), bfirst_(st.bfirst.data()), tp_(tp), t_(t),
        later_(later), stress_(stress) {}

  // Pair (a, b): force fb on b (−fb on a), moments ta on a and tb on b, stress arm (Ra + Rb) n with
  // n = (nx, ny, nz). own: the caller knows that neither sum is deferred (a pair within
  // [ThreadPairs::own_from, own_to)).
  void add(bool own, int a, int b, double fbx, double fby, double fbz, const double* ta, const double* tb,
           double rsum, double nx, double ny, double nz) {
    if (stress_) {
      if (a / kBlock != block_) {
        if (block_ >= 0) store_stress();
        block_ = a / kBlock;
      }
      const double arm[3] = {rsum * nx, rsum * ny, rsum * nz};
      for (int j = 0; j < 3; ++j) {
        sum_[j] += fbx * arm[j];
        sum_[3 + j] += fby * arm[j];
        sum_[6 + j] += fbz * arm[j];
      }
    }
    // a's sum: its contributions as b came first (from pairs of lower a), then its own in order
    const long ia = 3L * a, ib = 3L * b;
    if (own || tp_.begun_here(a, bfirst_)) {
      force_[ia] -= fbx, force_[ia + 1] -= fby, force_[ia + 2] -= fbz;
      torque_[ia] += ta[0], torque_[ia + 1] += ta[1], torque_[ia + 2] += ta[2];
    } else {
      later_.push(t_, {a, -Vec3(fbx, fby, fbz), Vec3(ta[0], ta[1], ta[2])});
    }
    if (own || tp_.begun_here(b, bfirst_)) {
      force_[ib] += fbx, force_[ib + 1] += fby, force_[ib + 2] += fbz;
      torque_[ib] += tb[0], torque_[ib + 1] += tb[1], torque_[ib + 2] += tb[2];
    } else {
      later_.push(t_, {b, Vec3(fbx, fby, fbz), Vec3(tb[0], tb[1], tb[2])});
    }
  }

  void finish() {
    if (stress_ && block_ >= 0) store_stress();
  }

 private:
  void store_stress() {
    std::copy(sum_, sum_ + 9, stress_[block_].begin());
    std::fill(sum_, sum_ + 9, 0.0);
  }

  double* force_;
  double* torque_;
  const int* bfirst_;
  const ThreadPairs& tp_;
  int t_;
  DeferredSums& later_;
  std::array<double, 9>* stress_;
  double sum_[9] = {};
  int block_ = -1;
};

}  // namespace asbal::dem
