// The aggregate spring of a Type I contact: linear springs kn, ks (the normal force incremental
// once the contact is Type I, started from the overlap when it becomes one) or Hertz–Mindlin from
// the overlap, and the rule that the aggregates cannot pull. Type II contacts have no aggregate force.
#pragma once

#include <cmath>
#include <complex>

#include "dem/contact_law.hpp"

namespace asbal::dem::law {

// Linear normal spring: a contact that was Type I goes on by −kn·vn·dt; one new to Type I starts
// from its overlap −gap, not from the whole step's approach.
inline double linear_normal(double fn, bool was_type_i, double kn, double vn, double dt, double gap) {
  return was_type_i ? fn - kn * vn * dt : kn * (-gap);
}

// One component of the shear force incremented by the tangential relative velocity (ks_dt = ks·dt).
inline double shear_increment(double f, double ks_dt, double vt) { return f - ks_dt * vt; }

// The incremental spring's drift below zero: the aggregates cannot pull (normal and shear force reset).
inline bool aggregate_cut(double fn) { return fn < 0; }

struct HertzStar {
  double E, G;
};
inline HertzStar hertz_star(const HertzConstants& h) {
  const double Ea = 2 * h.G_a * (1 + h.nu_a), Eb = 2 * h.G_b * (1 + h.nu_b);
  return {1 / ((1 - h.nu_a * h.nu_a) / Ea + (1 - h.nu_b * h.nu_b) / Eb),
          1 / ((2 - h.nu_a) / h.G_a + (2 - h.nu_b) / h.G_b)};
}
// Contact radius sqrt(R* δ) of an overlap δ.
inline double hertz_radius(double ra, double rb, double delta) { return std::sqrt(ra * rb / (ra + rb) * delta); }
inline double hertz_normal(const HertzStar& h, double a, double delta) { return (4.0 / 3.0) * h.E * a * delta; }
inline double hertz_shear_dt(const HertzStar& h, double a, double dt) { return 8 * h.G * a * dt; }

// The aggregate spring's tangent stiffnesses at overlap δ > 0: kn, ks, or Hertz's dFn/dδ = 2 E* a and
// Mindlin's 8 G* a.
struct AggregateStiffness {
  double normal = 0, tangential = 0;
};
inline AggregateStiffness aggregate_stiffness(const PairConstants& c, double ra, double rb, double delta) {
  if (!c.hertz.enabled) return {c.kn, c.ks};
  const HertzStar h = hertz_star(c.hertz);
  const double a = hertz_radius(ra, rb, delta);
  return {2 * h.E * a, 8 * h.G * a};
}

}  // namespace asbal::dem::law
