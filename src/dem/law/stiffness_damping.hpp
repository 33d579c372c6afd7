// Stiffness-proportional (Rayleigh β) damping of a Type I contact: −β (kn vn n + ks vt) on b, not
// stored in the history; its shear part has a moment as the shear force does. The gains are
// gn = −β kn, gs = −β ks (β = 0: none). On components, for the scalar law and the vector lanes alike.
#pragma once

namespace asbal::dem::law {

struct DampingGains {
  double n = 0, s = 0;
};
inline DampingGains damping_gains(double beta, double kn, double ks) { return {-beta * kn, -beta * ks}; }

// The damping force e on b and its shear part t, for normal n, normal velocity vn and tangential vt.
struct Damping {
  double ex = 0, ey = 0, ez = 0, tx = 0, ty = 0, tz = 0;
  Damping() = default;  // none
  Damping(const DampingGains& g, double vn, double nx, double ny, double nz, double vx, double vy, double vz)
      : tx(g.s * vx), ty(g.s * vy), tz(g.s * vz) {
    const double bv = g.n * vn;
    ex = bv * nx + tx;
    ey = bv * ny + ty;
    ez = bv * nz + tz;
  }
};

}  // namespace asbal::dem::law
