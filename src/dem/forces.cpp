// CONTACT and ASFORD of the flowchart in one pass over the Verlet pairs: a listed pair within
// contact range is a contact this cycle, the contact law updates its history, and its force goes to
// the two particles through the pass's sums (pair_pass.cpp schedules the rows among the threads and,
// where no particle is fixed (free_motion), makes the MOTION step of each particle as soon as its
// sums are complete, on the thread whose cache holds it: free_motion.hpp).
#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "dem/asbal_law.hpp"
#include "dem/engine_impl.hpp"
#include "dem/free_motion.hpp"
#include "dem/pair_kinematics.hpp"

namespace asbal::dem {

namespace {

// Rayleigh β = 2·frac/(2π·freq), capped where explicit central differences lose stability. A mode of
// frequency ω with stiffness-proportional damping is stable while x²(1 + 2β/Δt) ≤ 1, x = Δt·ω/2.
// The time-step rule Δt = f·2·sqrt(m_min/k_max) with ω_max = sqrt(12·k_max/m_min) (twelve springs
// on the lightest particle) gives x = sqrt(12)·f; β is held to half that limit. The dissertation's
// decks ask for β = 0.64 s ≈ 44 Δt, which diverges within a thousand cycles; the cap is 0.117 s there.
double stiffness_damping_beta(const Settings& st, double dt) {
  if (!st.damp_stiff || st.damp_freq <= 0) return 0.0;
  const double beta = 2.0 * st.damp_frac / (2.0 * M_PI * st.damp_freq);
  const double x2 = 12.0 * st.fraction * st.fraction;
  const double cap = x2 < 1.0 ? 0.5 * dt * (1.0 / x2 - 1.0) / 2.0 : 0.0;
  return std::min(beta, cap);
}

}  // namespace

template <bool Generic, bool Binder, bool Damp>
void Engine::Impl::pair_loop(int lo, int hi, double dt, double beta, PairRows& rows, PairTrouble& bad) {
  PairSums sums(s.p, store, rows, deferred);
  PairStore& st = store;
  Particles& p = s.p;
  const CellGeom g = geom();
  const double* rate = s.applied_rate.data();
  const double limit = s.set.overlap_limit;
  const Vec3* pos = p.pos.data();
  const Vec3* vel = p.vel.data();
  const Vec3* spin = p.spin.data();
  const double* rad = p.radius.data();
  const std::int8_t* surf = p.surf_type.data();
  const std::int8_t* size = p.size_type.data();
  const int* first = st.first.data();
  const int* partner = st.b.data();
  std::uint8_t* flag = st.flag.data();
  std::vector<double> own_history(Generic ? st.history_width : 0);
  for (int a = lo; a < hi; ++a) {
    sums.begin(a);
    const Vec3 xa = pos[a], va = vel[a], wa = spin[a];
    const double ra = rad[a];
    const int sa = surf[a], za = size[a];
    for (int k = first[a]; k < first[a + 1]; ++k) {
      const int b = partner[k];
      const Vec3 d = g.min_image(pos[b] - xa);
      const double distance = std::sqrt(dot3(d, d));
      const double rb = rad[b];
      if (!within_contact_range(distance, ra, rb, lmin[sa - 1][surf[b] - 1])) {
        flag[k] = 0;
        continue;
      }
      const PairKinematics kin = pair_kinematics(d, distance, ra, rb, rate, vel[b] - va, rb * spin[b] + ra * wa);
      const ContactGeometry& geo = kin.geo;
      const Vec3& n = geo.normal;
      const double vn = kin.vn;
      const Vec3& vt = kin.vt;
      const double rsum = ra + rb;
      const PairConstants& pc = constants[pair_index(sa, surf[b], za, size[b])];

      ContactState cs = st.state(k);
      LawForces r;
      Vec3 fb, tqa, tqb;
      if constexpr (Generic) {
        // the law's own history columns, as one array (a new contact's zero)
        const int w = st.history_width;
        double* stored = w > 0 ? st.history(k) : nullptr;
        for (int j = 0; j < w; ++j) own_history[j] = (flag[k] & kInRange) ? stored[j * kHistoryBlock] : 0.0;
        const ContactResult res =
            w > 0 ? law->update_history(geo, pc, dt, cs, own_history.data()) : law->update(geo, pc, dt, cs);
        for (int j = 0; j < w; ++j) stored[j * kHistoryBlock] = own_history[j];
        r = {res.type, res.fn, res.fs, res.sliding};
        // the law's own moments, and the damping as pair_forces() adds it
        LawForces shearless = r;
        shearless.fn = 0;
        shearless.fs.setZero();
        const PairForces damped = pair_forces(shearless, n, vn, vt, pc, Damp ? beta : 0.0, ra, geo.rb);
        fb = res.force_on_b + damped.damping;
        tqa = res.torque_a + damped.ta;
        tqb = res.torque_b + damped.tb;
        if (Damp && record && r.type == ContactType::TypeI) st.damping[k] = damped.damping;
      } else {
        double* prony = nullptr;  // the Prony branches, in the history columns
        if constexpr (Binder) {
          const int w = st.history_width;
          prony = w > 0 ? st.history(k) : nullptr;
          if (w > 0 && !(flag[k] & kInRange)) law::clear_branches(prony, w, kHistoryBlock);  // a new contact's
        }
        r = asbal_forces<Binder>(geo, vn, vt, pc, dt, cs, prony, true, kHistoryBlock);  // (prepared for this dt)
        const PairForces f = pair_forces(r, n, vn, vt, pc, Damp ? beta : 0.0, ra, geo.rb);
        fb = f.fb;
        tqa = f.ta;
        tqb = f.tb;
        if (Damp && record && r.type == ContactType::TypeI) st.damping[k] = f.damping;
      }
      st.set_state(k, cs);
      st.agg.set_geometry(k, n, geo.distance);
      flag[k] = static_cast<std::uint8_t>(kInRange | static_cast<int>(r.type) | (r.sliding ? kSliding : 0));
      if constexpr (Generic) st.law_out[k] = {r.fn, r.fs, fb};
      if (-geo.gap > limit * std::min(ra, geo.rb)) bad.overlapping(k, geo.gap);
      if (!std::isfinite(fb.x() + fb.y() + fb.z() + tqa.x() + tqa.y() + tqa.z())) bad.nan = std::min(bad.nan, k);
      if (stress_due)
        sums.add_to_row<true>(b, fb, tqa, tqb, rsum, n);
      else
        sums.add_to_row<false>(b, fb, tqa, tqb, rsum, n);
    }
    sums.end();
  }
  rows = sums.rows();
}

void Engine::Impl::contact_forces(double dt) {
  const Particles& p = s.p;
  const bool generic = !direct_law();
  const double beta = stiffness_damping_beta(s.set, dt);
  set_binder_history(store, binder_active && !generic);
  set_bond_history(store, binder_active && s.set.bond_strength > 0 && !generic);
  {  // the history columns: the law's own, or the built-in law's Prony branches (present from the first
     // list built under them; a change of width starts them afresh)
    const int w = generic ? static_cast<int>(law->history_columns().size()) : prony_width;
    if (store.history_width != w || store.law_history.size() != history_size(store.b.size(), w)) {
      store.history_width = w;
      store.law_history.assign(history_size(store.b.size(), w), 0.0);
    }
  }
  if (beta > 0 && record) {  // the damping record takes the room of the list rebuild's scratch
    store.release_scratch();
    listed = PairList{};
  }
  set_damping_record(store, beta > 0 && record);
  contact_index_valid = false;

  const FreeMotion motion = free_motion ? free_motion_step(dt) : FreeMotion{};
  const auto move_range = [&](int from, int to, MovedBounds& m) {
    if (free_motion) move_free(motion, from, to, m.moved2_max, m.bad);
  };
  const auto physics = [&](int from, int to, PairRows& rows, PairTrouble& bad) {
    if (generic)
      beta > 0 ? pair_loop<true, true, true>(from, to, dt, beta, rows, bad)
               : pair_loop<true, true, false>(from, to, dt, beta, rows, bad);
    else if (lane_pair >= 0)
      lane_pair_loop(from, to, dt, beta, rows, bad);
    else if (binder_active)
      beta > 0 ? pair_loop<false, true, true>(from, to, dt, beta, rows, bad)
               : pair_loop<false, true, false>(from, to, dt, beta, rows, bad);
    else
      beta > 0 ? pair_loop<false, false, true>(from, to, dt, beta, rows, bad)
               : pair_loop<false, false, false>(from, to, dt, beta, rows, bad);
  };
  std::vector<PairTrouble> bad;
  std::vector<MovedBounds> moved;
  pair_pass(physics, move_range, bad, moved);
  free_moved = {};
  for (const MovedBounds& m : moved) {
    free_moved.moved2_max = std::max(free_moved.moved2_max, m.moved2_max);
    free_moved.bad = std::max(free_moved.bad, m.bad);
  }

  PairTrouble worst;
  for (const PairTrouble& b : bad) {
    worst.nan = std::min(worst.nan, b.nan);
    if (b.overlap < worst.overlap) worst.overlapping(b.overlap, b.gap);
  }
  if (worst.nan != INT_MAX || worst.overlap != INT_MAX) {
    const bool nan = worst.nan <= worst.overlap;
    const int k = nan ? worst.nan : worst.overlap;
    const int a = static_cast<int>(std::upper_bound(store.first.begin(), store.first.end(), k) - store.first.begin()) - 1;
    const int b = store.b[k];
    const int contact = static_cast<int>(std::count_if(store.flag.begin(), store.flag.begin() + k,
                                                       [](std::uint8_t f) { return (f & kInRange) != 0; }));
    const double gap = worst.gap;
    const std::string what =
        nan ? fmt::format("cycle {}: contact {} (particles {} and {}): force is not finite (NaN or infinite)",
                          s.cycle + 1, contact + 1, a + 1, b + 1)
            : fmt::format("cycle {}: contact {} (particles {} and {}): overlap {:g} exceeds {:g} of the smaller "
                          "radius {:g} (time step too large or stiffness too small?)",
                          s.cycle + 1, contact + 1, a + 1, b + 1, -gap, s.set.overlap_limit,
                          std::min(p.radius[a], p.radius[b]));
    throw NumericalError(what, s.cycle + 1, a, contact);
  }

  if (!stress_due) return;
  double sum[9] = {};
  for (const auto& part : stress_parts)
    for (int i = 0; i < 9; ++i) sum[i] += part[i];
  const double vol = geom().volume();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.stress(i, j) = -sum[3 * i + j] / vol;
}

}  // namespace asbal::dem
