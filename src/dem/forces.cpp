// CONTACT and ASFORD of the flowchart in one pass over the Verlet pairs: a listed pair within
// contact range is a contact this cycle, the contact law updates its history, and its force goes to
// the two particles. Each particle adds its contacts' forces in (a, b) order, and the stress sums
// run per block of particles in block order, so the results do not depend on the thread count.
#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "dem/asbal_law.hpp"
#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

constexpr int kBlock = 128;  // particles a per stress partial sum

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

// Particles [lo, hi) of one thread. A particle whose first listed partner lies below lo gets its
// sums from an earlier thread first: its contributions here are deferred.
}  // namespace

template <bool Generic, bool Binder, bool Damp>
void Engine::Impl::pair_loop(int t, int lo, int hi, double dt, double beta, PairTrouble& bad) {
  PairStore& st = store;
  Particles& p = s.p;
  std::vector<Deferred>& later = deferred[t];
  std::array<double, 9>* stress = stress_parts.data();
  const CellGeom g = geom();
  const double* rate = s.applied_rate.data();
  const double limit = s.set.overlap_limit;
  const Vec3* pos = p.pos.data();
  const Vec3* vel = p.vel.data();
  const Vec3* spin = p.spin.data();
  const double* rad = p.radius.data();
  const std::int8_t* surf = p.surf_type.data();
  const std::int8_t* size = p.size_type.data();
  Vec3* force = p.force.data();
  Vec3* torque = p.torque.data();
  const int* first = st.first.data();
  const int* bfirst = st.bfirst.data();
  double sum[9] = {};
  for (int a = lo; a < hi; ++a) {
    if (a % kBlock == 0 && a > lo) {
      std::copy(sum, sum + 9, stress[a / kBlock - 1].begin());
      std::fill(sum, sum + 9, 0.0);
    }
    const bool own = bfirst[a] >= lo;
    Vec3 fa = force[a], ta = torque[a];
    const Vec3 xa = pos[a];
    const double ra = rad[a];
    for (int k = first[a]; k < first[a + 1]; ++k) {
      const int b = st.b[k];
      const Vec3 d = g.min_image(pos[b] - xa);
      ContactGeometry geo;
      geo.distance = d.norm();
      geo.ra = ra;
      geo.rb = rad[b];
      if (!within_contact_range(geo.distance, ra, geo.rb, lmin[surf[a] - 1][surf[b] - 1])) {
        st.flag[k] = 0;
        continue;
      }
      geo.normal = d / geo.distance;
      geo.gap = geo.distance - (geo.ra + geo.rb);
      const Vec3& n = geo.normal;
      geo.rel_velocity = (vel[b] + affine_velocity(rate, d) - spin[b].cross(geo.rb * n)) -
                         (vel[a] + spin[a].cross(geo.ra * n));
      const PairConstants& pc = constants[pair_index(surf[a], surf[b], size[a], size[b])];
      ContactState cs = st.state(k);
      const ContactResult r = Generic ? law->update(geo, pc, dt, cs) : asbal_law<Binder>(geo, pc, dt, cs);
      st.set_state(k, cs);
      st.agg[k].normal = n;
      st.agg[k].distance = geo.distance;
      st.flag[k] = static_cast<std::uint8_t>(kInRange | static_cast<int>(r.type) | (r.sliding ? kSliding : 0));
      Vec3 fb = r.force_on_b, tqa = r.torque_a, tqb = r.torque_b;
      if (Damp && r.type == ContactType::TypeI) {
        const double vn = geo.rel_velocity.dot(n);
        const Vec3 vt = geo.rel_velocity - vn * n;
        const Vec3 fdt = -beta * pc.ks * vt;
        const Vec3 extra = -beta * pc.kn * vn * n + fdt;
        fb += extra;
        tqa += geo.ra * fdt.cross(n);
        tqb += geo.rb * fdt.cross(n);
        st.damping[k] = extra;
      }
      if constexpr (Generic) st.law_out[k] = {r.fn, r.fs, fb};
      if (-geo.gap > limit * std::min(geo.ra, geo.rb)) bad.overlap = std::min(bad.overlap, k);
      if (!std::isfinite(fb.squaredNorm() + tqa.squaredNorm() + tqb.squaredNorm())) bad.nan = std::min(bad.nan, k);
      const Vec3 arm = (geo.ra + geo.rb) * n;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) sum[3 * i + j] += fb[i] * arm[j];
      if (own) {
        fa -= fb;
        ta += tqa;
      } else {
        later.push_back({a, -fb, tqa});
      }
      if (bfirst[b] >= lo) {
        force[b] += fb;
        torque[b] += tqb;
      } else {
        later.push_back({b, fb, tqb});
      }
    }
    if (own) {
      force[a] = fa;
      torque[a] = ta;
    }
  }
  if (hi > lo) std::copy(sum, sum + 9, stress[(hi - 1) / kBlock].begin());
}

void Engine::Impl::contact_forces(double dt) {
  Particles& p = s.p;
  const int np = p.size();
  const bool generic = !direct_law();
  const double beta = stiffness_damping_beta(s.set, dt);
  set_binder_history(store, binder_active && !generic);
  set_damping_record(store, beta > 0);
  contact_index_valid = false;

  // Threads take whole blocks, balanced by their number of listed pairs.
  const int nblocks = (np + kBlock - 1) / kBlock;
  const int nt = std::max(1, std::min(threads, nblocks));
  std::vector<int> bound(nt + 1, np);
  bound[0] = 0;
  for (int t = 1, blk = 0; t < nt; ++t) {
    const long want = static_cast<long>(store.size()) * t / nt;
    while (blk < nblocks && store.first[std::min(np, blk * kBlock)] < want) ++blk;
    bound[t] = std::max(bound[t - 1], std::min(np, blk * kBlock));
  }
  stress_parts.assign(nblocks, {});
  deferred.resize(nt);
  std::vector<PairTrouble> bad(nt);

#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
#pragma omp for schedule(static)
    for (int i = 0; i < np; ++i) {
      p.force[i].setZero();
      p.torque[i].setZero();
    }
    deferred[t].clear();
    const int lo = bound[t], hi = bound[t + 1];
    if (generic)
      beta > 0 ? pair_loop<true, true, true>(t, lo, hi, dt, beta, bad[t])
               : pair_loop<true, true, false>(t, lo, hi, dt, beta, bad[t]);
    else if (binder_active)
      beta > 0 ? pair_loop<false, true, true>(t, lo, hi, dt, beta, bad[t])
               : pair_loop<false, true, false>(t, lo, hi, dt, beta, bad[t]);
    else
      beta > 0 ? pair_loop<false, false, true>(t, lo, hi, dt, beta, bad[t])
               : pair_loop<false, false, false>(t, lo, hi, dt, beta, bad[t]);
  }
  for (int t = 1; t < nt; ++t)
    for (const Deferred& e : deferred[t]) {
      p.force[e.particle] += e.force;
      p.torque[e.particle] += e.torque;
    }

  PairTrouble worst;
  for (const PairTrouble& b : bad) {
    worst.nan = std::min(worst.nan, b.nan);
    worst.overlap = std::min(worst.overlap, b.overlap);
  }
  if (worst.nan != INT_MAX || worst.overlap != INT_MAX) {
    const bool nan = worst.nan <= worst.overlap;
    const int k = nan ? worst.nan : worst.overlap;
    const int a = static_cast<int>(std::upper_bound(store.first.begin(), store.first.end(), k) - store.first.begin()) - 1;
    const int b = store.b[k];
    const int contact = static_cast<int>(std::count_if(store.flag.begin(), store.flag.begin() + k,
                                                       [](std::uint8_t f) { return (f & kInRange) != 0; }));
    const double gap = store.agg[k].distance - (p.radius[a] + p.radius[b]);
    const std::string what =
        nan ? fmt::format("cycle {}: contact {} (particles {} and {}): force is not finite (NaN or infinite)",
                          s.cycle + 1, contact + 1, a + 1, b + 1)
            : fmt::format("cycle {}: contact {} (particles {} and {}): overlap {:g} exceeds {:g} of the smaller "
                          "radius {:g} (time step too large or stiffness too small?)",
                          s.cycle + 1, contact + 1, a + 1, b + 1, -gap, s.set.overlap_limit,
                          std::min(p.radius[a], p.radius[b]));
    throw NumericalError(what, s.cycle + 1, a, contact);
  }

  double sum[9] = {};
  for (const auto& part : stress_parts)
    for (int i = 0; i < 9; ++i) sum[i] += part[i];
  const double vol = geom().volume();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.stress(i, j) = -sum[3 * i + j] / vol;
}

}  // namespace asbal::dem
