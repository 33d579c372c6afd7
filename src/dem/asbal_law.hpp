// The ASBAL compound law (model.md §4) as an inline template, so that the engine's pair loop and
// asbal_update() run the same code: Binder = false leaves out the binder elements (for an engine in
// which no pair type has an active binder; the result is the same as with inactive binder constants).
// Conventions in contact_law.hpp, the law in docs/contact-law.md.
#pragma once

#include <cmath>

#include "dem/contact_law.hpp"

namespace asbal::dem {
namespace law_detail {

// Rotates the tangent vectors of a contact by the smallest rotation taking the old unit normal a to
// the new one b: magnitudes are kept and tangency to a becomes tangency to b. That rotation is the
// reflection in the plane normal to a + b followed by the one in the plane normal to b; the second
// leaves b's tangent plane as it is, so on a's tangent plane (the history is tangent) the rotation is
// the first reflection alone, v − (v·(a+b))/(1+a·b) (a+b). This replaces ASFORD's two-pass "gear-wheel"
// update (which also rotates only the plane, not about n), so it needs no centre velocities.
struct NormalRotation {
  double c;      // a·b
  Vec3 s;        // a + b
  double inv;    // 1/(1 + c)
  Vec3 b;
  bool flipped;  // a ≈ −b: no unique rotation; project instead

  NormalRotation(const Vec3& a, const Vec3& b_) : c(dot3(a, b_)), s(a + b_), inv(0), b(b_), flipped(1 + c < 1e-12) {
    if (!flipped) inv = 1 / (1 + c);
  }
  void apply(Vec3& v) const {
    if (flipped) {
      const double m = std::sqrt(dot3(v, v));
      v -= dot3(v, b) * b;
      const double m2 = std::sqrt(dot3(v, v));
      v = m2 > 0 ? Vec3(v * (m / m2)) : Vec3(Vec3::Zero());
      return;
    }
    v -= (dot3(v, s) * inv) * s;
    v -= dot3(v, b) * b;  // round-off only
  }
};

struct HertzStar {
  double E, G;
};
inline HertzStar hertz_star(const HertzConstants& h) {
  const double Ea = 2 * h.G_a * (1 + h.nu_a), Eb = 2 * h.G_b * (1 + h.nu_b);
  return {1 / ((1 - h.nu_a * h.nu_a) / Ea + (1 - h.nu_b * h.nu_b) / Eb),
          1 / ((2 - h.nu_a) / h.G_a + (2 - h.nu_b) / h.G_b)};
}

// The binder states are kept in the sign of the stored force (compression / force on b), so the
// element is driven by minus the relative velocity.
inline void binder_normal(const PairConstants& c, double dt, double vn, ContactState& s) {
  const BinderConstants& b = c.binder_n;
  if (!b.active()) {  // no binder (or removed by a later NORMAL): nothing stored carries on
    s.fn_bind = 0;
    s.uk_n = 0;
    return;
  }
  const bool cached = c.prepared.dt == dt && c.prepared.n == b;
  if (c.integration == BinderIntegration::Exact) {
    rheology::BurgersState st{s.fn_bind, s.uk_n};
    if (cached)
      c.prepared.exact_n->advance(st, -vn);
    else
      rheology::BurgersPropagator(b.burgers(), dt).advance(st, -vn);
    s.fn_bind = st.stress;
    s.uk_n = st.kelvin_strain;
  } else {
    const double g = cached ? c.prepared.inc1995_n : rheology::asbal1995_increment(b.burgers(), 1.0, dt);
    s.fn_bind -= g * vn;
  }
}

// Componentwise: the element is linear, so each Cartesian component evolves on its own.
inline void binder_shear(const PairConstants& c, double dt, const Vec3& vt, ContactState& s) {
  const BinderConstants& b = c.binder_s;
  if (!b.active()) {
    s.fs_bind.setZero();
    s.uk_s.setZero();
    return;
  }
  const bool cached = c.prepared.dt == dt && c.prepared.s == b;
  if (c.integration == BinderIntegration::Exact) {
    auto step = [&](const rheology::BurgersPropagator& p) {
      for (int i = 0; i < 3; ++i) {
        rheology::BurgersState st{s.fs_bind[i], s.uk_s[i]};
        p.advance(st, -vt[i]);
        s.fs_bind[i] = st.stress;
        s.uk_s[i] = st.kelvin_strain;
      }
    };
    if (cached)
      step(*c.prepared.exact_s);
    else
      step(rheology::BurgersPropagator(b.burgers(), dt));
  } else {
    const double g = cached ? c.prepared.inc1995_s : rheology::asbal1995_increment(b.burgers(), 1.0, dt);
    s.fs_bind -= g * vt;
  }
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

  if (s.last_normal != n && s.last_type != ContactType::None) {
    const NormalRotation rot(s.last_normal, n);  // (a zero vector stays zero, up to its signs)
    rot.apply(s.fs_agg);
    if constexpr (Binder) {
      rot.apply(s.fs_bind);
      rot.apply(s.uk_s);
    }
  }
  s.last_normal = n;
  const ContactType prev = s.last_type;
  s.last_type = r.type;

  // Aggregate spring: Type I only (the aggregates do not touch in Type II, so its forces are dropped).
  if (r.type == ContactType::TypeI) {
    const double delta = -g.gap;
    if (c.hertz.enabled) {
      const HertzStar h = hertz_star(c.hertz);
      const double a = std::sqrt(g.ra * g.rb / (g.ra + g.rb) * delta);  // contact radius sqrt(R* δ)
      s.fn_agg = (4.0 / 3.0) * h.E * a * delta;
      s.fs_agg -= (8 * h.G * a * dt) * vt;
    } else {
      // A new Type I contact starts from its overlap, not from the whole step's approach.
      s.fn_agg = prev == ContactType::TypeI ? s.fn_agg - c.kn * vn * dt : c.kn * delta;
      s.fs_agg -= (c.ks * dt) * vt;
    }
    if (s.fn_agg < 0) {  // the aggregates cannot pull: only reachable by the incremental spring's drift
      s.fn_agg = 0;
      s.fs_agg.setZero();
    }
  } else {
    s.fn_agg = 0;
    s.fs_agg.setZero();
  }

  // Binder, in every case (ASFORD's Type II branch also rotates and uses the spin part here).
  if constexpr (Binder) {
    binder_normal(c, dt, vn, s);
    binder_shear(c, dt, vt, s);
    r.fn = s.fn_agg + s.fn_bind;
  } else {
    r.fn = s.fn_agg;
  }
  if (r.fn < 0 && !c.binder_tension) {  // ASFORD: no tension; the force history restarts
    clear_forces(s);
    r.fn = 0;
    return r;
  }

  Vec3 fs = Binder ? Vec3(s.fs_agg + s.fs_bind) : s.fs_agg;
  double fs_max = 0;
  if (r.type == ContactType::TypeI) {
    fs_max = (c.mu_p + c.mu_a) * r.fn;
    if (c.coh_p != 0) fs_max += c.coh_p * dry_area(g.ra, g.rb, g.distance);
  } else {
    fs_max = c.mu_a * r.fn;
  }
  if (c.coh_a != 0) fs_max += c.coh_a * binder_area(g.ra, g.rb, c.lmin);

  // Sliding: the aggregate and binder shear forces are scaled by the same factor (an instantaneous
  // slip in series with both); the Kelvin displacement, behind its dashpot, cannot jump and is kept.
  const double f2 = dot3(fs, fs);
  if (!(fs_max > 0)) {
    r.sliding = r.fn != 0 || f2 > 0;
    s.fs_agg.setZero();
    s.fs_bind.setZero();
    fs.setZero();
  } else if (f2 > fs_max * fs_max) {
    const double ratio = fs_max / std::sqrt(f2);
    s.fs_agg *= ratio;
    if constexpr (Binder) {
      s.fs_bind *= ratio;
      fs = s.fs_agg + s.fs_bind;
    } else {
      fs = s.fs_agg;
    }
    r.sliding = true;
  }
  r.fs = fs;
  return r;
}

// A contact's result as forces on the pair: fb = fn n + fs on b (−fb on a) plus, for a Type I
// contact, the stiffness-proportional damping −β (kn vn n + ks vt) (β = 0: none), and the moments
// Ra (f × n), Rb (f × n) of its shear part. The pair loops use it as forces.cpp describes.
struct PairForces {
  Vec3 fb, ta, tb;
  Vec3 damping = Vec3::Zero();  // the damping part of fb
};
inline PairForces pair_forces(const LawForces& r, const Vec3& n, double vn, const Vec3& vt, const PairConstants& c,
                              double beta, double ra, double rb) {
  PairForces f;
  f.fb = r.fn * n + r.fs;
  Vec3 fm = r.fs;
  if (beta > 0 && r.type == ContactType::TypeI) {
    const Vec3 fdt = -beta * c.ks * vt;
    f.damping = (-beta * c.kn * vn) * n + fdt;
    f.fb += f.damping;
    fm += fdt;
  }
  const Vec3 mom = fm.cross(n);
  f.ta = ra * mom;
  f.tb = rb * mom;
  return f;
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
  r.force_on_b = r.fn * n + r.fs;
  const Vec3 m = r.fs.cross(n);
  r.torque_a = g.ra * m;
  r.torque_b = g.rb * m;
  return r;
}

}  // namespace asbal::dem
