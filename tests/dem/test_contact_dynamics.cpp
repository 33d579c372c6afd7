// Two spheres colliding head-on through the contact law, integrated here with central differences
// (velocities at half steps, as the engine does): linear kn, no damping, no binder. The contact lasts
// π sqrt(m*/kn) and the restitution is 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/contact_law.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

struct Collision {
  double duration = 0, restitution = 0;
  double max_spin = 0;
};

// Spheres of mass ma, mb and radius r approach along an oblique axis; the gap crossing times are
// interpolated linearly (no force acts between the last free step and the crossing).
Collision collide(double ma, double mb, double kn, double lmin, double steps_per_contact) {
  PairConstants c;
  c.kn = kn;
  c.ks = kn;
  c.mu_p = 0.5;
  c.lmin = lmin;
  const double r = 1, v0 = 0.1;
  const double mstar = ma * mb / (ma + mb);
  const double T = std::numbers::pi * std::sqrt(mstar / kn);
  const double dt = T / steps_per_contact;
  const Vec3 axis = Vec3(1, -2, 0.5).normalized();
  Vec3 xa = Vec3::Zero(), xb = (2 * r + 0.3 * v0 * T) * axis;  // contact after ~0.3 T
  Vec3 va = 0.5 * v0 * axis, vb = -0.5 * v0 * axis;          // half-step velocities
  ContactState s;
  Collision out;
  double t = 0, gap_prev = (xb - xa).norm() - 2 * r, t_in = -1;
  const auto law = make_contact_law("asbal");
  for (int k = 0; k < 10 * steps_per_contact; ++k) {
    const Vec3 d = xb - xa;
    ContactGeometry g;
    g.distance = d.norm();
    g.normal = d / g.distance;
    g.gap = g.distance - 2 * r;
    g.ra = g.rb = r;
    g.rel_velocity = vb - va;
    if (g.gap <= 0 && gap_prev > 0) t_in = t - dt * (-g.gap) / (gap_prev - g.gap);
    if (g.gap > 0 && gap_prev <= 0) {
      out.duration = (t - dt * g.gap / (g.gap - gap_prev)) - t_in;
      out.restitution = (vb - va).norm() / v0;
      break;
    }
    gap_prev = g.gap;
    const ContactResult res = g.gap <= lmin ? law->update(g, c, dt, s) : ContactResult{};
    out.max_spin = std::max(out.max_spin, res.torque_a.norm() + res.torque_b.norm());
    va -= res.force_on_b / ma * dt;
    vb += res.force_on_b / mb * dt;
    xa += va * dt;
    xb += vb * dt;
    t += dt;
  }
  return out;
}

TEST(ContactDynamics, TwoSphereCollisionDurationAndRestitution) {
  for (double lmin : {0.0, 0.05}) {  // a coating without binder constants changes nothing
    for (double mb : {1.0, 3.0}) {
      const double ma = 1.0, kn = 1e4;
      const Collision col = collide(ma, mb, kn, lmin, 2000);
      const double T = std::numbers::pi * std::sqrt(ma * mb / (ma + mb) / kn);
      // The brief asks 1e-3; central differences at T/2000 are O((ω dt)²) ≈ 1e-7 off, so 1e-5 is safe.
      EXPECT_NEAR(col.duration, T, 1e-5 * T) << "mb " << mb << " lmin " << lmin;
      EXPECT_NEAR(col.restitution, 1.0, 1e-5);
        EXPECT_LT(col.max_spin, 1e-9);  // head-on: shear and moments only from round-off (peak Fn ≈ 7)
    }
  }
}

}  // namespace
}  // namespace asbal::dem
