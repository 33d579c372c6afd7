// CONTACT and ASFORD of the flowchart: find the contacts (keeping the history of those that
// last), apply the contact law to each in parallel, then sum to the particles in contact order.
#include <omp.h>

#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

void resize_contacts(Contacts& c, std::size_t n) {
  c.a.resize(n);
  c.b.resize(n);
  c.state.resize(n);
  c.normal.resize(n);
  c.branch.resize(n);
  c.gap.resize(n);
  c.fn.resize(n);
  c.fs.resize(n);
  c.force_on_b.resize(n);
  c.torque_a.resize(n);
  c.torque_b.resize(n);
  c.type.resize(n);
  c.sliding.resize(n);
}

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

void Engine::Impl::build_neighbours() {
  const CellGeom g = geom();
  const double range = contact_range(s.p, lmin);
  double rmax = 0;
  for (double r : s.p.radius) rmax = std::max(rmax, r);
  // skin: a fifth of the largest radius, less if the cell is small (the range + skin must stay below L/2)
  skin = std::min(0.2 * rmax, 0.999 * (0.5 * g.L.minCoeff() - range));
  if (!(skin > 0)) skin = 0;
  find_contact_pairs(s.p, lmin, g, threads, grid, neighbours, skin);
  list_range = range + skin;
  neighbours_valid = true;
  moved_bound = 0;
  strain_bound = 0;
  ++rebuilds;
}

void Engine::Impl::update_contacts() {
  if (!neighbours_valid || 2 * moved_bound + strain_bound * list_range >= skin) build_neighbours();
  const CellGeom g = geom();
  const Particles& p = s.p;
  const int nn = static_cast<int>(neighbours.size());
  const int nt = std::max(1, threads);
  parts.resize(nt);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int T = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long>(nn) * t / T);
    const int hi = static_cast<int>(static_cast<long>(nn) * (t + 1) / T);
    PairList& mine = parts[t];
    mine.a.clear();
    mine.b.clear();
    const int* na = neighbours.a.data();
    const int* nb = neighbours.b.data();
    const Vec3* pos = p.pos.data();
    const double* rad = p.radius.data();
    const std::int8_t* st = p.surf_type.data();
    for (int k = lo; k < hi; ++k) {
      const int a = na[k], b = nb[k];
      const Vec3 d = g.min_image(pos[b] - pos[a]);
      if (within_contact_range(d.norm(), rad[a], rad[b], lmin[st[a] - 1][st[b] - 1])) {
        mine.a.push_back(a);
        mine.b.push_back(b);
      }
    }
  }
  const Contacts& old = s.c;
  if (nt == 1) {
    if (parts[0].a == old.a && parts[0].b == old.b && incidence_valid) return;  // same contacts: states stay
    std::swap(pairs, parts[0]);
  } else {
    pairs.a.clear();
    pairs.b.clear();
    for (const PairList& q : parts) {
      pairs.a.insert(pairs.a.end(), q.a.begin(), q.a.end());
      pairs.b.insert(pairs.b.end(), q.b.begin(), q.b.end());
    }
    if (pairs.a == old.a && pairs.b == old.b && incidence_valid) return;
  }
  resize_contacts(next, pairs.size());
  std::size_t j = 0;
  const std::size_t nold = old.a.size();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const int a = pairs.a[i], b = pairs.b[i];
    while (j < nold && (old.a[j] < a || (old.a[j] == a && old.b[j] < b))) ++j;
    next.a[i] = a;
    next.b[i] = b;
    const bool kept = j < nold && old.a[j] == a && old.b[j] == b;
    next.state[i] = kept ? old.state[j] : ContactState{};
  }
  std::swap(s.c, next);
  build_incidence();
}

void Engine::Impl::build_incidence() {
  const Contacts& c = s.c;
  const int np = s.p.size(), nc = c.size();
  incidence_start.assign(np + 1, 0);
  for (int k = 0; k < nc; ++k) {
    ++incidence_start[c.a[k] + 1];
    ++incidence_start[c.b[k] + 1];
  }
  for (int i = 0; i < np; ++i) incidence_start[i + 1] += incidence_start[i];
  incidence.resize(2 * static_cast<std::size_t>(nc));
  std::vector<int> fill(incidence_start.begin(), incidence_start.end() - 1);
  for (int k = 0; k < nc; ++k) {  // ascending k: each particle's list is in contact order
    incidence[fill[c.a[k]]++] = 2 * k;
    incidence[fill[c.b[k]]++] = 2 * k + 1;
  }
  incidence_valid = true;
}

void Engine::Impl::compute_forces(double dt) {
  Contacts& c = s.c;
  Particles& p = s.p;
  const CellGeom g = geom();
  const int nc = c.size();
  const double* rate = s.applied_rate.data();
  const Settings& st = s.set;
  const double beta = stiffness_damping_beta(st, dt);
  const bool direct = st.law_name == "asbal" && law->name() == "asbal";
  const ContactLaw& lw = *law;
  int bad_overlap = INT_MAX, bad_nan = INT_MAX;

#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : bad_overlap, bad_nan)
  for (int k = 0; k < nc; ++k) {
    const int a = c.a[k], b = c.b[k];
    const Vec3 d = g.min_image(p.pos[b] - p.pos[a]);
    ContactGeometry geo;
    geo.distance = d.norm();
    geo.normal = d / geo.distance;
    geo.ra = p.radius[a];
    geo.rb = p.radius[b];
    geo.gap = geo.distance - (geo.ra + geo.rb);
    const Vec3& n = geo.normal;
    geo.rel_velocity = (p.vel[b] + affine_velocity(rate, d) - p.spin[b].cross(geo.rb * n)) -
                       (p.vel[a] + p.spin[a].cross(geo.ra * n));
    const PairConstants& pc = constants[pair_index(p.surf_type[a], p.surf_type[b], p.size_type[a], p.size_type[b])];
    const ContactResult r = direct ? asbal_update(geo, pc, dt, c.state[k]) : lw.update(geo, pc, dt, c.state[k]);
    Vec3 fb = r.force_on_b, ta = r.torque_a, tb = r.torque_b;
    if (beta > 0 && r.type == ContactType::TypeI) {
      const double vn = geo.rel_velocity.dot(n);
      const Vec3 vt = geo.rel_velocity - vn * n;
      const Vec3 fdt = -beta * pc.ks * vt;
      fb += -beta * pc.kn * vn * n + fdt;
      ta += geo.ra * fdt.cross(n);
      tb += geo.rb * fdt.cross(n);
    }
    c.normal[k] = n;
    c.branch[k] = d;
    c.gap[k] = geo.gap;
    c.fn[k] = r.fn;
    c.fs[k] = r.fs;
    c.force_on_b[k] = fb;
    c.torque_a[k] = ta;
    c.torque_b[k] = tb;
    c.type[k] = static_cast<std::int8_t>(r.type);
    c.sliding[k] = r.sliding ? 1 : 0;
    if (-geo.gap > st.overlap_limit * std::min(geo.ra, geo.rb)) bad_overlap = std::min(bad_overlap, k);
    if (!std::isfinite(fb.squaredNorm() + ta.squaredNorm() + tb.squaredNorm()))
      bad_nan = std::min(bad_nan, k);
  }
  if (bad_nan != INT_MAX || bad_overlap != INT_MAX) {
    const bool nan = bad_nan <= bad_overlap;
    const int k = nan ? bad_nan : bad_overlap;
    const int a = c.a[k], b = c.b[k];
    const std::string what =
        nan ? fmt::format("cycle {}: contact {} (particles {} and {}): force is not finite (NaN or infinite)",
                          s.cycle + 1, k + 1, a + 1, b + 1)
            : fmt::format("cycle {}: contact {} (particles {} and {}): overlap {:g} exceeds {:g} of the smaller "
                          "radius {:g} (time step too large or stiffness too small?)",
                          s.cycle + 1, k + 1, a + 1, b + 1, -c.gap[k], st.overlap_limit,
                          std::min(p.radius[a], p.radius[b]));
    throw NumericalError(what, s.cycle + 1, a, k);
  }

  const int np = p.size();
  if (!incidence_valid || static_cast<int>(incidence_start.size()) != np + 1) build_incidence();
  {
    const int* start = incidence_start.data();
    const int* inc = incidence.data();
    const Vec3* fb = c.force_on_b.data();
    const Vec3* ta = c.torque_a.data();
    const Vec3* tb = c.torque_b.data();
    Vec3* force = p.force.data();
    Vec3* torque = p.torque.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int i = 0; i < np; ++i) {  // the additions of a serial loop over the contacts, in its order
      Vec3 f = Vec3::Zero(), t = Vec3::Zero();
      for (int q = start[i]; q < start[i + 1]; ++q) {
        const int e = inc[q], k = e >> 1;
        const bool on_b = e & 1;
        f += (on_b ? 1.0 : -1.0) * fb[k];  // ±1·x and f + (−x) are exact: the same as f − x
        t += (on_b ? tb : ta)[k];
      }
      force[i] = f;
      torque[i] = t;
    }
  }
  double sum[3][3] = {};
  const Vec3* fb = c.force_on_b.data();
  const Vec3* nrm = c.normal.data();
  const int* ca = c.a.data();
  const int* cb = c.b.data();
  const double* rad = p.radius.data();
  for (int k = 0; k < nc; ++k) {  // fixed order: the sum does not depend on the threads
    const Vec3& f = fb[k];
    const Vec3 arm = (rad[ca[k]] + rad[cb[k]]) * nrm[k];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) sum[i][j] += f[i] * arm[j];
  }
  const double vol = g.volume();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.stress(i, j) = -sum[i][j] / vol;
}

}  // namespace asbal::dem
