// CONTACT and ASFORD of the flowchart in one pass over the Verlet pairs: a listed pair within
// contact range is a contact this cycle, the contact law updates its history, and its force goes to
// the two particles. Each particle adds its contacts' forces in (a, b) order, and the stress sums
// run per block of particles in block order, so the results do not depend on the thread count.
// Where no particle is fixed (free_motion), the same pass makes the MOTION step of each particle as
// soon as its sums are complete, on the thread whose cache holds it (free_motion.hpp).
#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "dem/asbal_law.hpp"
#include "dem/engine_impl.hpp"
#include "dem/free_motion.hpp"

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
void Engine::Impl::pair_loop(int t, int lo, int hi, double dt, double beta, PairTrouble& bad) {
  PairStore& st = store;
  Particles& p = s.p;
  const ThreadPairs& tp = range_pairs[t];
  PairSums sums(p, st, tp, deferred, t, stress_due ? stress_parts.data() : nullptr);
  const bool signals = t == 0 && range_pairs.size() > 1;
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
  for (int a = lo; a < hi; ++a) {
    if (signals && a == tp.early) deferred.early_rows_done();
    if (a == tp.tail_from && t > 0) deferred.wait_early_rows();
    const Vec3 xa = pos[a], va = vel[a], wa = spin[a];
    const double ra = rad[a];
    const int sa = surf[a], za = size[a];
    for (int k = first[a]; k < first[a + 1]; ++k) {
      const int b = partner[k];
      const Vec3 d = g.min_image(pos[b] - xa);
      ContactGeometry geo;
      geo.distance = std::sqrt(dot3(d, d));
      geo.ra = ra;
      geo.rb = rad[b];
      const double rsum = ra + geo.rb;
      if (!within_contact_range(geo.distance, ra, geo.rb, lmin[sa - 1][surf[b] - 1])) {
        flag[k] = 0;
        continue;
      }
      const double inv = 1.0 / geo.distance;
      geo.normal = d * inv;
      geo.gap = geo.distance - rsum;
      const Vec3& n = geo.normal;
      const Vec3 vrel = RelativeVelocity(rate, vel[b] - va, d, geo.rb * spin[b] + ra * wa, n).vec();
      const double vn = dot3(vrel, n);
      const Vec3 vt = vrel - vn * n;
      const PairConstants& pc = constants[pair_index(sa, surf[b], za, size[b])];

      ContactState cs = st.state(k);
      LawForces r;
      Vec3 fb, tqa, tqb;
      if constexpr (Generic) {
        geo.rel_velocity = vrel;
        const int w = st.history_width;
        double* own_history = w > 0 ? st.law_history.data() + static_cast<long>(k) * w : nullptr;
        if (w > 0 && !(flag[k] & kInRange)) std::fill_n(own_history, w, 0.0);  // a new contact's
        const ContactResult res = w > 0 ? law->update_history(geo, pc, dt, cs, own_history) : law->update(geo, pc, dt, cs);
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
        r = asbal_forces<Binder>(geo, vn, vt, pc, dt, cs);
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
      const bool own = k >= tp.own_from && k < tp.own_to;
      if (stress_due)
        sums.add<true>(own, a, b, fb.x(), fb.y(), fb.z(), tqa.x(), tqa.y(), tqa.z(), tqb.x(), tqb.y(), tqb.z(), rsum, n.x(),
                       n.y(), n.z());
      else
        sums.add<false>(own, a, b, fb.x(), fb.y(), fb.z(), tqa.x(), tqa.y(), tqa.z(), tqb.x(), tqb.y(), tqb.z(), rsum,
                        n.x(), n.y(), n.z());
    }
  }
  if (signals && hi <= tp.early) deferred.early_rows_done();
  sums.finish();
}

void Engine::Impl::contact_forces(double dt) {
  Particles& p = s.p;
  const int np = p.size();
  const bool generic = !direct_law();
  const double beta = stiffness_damping_beta(s.set, dt);
  set_binder_history(store, binder_active && !generic);
  if (generic) {  // the law's own history columns (present from the first list built under it)
    const int w = static_cast<int>(law->history_columns().size());
    if (store.history_width != w || store.law_history.size() != store.b.size() * static_cast<std::size_t>(w)) {
      store.history_width = w;
      store.law_history.assign(store.b.size() * static_cast<std::size_t>(w), 0.0);
    }
  }
  if (beta > 0 && record) {  // the damping record takes the room of the list rebuild's scratch
    store.release_scratch();
    listed = PairList{};
  }
  set_damping_record(store, beta > 0 && record);
  contact_index_valid = false;

  const int nblocks = (np + kBlock - 1) / kBlock;
  const int nt = pair_threads();
  const std::vector<int>& bound = balance.bounds(nt, store.first.data(), np, kBlock, rebuilds);
  stress_parts.assign(nblocks, {});
  deferred.resize(nt);
  range_pairs.resize(nt);
  const int early = bound[1] / 2;  // (thread 0's rows below it have their pairs with the periodic wrap)
  std::vector<PairTrouble> bad(nt);
  std::vector<MovedBounds> moved(nt);
  const FreeMotion motion = free_motion ? free_motion_step(dt) : FreeMotion{};
  const auto move_range = [&](int from, int to, MovedBounds& m) {
    if (free_motion) move_free(motion, from, to, m.moved2_max, m.bad);
  };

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
      if (generic)
        beta > 0 ? pair_loop<true, true, true>(t, lo, hi, dt, beta, bad[t])
                 : pair_loop<true, true, false>(t, lo, hi, dt, beta, bad[t]);
      else if (lane_pair >= 0)
        lane_pair_loop(t, lo, hi, dt, beta, bad[t]);
      else if (binder_active)
        beta > 0 ? pair_loop<false, true, true>(t, lo, hi, dt, beta, bad[t])
                 : pair_loop<false, true, false>(t, lo, hi, dt, beta, bad[t]);
      else
        beta > 0 ? pair_loop<false, false, true>(t, lo, hi, dt, beta, bad[t])
                 : pair_loop<false, false, false>(t, lo, hi, dt, beta, bad[t]);
      // MOTION of the particles whose sums are complete and that no other thread reads (thread 0,
      // which defers nothing, lets the next thread add its deferred contributions first)
      double adding = t == 0 ? deferred.add_own(0, p.force.data(), p.torque.data()) : 0;
      move_range(tp.done_from, tp.done_to, moved[t0]);
      const double waiting = omp_get_wtime();
      if (t > 0) adding = deferred.add_own(t, p.force.data(), p.torque.data());
      // then the rest, complete once this thread's deferred contributions are added
      const double moving = omp_get_wtime();
      move_range(lo, tp.done_from, moved[t0]);
      move_range(tp.done_to, hi, moved[t0]);
      balance.took(t0, waiting - start + adding + omp_get_wtime() - moving);
    }
  }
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
