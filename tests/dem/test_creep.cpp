// Two-sphere quasi-static creep through the whole engine: sphere a is held, sphere b rests on it
// through a Type II (binder-only) contact and is pressed by a constant load (gravity on b alone).
// Once inertia has died out, the approach of the centres follows F·J(t) of the Burgers element
// (docs/model.md §2): J(t) = 1/Km + t/Cm + (1 − exp(−Kk t/Ck))/Kk.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/engine.hpp"

namespace asbal::dem {
namespace {

TEST(EngineCreep, TwoSphereTypeIIContactFollowsCreepCompliance) {
  const double Km = 1e4, Cm = 1e6, Kk = 1e4, Ck = 1e5;  // Kelvin time Ck/Kk = 10 s
  const double radius = 1.0, lmin = 0.1, gap0 = 0.05;
  const double load = 1.0;  // m·g with m = 1, g = 1

  Engine e(10, 10, 10, 1, 2, 7);
  e.set_radius(1, radius);
  e.set_density(1, 3.0 / (4.0 * M_PI));  // m = 1
  e.create(Vec3(5, 5, 4), 1, 1);
  e.create(Vec3(5, 5, 4 + 2 * radius + gap0), 1, 1);
  e.set_normal(1, 1, Km, Burgers{Km, Cm, Kk, Ck});  // aggregate kn only sets the time step here
  e.set_shear(1, 1, Km, Burgers{Km, Cm, Kk, Ck});
  e.set_cohesion(1, 1, 0, 0, lmin);
  e.set_friction(1, 1, 0, 0);
  // Mass-proportional damping α = 2·frac·2π·freq = 200 /s: critical for the 100 rad/s contact mode;
  // its drag on the creep velocity, α·m·F·(1/Cm + 1/Ck) at most, is 0.22 % of the load.
  e.set_damping(1.0, 100.0 / (2.0 * M_PI), true, false);
  e.set_fraction(0.05);  // Δt = 0.05·2·sqrt(1/1e4) = 1e-3 s
  e.fix(0, {true, true, true, true, true, true});
  e.set_gravity(Vec3(0, 0, -1));
  ASSERT_NEAR(e.time_step(), 1e-3, 1e-15);

  const double z0 = e.particles().pos[1].z() - e.particles().pos[0].z();
  double worst = 0;
  for (int k = 1; k <= 40; ++k) {
    e.cycle(500);  // 0.5 s, to 20 s
    const double t = e.time();
    const auto& p = e.particles();
    const double approach = z0 - (p.pos[1].z() - p.pos[0].z());
    const double J = 1 / Km + t / Cm + (1 - std::exp(-Kk * t / Ck)) / Kk;
    ASSERT_EQ(e.contact_count(), 1);
    EXPECT_EQ(e.contact(0).type, ContactType::TypeII);
    if (t >= 0.5) worst = std::max(worst, std::abs(approach - load * J) / (load * J));  // inertia gone
  }
  EXPECT_LT(worst, 0.01) << "largest relative departure from F·J(t) after 0.5 s";
}

}  // namespace
}  // namespace asbal::dem
