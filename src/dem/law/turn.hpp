// The turn of a contact's tangent history with its normal: the smallest rotation taking the old unit
// normal o to the new one n, applied to a vector tangent to o. That rotation is the reflection in the
// plane normal to o + n followed by the one in the plane normal to n; the second leaves n's tangent
// plane as it is, so on o's tangent plane the rotation is the first reflection alone,
// v − (v·(o+n))/(1 + o·n) (o+n); the projection on n's plane that follows removes round-off only.
// (ASFORD's two-pass "gear-wheel" update also rotates only the plane; this needs no centre velocities.)
// Written on components, so that the scalar law and the vector lanes run the same operations.
#pragma once

#include <cmath>

namespace asbal::dem::law {

// The history turns when the contact was one at its last update and its normal changed.
inline bool normal_moved(double ox, double oy, double oz, double nx, double ny, double nz) {
  return (ox != nx) | (oy != ny) | (oz != nz);  // (no short circuit: vector lanes)
}

struct Turn {
  double inv1, sx, sy, sz, nx, ny, nz;  // 1/(1 + o·n), o + n, n

  Turn(double ox, double oy, double oz, double nx_, double ny_, double nz_)
      : inv1(1 / (1 + (ox * nx_ + oy * ny_ + oz * nz_))), sx(ox + nx_), sy(oy + ny_), sz(oz + nz_), nx(nx_), ny(ny_),
        nz(nz_) {}

  // A turn from its numbers (the vector lanes keep each lane's between passes).
  static Turn of(double inv1, double sx, double sy, double sz, double nx, double ny, double nz) {
    Turn t;
    t.inv1 = inv1, t.sx = sx, t.sy = sy, t.sz = sz, t.nx = nx, t.ny = ny, t.nz = nz;
    return t;
  }

  // o ≈ −n: no unique rotation (the caller projects instead, or hands the pair to a law that does).
  static bool flipped(double ox, double oy, double oz, double nx, double ny, double nz) {
    return 1 + (ox * nx + oy * ny + oz * nz) < 1e-12;
  }

  void apply(double& x, double& y, double& z) const {
    const double kd = (x * sx + y * sy + z * sz) * inv1;
    const double rx = x - kd * sx, ry = y - kd * sy, rz = z - kd * sz;
    const double rd = rx * nx + ry * ny + rz * nz;
    x = rx - rd * nx;
    y = ry - rd * ny;
    z = rz - rd * nz;
  }

  // The flipped case: v projected on n's tangent plane, its magnitude kept (zero if nothing is left).
  void project(double& x, double& y, double& z) const {
    const double m = std::sqrt(x * x + y * y + z * z);
    const double d = x * nx + y * ny + z * nz;
    x -= d * nx;
    y -= d * ny;
    z -= d * nz;
    const double m2 = std::sqrt(x * x + y * y + z * z);
    const double f = m2 > 0 ? m / m2 : 0.0;
    x = m2 > 0 ? x * f : 0.0;
    y = m2 > 0 ? y * f : 0.0;
    z = m2 > 0 ? z * f : 0.0;
  }

 private:
  Turn() = default;
};

}  // namespace asbal::dem::law
