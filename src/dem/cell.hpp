// The periodic cuboid cell with a shear step across the y boundary (Lees–Edwards-like, ed12):
// the image of a point across the top y face is at (x + step, y + ly, z).
#pragma once

#include <cmath>

#include "dem/vec3.hpp"

namespace asbal::dem {

// The periods to take off one component d of a separation in a period L: none within a quarter
// period (floor(d/L + 0.5) is 0 there whatever the rounding).
inline double image_count(double d, double L) {
  return !(std::abs(d) < 0.25 * L) ? std::floor(d * (1.0 / L) + 0.5) : 0.0;
}

// The nearest image of the separation d = xb − xa: y first (its image across the y boundary is
// shifted in x by the step), then x and z. On components, for the scalar loops and the vector lanes.
inline void nearest_image(double& dx, double& dy, double& dz, double Lx, double Ly, double Lz, double step) {
  const double ky = image_count(dy, Ly);
  dy -= ky * Ly;
  dx -= ky * step;
  const double kx = image_count(dx, Lx);
  dx -= kx * Lx;
  const double kz = image_count(dz, Lz);
  dz -= kz * Lz;
}

struct CellGeom {
  Vec3 L = Vec3::Ones();
  double step = 0;  // x-offset of the image across the y boundary

  Vec3 min_image(Vec3 d) const {
    nearest_image(d.x(), d.y(), d.z(), L.x(), L.y(), L.z(), step);
    return d;
  }

  // A point in [0, kInside·L) is well inside: floor(x/L) is 0 there whatever the rounding.
  static constexpr double kInside = 1 - 0x1.0p-50;

  // Bring a point into [0, L) (edges tolerated within rounding). Points well inside are left alone.
  void wrap(Vec3& x) const {
    if (x.y() >= 0 && x.y() <= kInside * L.y() && x.x() >= 0 && x.x() <= kInside * L.x() && x.z() >= 0 &&
        x.z() <= kInside * L.z())
      return;
    const double ky = std::floor(x.y() / L.y());
    if (ky != 0) {
      x.y() -= ky * L.y();
      x.x() -= ky * step;
    }
    x.x() -= std::floor(x.x() / L.x()) * L.x();
    x.z() -= std::floor(x.z() / L.z()) * L.z();
  }

  double volume() const { return L.x() * L.y() * L.z(); }
};

// Affine velocity of the separation d for rates (ed11 ed22 ed33 ed12): ė·d with v_x = 2·ed12·y.
inline Vec3 affine_velocity(const double* rate, const Vec3& d) {
  return {rate[0] * d.x() + 2.0 * rate[3] * d.y(), rate[1] * d.y(), rate[2] * d.z()};
}

// The relative velocity of a contact's points, v_rel = (v_b − v_a) + ė·d − (R_b ω_b + R_a ω_a) × n,
// from dv = v_b − v_a, the separation d, u = R_b ω_b + R_a ω_a and the normal n; the affine field ė·d
// for rates ed11 ed22 ed33 and r12x2 = 2·ed12 (v_x = 2·ed12·y).
struct RelativeVelocity {
  double x, y, z;
  RelativeVelocity(double r11, double r22, double r33, double r12x2, double dvx, double dvy, double dvz, double dx,
                   double dy, double dz, double ux, double uy, double uz, double nx, double ny, double nz)
      : x((dvx + (r11 * dx + r12x2 * dy)) - (uy * nz - uz * ny)),
        y((dvy + r22 * dy) - (uz * nx - ux * nz)),
        z((dvz + r33 * dz) - (ux * ny - uy * nx)) {}
  // rate: ed11 ed22 ed33 ed12 (EngineState::applied_rate)
  RelativeVelocity(const double* rate, const Vec3& dv, const Vec3& d, const Vec3& u, const Vec3& n)
      : RelativeVelocity(rate[0], rate[1], rate[2], 2.0 * rate[3], dv.x(), dv.y(), dv.z(), d.x(), d.y(), d.z(), u.x(),
                         u.y(), u.z(), n.x(), n.y(), n.z()) {}
  Vec3 vec() const { return {x, y, z}; }
};

}  // namespace asbal::dem
