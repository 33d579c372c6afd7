// The binder element of one direction of a contact: a Burgers element in contact units, stepped
// exactly (rheology's BurgersStep) or by the 1995 listing's stateless increment, or absent. Its
// states are kept in the sign of the stored force (compression / force on b), so it is driven by
// minus the relative velocity; the shear element acts componentwise (it is linear).
#pragma once

#include <complex>

#include "rheology/elements.hpp"

namespace asbal::dem::law {

// One direction's step for one dt (contact_law.cpp: binder_step()).
struct BinderStep {
  double active = 0;             // 1 when the binder acts in this direction (a double: vector lanes)
  rheology::BurgersStep exact;   // BinderIntegration::Exact
  double inc = 0;                // Asbal1995: the increment per unit rate
};

// Force f and Kelvin displacement k of the element driven by relative velocity v over the step;
// both are zero where the binder is absent (nothing stored carries on).
template <bool Exact>
inline void binder_advance(const BinderStep& e, double v, double& f, double& k) {
  double nf = f, nk = k;
  if constexpr (Exact)
    e.exact.apply(-v, nf, nk);
  else
    nf = f - e.inc * v;
  f = e.active != 0 ? nf : 0.0;
  k = e.active != 0 ? nk : 0.0;
}

// The element's complex stiffness at angular frequency ω (b active): the Burgers E*(ω) of the
// contact constants (exact), or for the 1995 increment a spring of stiffness increment/dt (it cannot
// relax).
inline std::complex<double> binder_stiffness(const rheology::Burgers& b, bool exact, double dt, double omega) {
  if (exact) return b.complex_modulus(omega);
  return rheology::asbal1995_increment(b, 1.0, dt) / dt;
}

}  // namespace asbal::dem::law
