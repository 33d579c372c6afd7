// The sums of one thread's pass over its particles a ∈ [lo, hi), in pair order: each contact's force
// and moments go to its two particles, every particle adding its contacts in (a, b) order (the order
// one thread would use), and the stress goes to the partial sum of a's block of kBlock particles
// (unless the stress is not due: stress = nullptr). A particle whose first listed partner lies below
// lo has its sum begun by an earlier thread: its contributions are deferred (deferred_sums.hpp: each
// thread adds its own, in thread order). Both pair loops sum through it: the vector one pair by pair
// (add), the scalar one row by row (begin, add_to_row, end: a's sum in registers).
#pragma once

#include <array>

#include "dem/deferred_sums.hpp"
#include "dem/pair_store.hpp"
#include "dem/state.hpp"

namespace asbal::dem {

inline constexpr int kBlock = 128;  // particles a per stress partial sum

// What a thread's sums carry from one stretch of its rows to the next: its place in the pass, and
// the open block's stress partial sum.
struct PairRows {
  const ThreadPairs* tp = nullptr;
  int t = 0;                               // the thread
  std::array<double, 9>* stress = nullptr;  // the blocks' partial sums (nullptr: the stress is not due)
  int block = -1;
  std::array<double, 9> sum{};
};

class PairSums {
 public:
  // A stretch of rows: made from the thread's PairRows and handed back to it (rows()) at its end, so
  // that each stretch's sums are locals the compiler keeps in registers.
  PairSums(Particles& p, const PairStore& st, const PairRows& r, DeferredSums& later)
      : force_(p.force.empty() ? nullptr : p.force.data()->data()),
        torque_(p.torque.empty() ? nullptr : p.torque.data()->data()), bfirst_(st.bfirst.data()), tp_(r.tp), t_(r.t),
        later_(&later), stress_(r.stress), s0_(r.sum[0]), s1_(r.sum[1]), s2_(r.sum[2]), s3_(r.sum[3]), s4_(r.sum[4]),
        s5_(r.sum[5]), s6_(r.sum[6]), s7_(r.sum[7]), s8_(r.sum[8]), block_(r.block) {}
  PairRows rows() const { return {tp_, t_, stress_, block_, {s0_, s1_, s2_, s3_, s4_, s5_, s6_, s7_, s8_}}; }

  // Pair (a, b): force fb on b (−fb on a), moments ta on a and tb on b, stress arm (Ra + Rb) n.
  // own: the caller knows that neither sum is deferred (own() of its pairs). Stress: the stress is
  // due (stress ≠ nullptr); a template argument, so that a pass without it keeps its sums in registers.
  template <bool Stress>
  [[gnu::always_inline]] void add(bool own, int a, int b, double fbx, double fby, double fbz, double tax, double tay,
                                  double taz, double tbx, double tby, double tbz, double rsum, double nx, double ny,
                                  double nz) {
    if constexpr (Stress) {
      stress_block(a);
      stress(fbx, fby, fbz, rsum, nx, ny, nz);
    }
    // a's sum: its contributions as b came first (from pairs of lower a), then its own in order
    if (own || tp_->begun_here(a, bfirst_)) {
      double* f = force_ + 3L * a;
      double* m = torque_ + 3L * a;
      f[0] -= fbx, f[1] -= fby, f[2] -= fbz;
      m[0] += tax, m[1] += tay, m[2] += taz;
    } else {
      later_->push(t_, {a, -Vec3(fbx, fby, fbz), Vec3(tax, tay, taz)});
    }
    to_b(own, b, fbx, fby, fbz, tbx, tby, tbz);
  }

  // The same row by row: begin(a), add_to_row for each pair (a, b) in order, end(); stress: as in
  // add(), and stress ≠ nullptr.
  void begin(int a) {
    if (stress_) stress_block(a);
    a_ = a;
    own_a_ = tp_->begun_here(a, bfirst_);
    const long ia = 3L * a;
    fa_ = own_a_ ? Vec3(force_[ia], force_[ia + 1], force_[ia + 2]) : Vec3::Zero();  // (another thread's, else)
    ta_ = own_a_ ? Vec3(torque_[ia], torque_[ia + 1], torque_[ia + 2]) : Vec3::Zero();
  }
  template <bool Stress>
  [[gnu::always_inline]] void add_to_row(int b, const Vec3& fb, const Vec3& ta, const Vec3& tb, double rsum,
                                         const Vec3& n) {
    if constexpr (Stress) stress(fb.x(), fb.y(), fb.z(), rsum, n.x(), n.y(), n.z());
    if (own_a_) {
      fa_ -= fb;
      ta_ += ta;
    } else {
      later_->push(t_, {a_, -fb, ta});
    }
    to_b(false, b, fb.x(), fb.y(), fb.z(), tb.x(), tb.y(), tb.z());
  }
  void end() {
    if (!own_a_) return;
    const long ia = 3L * a_;
    for (int i = 0; i < 3; ++i) force_[ia + i] = fa_[i], torque_[ia + i] = ta_[i];
  }

  // Pairs [k_from, k_to) defer nothing (ThreadPairs::own_from, own_to): add() may be told so.
  bool own(long k_from, long k_to) const { return k_from >= tp_->own_from && k_to <= tp_->own_to; }

  void finish() {
    if (stress_ && block_ >= 0) store_stress();
  }

 private:
  void stress_block(int a) {
    if (a / kBlock != block_) {
      if (block_ >= 0) store_stress();
      block_ = a / kBlock;
    }
  }
  void stress(double fbx, double fby, double fbz, double rsum, double nx, double ny, double nz) {
    const double ax = rsum * nx, ay = rsum * ny, az = rsum * nz;
    s0_ += fbx * ax, s1_ += fbx * ay, s2_ += fbx * az;
    s3_ += fby * ax, s4_ += fby * ay, s5_ += fby * az;
    s6_ += fbz * ax, s7_ += fbz * ay, s8_ += fbz * az;
  }
  void to_b(bool own, int b, double fbx, double fby, double fbz, double tbx, double tby, double tbz) {
    if (own || tp_->lo == 0 || tp_->begun_here(b, bfirst_)) {  // (thread 0 defers nothing)
      double* f = force_ + 3L * b;
      double* m = torque_ + 3L * b;
      f[0] += fbx, f[1] += fby, f[2] += fbz;
      m[0] += tbx, m[1] += tby, m[2] += tbz;
    } else {
      later_->push(t_, {b, Vec3(fbx, fby, fbz), Vec3(tbx, tby, tbz)});
    }
  }
  // (the sums as named scalars, not an array: the compiler keeps them in registers)
  void store_stress() {
    stress_[block_] = {s0_, s1_, s2_, s3_, s4_, s5_, s6_, s7_, s8_};
    s0_ = s1_ = s2_ = s3_ = s4_ = s5_ = s6_ = s7_ = s8_ = 0;
  }

  double* force_;
  double* torque_;
  const int* bfirst_;
  const ThreadPairs* tp_;
  int t_;
  DeferredSums* later_;
  std::array<double, 9>* stress_;
  double s0_, s1_, s2_, s3_, s4_, s5_, s6_, s7_, s8_;  // the open block's stress sum, row-major
  int block_;
  int a_ = 0;  // the row of begin()
  bool own_a_ = true;
  Vec3 fa_ = Vec3::Zero(), ta_ = Vec3::Zero();
};

}  // namespace asbal::dem
