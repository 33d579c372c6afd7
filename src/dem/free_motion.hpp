// The motion of particles none of which is fixed, in 3-D, written for the vector units as the
// general loop of motion.cpp does it (the same operations in the same order; CellGeom::wrap
// afterwards, for the particles of a run that left the cell). The pair loop's threads run it on the
// particles whose sums are complete (forces.cpp).
#pragma once

#include "dem/cell.hpp"

namespace asbal::dem {

struct FreeMotion {
  double *pos, *vel, *spin, *moved, *disp, *rot_save, *rotation;
  const double *force, *torque, *mass, *inertia, *radius, *rate;
  double gx, gy, gz, dt, lo, hi;
  CellGeom next;  // the cell after this step
};

// Moves particles [i0, i1): moved2_max ← max(moved2_max, |moved since the list build|²), bad ← 1 if
// some particle's step is not finite or longer than its radius. (motion.cpp: one clone per vector unit)
void move_free(const FreeMotion& m, int i0, int i1, double& moved2_max, double& bad);

}  // namespace asbal::dem
