// A binder bridge that can break (docs/model.md §4.4), with binder tension kept (TENSION ON): intact
// until its binder's tensile force reaches F_t = strength × A_pap; then softening, its tension capped
// by F_t·(1 − d) where d is the fraction of the softening separation the gap has opened beyond its
// value at the onset (d never decreases); at d = 1 broken for good: the binder carries nothing,
// normal or shear, until the pair leaves contact range and meets again as a new contact.
#pragma once

#include <algorithm>

namespace asbal::dem::law {

// The stages, as doubles (the history is kept in arrays of doubles).
inline constexpr double kBondIntact = 0, kBondSoftening = 1, kBondBroken = 2;

// The bond's history: stage, the gap at the onset of softening, and d.
struct Bond {
  double stage = kBondIntact, gap0 = 0, damage = 0;
};

// The bond of a contact at gap L whose binder normal force (compression positive) is fn_bind after
// this step, with strength force ft = strength × A_pap and softening separation ds (0: it breaks at
// F_t). Returns the factor for the binder forces (1: unchanged; 0: broken, nothing carried).
inline double bond_factor(Bond& b, double fn_bind, double gap, double ft, double ds) {
  if (b.stage == kBondBroken) return 0.0;
  if (b.stage == kBondIntact) {
    if (!(-fn_bind > ft)) return 1.0;
    b.stage = kBondSoftening;
    b.gap0 = gap;
  }
  b.damage = ds > 0 ? std::max(b.damage, (gap - b.gap0) / ds) : 1.0;
  if (b.damage >= 1) {
    b.stage = kBondBroken;
    b.damage = 1;
    return 0.0;
  }
  const double cap = ft * (1 - b.damage);
  return -fn_bind > cap ? cap / -fn_bind : 1.0;
}

}  // namespace asbal::dem::law
