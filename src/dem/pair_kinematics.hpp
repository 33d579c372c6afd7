// A listed pair's contact geometry and the relative velocity of its contact points, as the scalar
// pair loop and the lanes' redo form them (the lanes' first pass does the same on components, from
// the same nearest_image and RelativeVelocity).
#pragma once

#include <cmath>

#include "dem/cell.hpp"
#include "dem/contact_law.hpp"

namespace asbal::dem {

struct PairKinematics {
  ContactGeometry geo;  // rel_velocity included
  double vn;            // v_rel·n
  Vec3 vt;              // v_rel − vn n
};

// d = x_b − x_a (nearest image) at distance |d| (known to the caller), dv = v_b − v_a,
// u = R_b ω_b + R_a ω_a, rate: the rates of the last motion step.
inline PairKinematics pair_kinematics(const Vec3& d, double distance, double ra, double rb, const double* rate,
                                      const Vec3& dv, const Vec3& u) {
  PairKinematics k;
  k.geo.distance = distance;
  k.geo.ra = ra;
  k.geo.rb = rb;
  k.geo.normal = d * (1.0 / distance);
  k.geo.gap = distance - (ra + rb);
  k.geo.rel_velocity = RelativeVelocity(rate, dv, d, u, k.geo.normal).vec();
  k.vn = dot3(k.geo.rel_velocity, k.geo.normal);
  k.vt = k.geo.rel_velocity - k.vn * k.geo.normal;
  return k;
}

}  // namespace asbal::dem
