// The pair loop of forces.cpp for the commonest engine, dry aggregate: the linear spring with
// friction and no binder, Hertz or cohesion, with the same constants for every pair present. The
// law runs over runs of consecutive pairs in the vector units (elastic_lanes), the sums in pair
// order here; a test compares the result bitwise with the general law.
#include <algorithm>
#include <cmath>

#include "dem/elastic_lanes.hpp"
#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::elastic_pair_loop(int t, int lo, int hi, double dt, double beta, PairTrouble& bad) {
  PairStore& st = store;
  Particles& p = s.p;
  const PairConstants& pc = constants[elastic_pair];
  PairSums sums(p, st, lo, deferred[t], stress_parts.data());
  const CellGeom g = geom();
  ElasticLaneInput in{};
  AggregateArrays& h = st.agg;
  in.fn = h.fn.data();
  in.fsx = h.fsx.data();
  in.fsy = h.fsy.data();
  in.fsz = h.fsz.data();
  in.nx = h.nx.data();
  in.ny = h.ny.data();
  in.nz = h.nz.data();
  in.distance = h.distance.data();
  in.Lx = g.L.x();
  in.Ly = g.L.y();
  in.Lz = g.L.z();
  in.step = g.step;
  in.rate0 = s.applied_rate[0];
  in.rate1 = s.applied_rate[1];
  in.rate2 = s.applied_rate[2];
  in.rate3x2 = 2.0 * s.applied_rate[3];
  in.kn = pc.kn;
  in.ks_dt = pc.ks * dt;
  in.mu_typeI = pc.mu_p + pc.mu_a;
  in.mu_typeII = pc.mu_a;
  in.lmin = pc.lmin;
  in.dt = dt;
  in.damp = beta > 0;
  in.beta_kn = -beta * pc.kn;
  in.beta_ks = -beta * pc.ks;

  ElasticLaneOutput out;
  const int k_end = st.first[hi];
  int current = -1;
  for (int k0 = st.first[lo]; k0 < k_end; k0 += kLanes) {
    const int n = std::min(kLanes, k_end - k0);
    for (int i = 0; i < n; ++i) {
      const int k = k0 + i, a = st.a[k], b = st.b[k];
      const int was = st.flag[k];
      out.last[i] = (was & kInRange) ? (was & kTypeMask) : 0;
      const double ra = p.radius[a], rb = p.radius[b];
      out.ra[i] = ra;
      out.rb[i] = rb;
      for (int c = 0; c < 3; ++c) {
        out.d[c][i] = p.pos[b][c] - p.pos[a][c];
        out.dv[c][i] = p.vel[b][c] - p.vel[a][c];
        out.u[c][i] = rb * p.spin[b][c] + ra * p.spin[a][c];
      }
    }
    elastic_lanes(in, s.set.overlap_limit, k0, n, out);
    for (int i = 0; i < n; ++i) {
      const int k = k0 + i;
      const int f = static_cast<int>(out.flag[i]);
      st.flag[k] = static_cast<std::uint8_t>(f);
      if (!(f & kInRange)) continue;
      const int a = st.a[k];
      if (a != current) {
        if (current >= 0) sums.end();
        sums.begin(a);
        current = a;
      }
      if (in.damp && (f & kTypeMask) == static_cast<int>(ContactType::TypeI))
        st.damping[k] = Vec3(out.extra[0][i], out.extra[1][i], out.extra[2][i]);
      if (out.overlap[i] != 0) bad.overlap = std::min(bad.overlap, k);
      if (!std::isfinite(out.check[i])) bad.nan = std::min(bad.nan, k);
      sums.add(st.b[k], Vec3(out.fb[0][i], out.fb[1][i], out.fb[2][i]), Vec3(out.ta[0][i], out.ta[1][i], out.ta[2][i]),
               Vec3(out.tb[0][i], out.tb[1][i], out.tb[2][i]), Vec3(out.arm[0][i], out.arm[1][i], out.arm[2][i]));
    }
  }
  if (current >= 0) sums.end();
  sums.finish();
}

}  // namespace asbal::dem
