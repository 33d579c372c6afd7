// The pair loop of forces.cpp for engines whose pair types present share one set of constants,
// without Hertz (the benchmarks, the dissertation's decks, most specimens): the law runs over runs of
// consecutive pairs in the vector units (elastic_lanes.hpp); the sums to particles and stress follow
// in pair order, as in forces.cpp. A test compares the result with the general law's.
#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "dem/asbal_law.hpp"
#include "dem/elastic_lanes.hpp"
#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

LaneBinderStep lane_step(const BinderConstants& b, const std::optional<rheology::BurgersPropagator>& exact,
                         double inc) {
  LaneBinderStep e;
  if (!b.active()) return e;
  e.active = 1;
  e.inc = inc;
  if (exact) {
    std::copy(exact->phi(), exact->phi() + 4, e.phi);
    e.s_ss = exact->steady_stress();
    e.k_ss = exact->steady_kelvin();
  }
  return e;
}

}  // namespace

void Engine::Impl::lane_pair_loop(int t, int lo, int hi, double dt, double beta, PairTrouble& bad) {
  PairStore& st = store;
  Particles& p = s.p;
  const PairConstants& pc = constants[lane_pair];
  const bool binder = pc.binder_n.active() || pc.binder_s.active();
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
    in.normal = lane_step(pc.binder_n, pc.prepared.exact_n, pc.prepared.inc1995_n);
    in.shear = lane_step(pc.binder_s, pc.prepared.exact_s, pc.prepared.inc1995_s);
  }
  const auto kernel = !binder ? elastic_lanes : exact ? exact_binder_lanes : asbal1995_binder_lanes;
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
    ContactGeometry geo;
    geo.distance = std::sqrt(dot3(d, d));
    geo.ra = p.radius[a];
    geo.rb = p.radius[b];
    geo.normal = d * (1.0 / geo.distance);
    geo.gap = geo.distance - (geo.ra + geo.rb);
    const Vec3& n = geo.normal;
    const Vec3 vrel = (p.vel[b] - p.vel[a]) + affine_velocity(rate, d) - (geo.rb * p.spin[b] + geo.ra * p.spin[a]).cross(n);
    const double vn = dot3(vrel, n);
    const Vec3 vt = vrel - vn * n;
    ContactState cs = st.state(k);
    const LawForces r = binder ? asbal_forces<true>(geo, vn, vt, pc, dt, cs) : asbal_forces<false>(geo, vn, vt, pc, dt, cs);
    h.set_force(k, cs.fn_agg, cs.fs_agg);
    if (binder) st.binder.set(k, {cs.fn_bind, cs.uk_n, cs.fs_bind, cs.uk_s});
    h.set_geometry(k, n, geo.distance);
    out.flag[i] = kInRange | static_cast<int>(r.type) | (r.sliding ? kSliding : 0);
    const PairForces f = pair_forces(r, n, vn, vt, pc, beta, geo.ra, geo.rb);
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

  // The sums as PairSums does them (the stress in locals).
  double* force = p.force.data()->data();
  double* torque = p.torque.data()->data();
  const int* bfirst = st.bfirst.data();
  const ThreadPairs& own = range_pairs[t];
  const int k_lo = st.first[lo], k_hi = st.first[hi];
  int block = -1;
  double sxx[3] = {}, syy[3] = {}, szz[3] = {};  // rows of the block's stress sum
  const auto store_stress = [&] {
    std::array<double, 9>& part = stress_parts[block];
    for (int j = 0; j < 3; ++j) {
      part[j] = sxx[j], part[3 + j] = syy[j], part[6 + j] = szz[j];
      sxx[j] = syy[j] = szz[j] = 0;
    }
  };

  // thread 0 signals before its first run past row `early`; the others wait before the first run
  // with a pair of row tail_from (thread_pairs.hpp)
  int signal_at = t == 0 && range_pairs.size() > 1 ? st.first[own.early] : INT_MAX;
  int wait_at = t > 0 && own.tail_from < hi ? st.first[own.tail_from] : INT_MAX;

  ElasticLaneOutput out;
  for (int k0 = k_lo; k0 < k_hi; k0 += kLanes) {
    const int n = std::min(kLanes, k_hi - k0);
    if (k0 >= signal_at) {
      deferred.early_rows_done();
      signal_at = INT_MAX;
    }
    if (k0 + n > wait_at) {
      deferred.wait_early_rows();
      wait_at = INT_MAX;
    }
    const bool all_own = k0 >= own.own_from && k0 + n <= own.own_to;
    gather_lanes(particles, pa + k0, pb + k0, flag + k0, n, std::min(kLanes, k_hi - k0 - n), out);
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
    // A pair out of range has forces and moments of exactly zero (no aggregate, binder or damping
    // force): its sums change nothing, and skipping it would cost a branch the processor cannot guess.
    for (int i = 0; i < n; ++i) {
      const int k = k0 + i;
      const long a = pa[k];
      const double fbx = out.fb[0][i], fby = out.fb[1][i], fbz = out.fb[2][i];
      if (stress_due) {
        if (a / kBlock != block) {
          if (block >= 0) store_stress();
          block = static_cast<int>(a / kBlock);
        }
        const double rsum = out.ra[i] + out.rb[i];  // the arm (Ra + Rb) n
        const double arm[3] = {rsum * out.n[0][i], rsum * out.n[1][i], rsum * out.n[2][i]};
        for (int j = 0; j < 3; ++j) {
          sxx[j] += fbx * arm[j];
          syy[j] += fby * arm[j];
          szz[j] += fbz * arm[j];
        }
      }
      // a's sum: its contributions as b came first (from pairs of lower a), then its own in order
      if (all_own || own.begun_here(static_cast<int>(a), bfirst)) {
        force[3 * a] -= fbx, force[3 * a + 1] -= fby, force[3 * a + 2] -= fbz;
        torque[3 * a] += out.ta[0][i], torque[3 * a + 1] += out.ta[1][i], torque[3 * a + 2] += out.ta[2][i];
      } else {
        deferred.push(t, {static_cast<int>(a), -Vec3(fbx, fby, fbz), Vec3(out.ta[0][i], out.ta[1][i], out.ta[2][i])});
      }
      const long b = pb[k];
      if (all_own || own.begun_here(static_cast<int>(b), bfirst)) {
        force[3 * b] += fbx, force[3 * b + 1] += fby, force[3 * b + 2] += fbz;
        torque[3 * b] += out.tb[0][i], torque[3 * b + 1] += out.tb[1][i], torque[3 * b + 2] += out.tb[2][i];
      } else {
        deferred.push(t, {static_cast<int>(b), Vec3(fbx, fby, fbz), Vec3(out.tb[0][i], out.tb[1][i], out.tb[2][i])});
      }
    }
  }
  if (signal_at != INT_MAX) deferred.early_rows_done();
  if (wait_at != INT_MAX) deferred.wait_early_rows();  // (a tail without pairs of its own: before its motion)
  if (stress_due && block >= 0) store_stress();
}

}  // namespace asbal::dem
