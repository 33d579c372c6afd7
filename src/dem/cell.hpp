// The periodic cuboid cell with a shear step across the y boundary (Lees–Edwards-like, ed12):
// the image of a point across the top y face is at (x + step, y + ly, z).
#pragma once

#include <cmath>

#include "dem/vec3.hpp"

namespace asbal::dem {

struct CellGeom {
  Vec3 L = Vec3::Ones();
  double step = 0;  // x-offset of the image across the y boundary

  // Nearest image of the separation d = xb − xa. Components within a quarter period are left
  // alone: there floor(d/L + 0.5) is 0 whatever the rounding. (elastic_lanes.cpp does the same.)
  Vec3 min_image(Vec3 d) const {
    if (!(std::abs(d.y()) < 0.25 * L.y())) {
      const double ky = std::floor(d.y() * (1.0 / L.y()) + 0.5);
      d.y() -= ky * L.y();
      d.x() -= ky * step;
    }
    if (!(std::abs(d.x()) < 0.25 * L.x())) d.x() -= std::floor(d.x() * (1.0 / L.x()) + 0.5) * L.x();
    if (!(std::abs(d.z()) < 0.25 * L.z())) d.z() -= std::floor(d.z() * (1.0 / L.z()) + 0.5) * L.z();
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

}  // namespace asbal::dem
