// Mohr–Coulomb at a contact: the limit of the shear force, from friction and cohesion times the
// Appendix A areas (a Type I contact: aggregate and binder friction, dry cohesion on A_pp; every
// contact: binder cohesion on A_pap), and the slip that scales the aggregate and binder shear forces
// by the same factor (an instantaneous slip in series with both; the Kelvin displacements, behind
// their dashpots, are kept).
#pragma once

#include <cmath>

#include "dem/contact_areas.hpp"

namespace asbal::dem::law {

struct Friction {
  double mu_type_i = 0, mu_type_ii = 0;  // mu_p + mu_a, mu_a
  double coh_p = 0, coh_a = 0;           // stress: × dry_area, × binder_area
};

// |Fs|max for a contact of total normal force fn (type_i 1 for Type I, else 0); Cohesive = false
// leaves the areas out (exact when both cohesions are zero).
template <bool Cohesive = true>
inline double shear_limit(const Friction& m, double type_i, double fn, double ra, double rb, double distance,
                          double lmin) {
  double f = type_i != 0 ? m.mu_type_i * fn : m.mu_type_ii * fn;
  if constexpr (Cohesive) {
    f = type_i * m.coh_p != 0 ? f + m.coh_p * dry_area(ra, rb, distance) : f;
    f = m.coh_a * (ra + rb) != 0 ? f + m.coh_a * binder_area(ra, rb, lmin) : f;
  }
  return f;
}

// The slip of shear force fs (f2 = |fs|²) against the limit: no limit (fs_max ≤ 0) drops the shear
// forces; beyond it they are scaled by `ratio`. (Conditions as selections of doubles: the vector
// lanes take them without branches.)
struct Slip {
  double fs_max, f2;
  double drop, scale;  // 1 or 0 (doubles, as every lane quantity: the vector units take them alike)
  double ratio;        // the scaling factor fs_max/|fs| (used where scale is 1; lazy: 0 until set_ratio())
  Slip(double limit, double f2_, bool lazy = false)
      : fs_max(limit), f2(f2_), drop(!(limit > 0) ? 1.0 : 0.0),
        scale(drop != 0 ? 0.0 : (f2_ > limit * limit ? 1.0 : 0.0)), ratio(lazy ? 0.0 : ratio_of(limit, f2_)) {}
  static double ratio_of(double limit, double f2) { return limit / std::sqrt(f2); }
  void set_ratio() { ratio = ratio_of(fs_max, f2); }
  // One component of a shear force after the slip.
  double slid(double v) const { return drop != 0 ? 0.0 : (scale != 0 ? v * ratio : v); }
  // `mark` if the contact is sliding (beyond its limit, or loaded without one), else 0.
  double sliding(double fn, double mark) const {
    const double loaded = (fn != 0 ? 1.0 : 0.0) + (f2 > 0 ? 1.0 : 0.0);
    return drop != 0 ? (loaded > 0 ? mark : 0.0) : (scale != 0 ? mark : 0.0);
  }
};

}  // namespace asbal::dem::law
