// The pair loop of forces.cpp for engines whose pair types present share one set of constants,
// without Hertz (the benchmarks, the dissertation's decks, most specimens): the law runs over runs of
// consecutive pairs in the vector units (elastic_lanes.hpp); the sums to particles and stress follow
// in pair order through the pass's PairSums, as in forces.cpp. A test compares the result with the
// general law's.
#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "dem/asbal_law.hpp"
#include "dem/elastic_lanes.hpp"
#include "dem/engine_impl.hpp"
#include "dem/pair_kinematics.hpp"

namespace asbal::dem {

namespace {

// A run's forces and moments to the particles' sums, in pair order: a function of its own, so that
// the loop's code does not change with the law's set-up and redo around it. A pair out of range has
// forces and moments of exactly zero (no aggregate, binder or damping force): its sums change
// nothing, and skipping it would cost a branch the processor cannot guess.
template <bool Stress>
[[gnu::noinline]] void sum_lanes(PairSums& to, bool own, const int* pa, const int* pb, int n,
                                 const ElasticLaneOutput& out) {
  PairSums sums = to;  // (a local: its sums stay in registers)
  for (int i = 0; i < n; ++i)
    sums.add<Stress>(own, pa[i], pb[i], out.fb[0][i], out.fb[1][i], out.fb[2][i], out.ta[0][i], out.ta[1][i],
                     out.ta[2][i], out.tb[0][i], out.tb[1][i], out.tb[2][i], out.ra[i] + out.rb[i], out.n[0][i],
                     out.n[1][i], out.n[2][i]);
  to = sums;
}

}  // namespace

void Engine::Impl::lane_pair_loop(int lo, int hi, double dt, double beta, PairRows& rows, PairTrouble& bad) {
  PairSums sums(s.p, store, rows, deferred);
  PairStore& st = store;
  Particles& p = s.p;
  const PairConstants& pc = constants[lane_pair];
  const bool prony = prony_columns(pc) > 0;  // (then no Burgers element: prepare())
  const bool binder = pc.binder_n.active() || pc.binder_s.active() || prony;
  const bool exact = pc.integration == BinderIntegration::Exact;
  const CellGeom g = geom();
  const double* rate = s.applied_rate.data();
  ElasticLaneInput in{};
  AggregateArrays& h = st.agg;
  in.fn = h.fn.data();
  in.fsx = h.fsx.data();
  in.fsy = h.fsy.data();
  in.fsz = h.fsz.data();
  in.nx = h.nx.data();
  in.ny = h.ny.data();
  in.nz = h.nz.data();
  in.Lx = g.L.x();
  in.Ly = g.L.y();
  in.Lz = g.L.z();
  in.step = g.step;
  in.rate0 = rate[0];
  in.rate1 = rate[1];
  in.rate2 = rate[2];
  in.rate3x2 = 2.0 * rate[3];
  in.kn = pc.kn;
  in.ks_dt = pc.ks * dt;
  in.mu_typeI = pc.mu_p + pc.mu_a;
  in.mu_typeII = pc.mu_a;
  in.lmin = pc.lmin;
  in.dt = dt;
  in.damp = beta > 0;
  in.beta_kn = -beta * pc.kn;
  in.beta_ks = -beta * pc.ks;
  in.tension = pc.binder_tension;
  in.coh_p = pc.coh_p;
  in.coh_a = pc.coh_a;
  if (binder) {
    BinderArrays& w = st.binder;
    in.bfn = w.fn.data();
    in.buk = w.uk.data();
    in.bsx = w.fsx.data();
    in.bsy = w.fsy.data();
    in.bsz = w.fsz.data();
    in.bkx = w.ukx.data();
    in.bky = w.uky.data();
    in.bkz = w.ukz.data();
    in.normal = pc.prepared.step_n;  // (lane_pair is prepared for this dt)
    in.shear = pc.prepared.step_s;
    in.prony = st.law_history.data();
    in.prony_size = static_cast<long>(st.law_history.size());
    in.prony_width = st.history_width;
    in.prony_n = &pc.prepared.prony_n;
    in.prony_s = &pc.prepared.prony_s;
  }
  const auto kernel = !binder ? elastic_lanes
                      : prony ? prony_binder_lanes
                      : exact ? exact_binder_lanes
                              : asbal1995_binder_lanes;
  in.record = record;
  const bool keep_damping = in.damp && record;

  const LaneParticles particles{p.pos.data()->data(), p.vel.data()->data(), p.spin.data()->data(), p.radius.data(),
                                p.size()};
  const int* pa = st.a.data();
  const int* pb = st.b.data();
  std::uint8_t* flag = st.flag.data();

  // The general law for a pair whose normal reversed (as pair_loop<false, Binder, Damp> does it).
  const auto redo = [&](int i, int k, ElasticLaneOutput& out) {
    const int a = pa[k], b = pb[k];
    const Vec3 d = g.min_image(p.pos[b] - p.pos[a]);
    const PairKinematics kin = pair_kinematics(d, std::sqrt(dot3(d, d)), p.radius[a], p.radius[b], rate,
                                               p.vel[b] - p.vel[a], p.radius[b] * p.spin[b] + p.radius[a] * p.spin[a]);
    const ContactGeometry& geo = kin.geo;
    const Vec3& n = geo.normal;
    const double vn = kin.vn;
    const Vec3& vt = kin.vt;
    ContactState cs = st.state(k);
    double* branches = prony ? st.history(k) : nullptr;
    const PairConstants& own =
        lane_factors_vary ? constants[pair_index(p.surf_type[a], p.surf_type[b], p.size_type[a], p.size_type[b])] : pc;
    const LawForces r = binder ? asbal_forces<true>(geo, vn, vt, own, dt, cs, branches, true, kHistoryBlock)
                               : asbal_forces<false>(geo, vn, vt, own, dt, cs);
    h.set_force(k, cs.fn_agg, cs.fs_agg);
    if (binder) st.binder.set(k, {cs.fn_bind, cs.uk_n, cs.fs_bind, cs.uk_s});
    h.set_geometry(k, n, geo.distance);
    out.flag[i] = kInRange | static_cast<int>(r.type) | (r.sliding ? kSliding : 0);
    const PairForces f = pair_forces(r, n, vn, vt, own, beta, geo.ra, geo.rb);
    for (int c = 0; c < 3; ++c) {
      out.fb[c][i] = f.fb[c];
      out.ta[c][i] = f.ta[c];
      out.tb[c][i] = f.tb[c];
      out.extra[c][i] = f.damping[c];
    }
    for (int c = 0; c < 3; ++c) out.n[c][i] = n[c];  // (the stress arm's)
    out.overlap[i] = -geo.gap > s.set.overlap_limit * std::min(geo.ra, geo.rb) ? 1.0 : 0.0;
    out.check[i] = f.fb.x() + f.fb.y() + f.fb.z() + f.ta.x() + f.ta.y() + f.ta.z();
  };

  const int k_lo = st.first[lo], k_hi = st.first[hi];

  ElasticLaneOutput out;
  const bool factors = prony && lane_factors_vary;  // (each lane its pair type's, set by the run)
  if (prony && !factors) {  // (else one set for every lane)
    std::fill(std::begin(out.pf[0]), std::end(out.pf[0]), pc.prony_factor_n);
    std::fill(std::begin(out.pf[1]), std::end(out.pf[1]), pc.prony_factor_s);
  }
  const std::int8_t* size = p.size_type.data();
  for (int k0 = k_lo, n = 0; k0 < k_hi; k0 += n) {
    n = std::min(kLanes - k0 % kLanes, k_hi - k0);  // (whole blocks of the history, or part of one)
    const bool all_own = sums.own(k0, k0 + n);
    gather_lanes(particles, pa + k0, pb + k0, flag + k0, n, std::min(kLanes, k_hi - k0 - n), out);
    if (factors)
      for (int i = 0; i < n; ++i) {
        const int t = (size[pa[k0 + i]] - 1) * kTypes + size[pb[k0 + i]] - 1;
        out.pf[0][i] = lane_prony_factor[0][t];
        out.pf[1][i] = lane_prony_factor[1][t];
      }
    kernel(in, s.set.overlap_limit, k0, n, out);
    if (record)  // only the outputs read the distance (a redone pair's is the redo's)
      for (int i = 0; i < n; ++i) h.distance[k0 + i] = out.dist[i];
    if (out.any_redo != 0)
      for (int i = 0; i < n; ++i)
        if (out.redo[i] != 0) redo(i, k0 + i, out);
    if (out.trouble != 0 || out.any_redo != 0)
      for (int i = 0; i < n; ++i) {
        if (out.flag[i] == 0) continue;
        if (out.overlap[i] != 0) {  // (the gap as the message gives it: these particles have not moved yet)
          const int k = k0 + i, a = pa[k], b = pb[k];
          bad.overlapping(k, g.min_image(p.pos[b] - p.pos[a]).norm() - (p.radius[a] + p.radius[b]));
        }
        if (!std::isfinite(out.check[i])) bad.nan = std::min(bad.nan, k0 + i);
      }
    for (int i = 0; i < n; ++i) flag[k0 + i] = static_cast<std::uint8_t>(out.flag[i]);
    if (keep_damping)
      for (int i = 0; i < n; ++i)
        if ((flag[k0 + i] & kTypeMask) == static_cast<int>(ContactType::TypeI))
          st.damping[k0 + i] = Vec3(out.extra[0][i], out.extra[1][i], out.extra[2][i]);
    if (stress_due)
      sum_lanes<true>(sums, all_own, pa + k0, pb + k0, n, out);
    else
      sum_lanes<false>(sums, all_own, pa + k0, pb + k0, n, out);
  }
  rows = sums.rows();
}

}  // namespace asbal::dem
