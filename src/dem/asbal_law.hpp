// The ASBAL compound law as an inline template, so that the engine's pair loops and asbal_update()
// run the same code: Binder = false leaves out the binder elements (for an engine in which no pair
// type has an active binder; the result is the same as with inactive binder constants). Its pieces
// are in law/ (turn, aggregate spring, binder element, no tension, Mohr–Coulomb, stiffness damping,
// pair forces), which the vector lanes (elastic_lanes.cpp) are built from too. Conventions in
// contact_law.hpp, the law in docs/contact-law.md.
#pragma once

#include <cmath>

#include "dem/contact_law.hpp"
#include "dem/law/aggregate_spring.hpp"
#include "dem/law/binder_element.hpp"
#include "dem/law/mohr_coulomb.hpp"
#include "dem/law/no_tension.hpp"
#include "dem/law/pair_forces.hpp"
#include "dem/law/stiffness_damping.hpp"
#include "dem/law/turn.hpp"

namespace asbal::dem {
namespace law_detail {

// The history vectors turned from the last normal o to n (projected where n reversed).
inline void turn_history(const Vec3& o, const Vec3& n, Vec3* const* v, int count) {
  const law::Turn turn(o.x(), o.y(), o.z(), n.x(), n.y(), n.z());
  const bool flipped = law::Turn::flipped(o.x(), o.y(), o.z(), n.x(), n.y(), n.z());
  for (int i = 0; i < count; ++i) {
    Vec3& x = *v[i];
    if (flipped)
      turn.project(x.x(), x.y(), x.z());
    else
      turn.apply(x.x(), x.y(), x.z());
  }
}

// The binder step of one direction: prepare()'s when it was made for this dt and these constants.
inline const law::BinderStep& step_for(const BinderConstants& b, const BinderConstants& prepared_for,
                                       const law::BinderStep& prepared, const PairConstants& c, double dt,
                                       law::BinderStep& scratch) {
  if (c.prepared.dt == dt && prepared_for == b) return prepared;
  scratch = binder_step(b, c.integration, dt);
  return scratch;
}

inline void binder_advance(const PairConstants& c, const law::BinderStep& e, double v, double& f, double& k) {
  if (c.integration == BinderIntegration::Exact)
    law::binder_advance<true>(e, v, f, k);
  else
    law::binder_advance<false>(e, v, f, k);
}

inline void clear_forces(ContactState& s) {
  s.fn_agg = 0;
  s.fs_agg.setZero();
  s.fn_bind = 0;
  s.uk_n = 0;
  s.fs_bind.setZero();
  s.uk_s.setZero();
}

}  // namespace law_detail

// What the law decides for a contact; the caller turns it into forces and moments.
struct LawForces {
  ContactType type = ContactType::None;
  double fn = 0;           // total normal force, compression positive
  Vec3 fs = Vec3::Zero();  // total shear force on b
  bool sliding = false;
};

// The law for relative velocity v_rel = vn·n + vt (vt tangent), as asbal_update() states it.
template <bool Binder>
inline LawForces asbal_forces(const ContactGeometry& g, double vn, const Vec3& vt, const PairConstants& c, double dt,
                              ContactState& s) noexcept {
  using namespace law_detail;
  LawForces r;
  if (g.gap > c.lmin) {
    s = ContactState{};
    return r;
  }
  r.type = g.gap <= 0 ? ContactType::TypeI : ContactType::TypeII;
  const Vec3& n = g.normal;

  if (s.last_type != ContactType::None &&
      law::normal_moved(s.last_normal.x(), s.last_normal.y(), s.last_normal.z(), n.x(), n.y(), n.z())) {
    Vec3* history[] = {&s.fs_agg, &s.fs_bind, &s.uk_s};  // (a zero vector stays zero, up to its signs)
    turn_history(s.last_normal, n, history, Binder ? 3 : 1);
  }
  s.last_normal = n;
  const ContactType prev = s.last_type;
  s.last_type = r.type;

  // Aggregate spring: Type I only (the aggregates do not touch in Type II, so its forces are dropped).
  if (r.type == ContactType::TypeI) {
    double ks_dt = 0;
    if (c.hertz.enabled) {
      const double delta = -g.gap;
      const law::HertzStar h = law::hertz_star(c.hertz);
      const double a = law::hertz_radius(g.ra, g.rb, delta);
      s.fn_agg = law::hertz_normal(h, a, delta);
      ks_dt = law::hertz_shear_dt(h, a, dt);
    } else {
      s.fn_agg = law::linear_normal(s.fn_agg, prev == ContactType::TypeI, c.kn, vn, dt, g.gap);
      ks_dt = c.ks * dt;
    }
    for (int i = 0; i < 3; ++i) s.fs_agg[i] = law::shear_increment(s.fs_agg[i], ks_dt, vt[i]);
    if (law::aggregate_cut(s.fn_agg)) {  // only reachable by the incremental spring's drift
      s.fn_agg = 0;
      s.fs_agg.setZero();
    }
  } else {
    s.fn_agg = 0;
    s.fs_agg.setZero();
  }

  // Binder, in every case (ASFORD's Type II branch also rotates and uses the spin part here).
  if constexpr (Binder) {
    law::BinderStep scratch;
    const law::BinderStep& en = step_for(c.binder_n, c.prepared.n, c.prepared.step_n, c, dt, scratch);
    binder_advance(c, en, vn, s.fn_bind, s.uk_n);
    const law::BinderStep& es = step_for(c.binder_s, c.prepared.s, c.prepared.step_s, c, dt, scratch);
    for (int i = 0; i < 3; ++i) binder_advance(c, es, vt[i], s.fs_bind[i], s.uk_s[i]);
    r.fn = s.fn_agg + s.fn_bind;
  } else {
    r.fn = s.fn_agg;
  }
  if (law::tension_cut(r.fn, c.binder_tension ? 0.0 : 1.0)) {
    clear_forces(s);
    r.fn = 0;
    return r;
  }

  Vec3 fs = Binder ? Vec3(s.fs_agg + s.fs_bind) : s.fs_agg;
  const law::Friction friction{c.mu_p + c.mu_a, c.mu_a, c.coh_p, c.coh_a};
  const double type_i = r.type == ContactType::TypeI ? 1.0 : 0.0;
  const law::Slip slip(law::shear_limit(friction, type_i, r.fn, g.ra, g.rb, g.distance, c.lmin), dot3(fs, fs));
  if (slip.drop != 0) {
    r.sliding = slip.sliding(r.fn, 1.0) != 0;
    s.fs_agg.setZero();
    s.fs_bind.setZero();
    fs.setZero();
  } else if (slip.scale != 0) {
    for (int i = 0; i < 3; ++i) s.fs_agg[i] = slip.slid(s.fs_agg[i]);
    if constexpr (Binder) {
      for (int i = 0; i < 3; ++i) s.fs_bind[i] = slip.slid(s.fs_bind[i]);
      fs = s.fs_agg + s.fs_bind;
    } else {
      fs = s.fs_agg;
    }
    r.sliding = true;
  }
  r.fs = fs;
  return r;
}

// A contact's result as forces on the pair (law/pair_forces.hpp), with the stiffness-proportional
// damping of a Type I contact (β = 0: none).
struct PairForces {
  Vec3 fb, ta, tb;
  Vec3 damping = Vec3::Zero();  // the damping part of fb
};
inline PairForces pair_forces(const LawForces& r, const Vec3& n, double vn, const Vec3& vt, const PairConstants& c,
                              double beta, double ra, double rb) {
  const bool damped = beta > 0 && r.type == ContactType::TypeI;
  const law::Damping d(law::damping_gains(beta, c.kn, c.ks), vn, n.x(), n.y(), n.z(), vt.x(), vt.y(), vt.z());
  const law::PairForce f = law::pair_force(r.fn, n.x(), n.y(), n.z(), r.fs.x(), r.fs.y(), r.fs.z(), damped, d);
  PairForces out;
  out.fb = Vec3(f.fbx, f.fby, f.fbz);
  if (damped) out.damping = Vec3(d.ex, d.ey, d.ez);
  const Vec3 mom(f.cx, f.cy, f.cz);
  out.ta = ra * mom;
  out.tb = rb * mom;
  return out;
}

template <bool Binder>
inline ContactResult asbal_law(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s) noexcept {
  const Vec3& n = g.normal;
  const double vn = dot3(g.rel_velocity, n);
  const Vec3 vt = g.rel_velocity - vn * n;
  const LawForces f = asbal_forces<Binder>(g, vn, vt, c, dt, s);
  ContactResult r;
  r.type = f.type;
  if (f.type == ContactType::None) return r;
  r.fn = f.fn;
  r.fs = f.fs;
  r.sliding = f.sliding;
  const PairForces p = pair_forces(f, n, vn, vt, c, 0.0, g.ra, g.rb);
  r.force_on_b = p.fb;
  r.torque_a = p.ta;
  r.torque_b = p.tb;
  return r;
}

}  // namespace asbal::dem
