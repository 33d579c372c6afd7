// A contact's forces as forces on its pair: fb = fn n + fs on b (−fb on a), plus the stiffness
// damping's force e where it acts, and the moments Ra (m × n), Rb (m × n) of the shear part m (fs,
// plus the damping's shear part where it acts): the moments of ∓m about each centre, applied at
// each sphere's own surface point (ASFORD's arms, those of the relative velocity).
#pragma once

#include "dem/law/stiffness_damping.hpp"

namespace asbal::dem::law {

struct PairForce {
  double fbx, fby, fbz;  // force on b
  double cx, cy, cz;     // m × n: the moments are Ra and Rb times it
};

inline PairForce pair_force(double fn, double nx, double ny, double nz, double sx, double sy, double sz, bool damped,
                            const Damping& d) {
  const double bx = fn * nx + sx, by = fn * ny + sy, bz = fn * nz + sz;
  const double mx = damped ? sx + d.tx : sx, my = damped ? sy + d.ty : sy, mz = damped ? sz + d.tz : sz;
  return {damped ? bx + d.ex : bx, damped ? by + d.ey : by, damped ? bz + d.ez : bz,
          my * nz - mz * ny, mz * nx - mx * nz, mx * ny - my * nx};
}

}  // namespace asbal::dem::law
