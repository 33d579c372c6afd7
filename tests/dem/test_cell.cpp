// The periodic cell: nearest image and wrapping with the shear step, and the shear step of a
// running engine (ed12) keeping a contact across the y boundary consistent with the affine field.
#include <gtest/gtest.h>

#include <memory>

#include "dem/cell.hpp"
#include "dem/engine.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

TEST(Cell, WrapAcrossTheYFaceShiftsByTheStep) {
  // A point just above the top face comes back near the bottom, shifted by −step in x (mod Lx). Exact.
  const CellGeom g{Vec3(10, 8, 6), 3.5};
  Vec3 x(9.0, 8.25, 6.5);
  g.wrap(x);
  EXPECT_DOUBLE_EQ(x.y(), 0.25);
  EXPECT_DOUBLE_EQ(x.x(), 5.5);
  EXPECT_DOUBLE_EQ(x.z(), 0.5);
  Vec3 y(1.0, -0.5, 0.0);  // below the bottom: +step
  g.wrap(y);
  EXPECT_DOUBLE_EQ(y.y(), 7.5);
  EXPECT_DOUBLE_EQ(y.x(), 4.5);
  // the nearest image of a wrapped point is the point it came from
  const Vec3 a(9.0, 8.25, 6.5);
  EXPECT_NEAR((g.min_image(x - Vec3(8.0, 7.9, 6.0)) - (a - Vec3(8.0, 7.9, 6.0))).norm(), 0, 1e-14);
}

TEST(Cell, ShearStepFollowsEd12AndKeepsAContactAcrossTheBoundaryAffine) {
  // ed12 = 0.01 for N cycles with no forces: step = 2·ed12·Ly·N·Δt; the contact of a (y = 0.5) with
  // b's image below the bottom (y = 9.6 − 10) has branch (2·ed12·(−0.9)·N·Δt, −0.9, 0). 1e-12.
  Engine e(10, 10, 10, 0, 2, 0);
  e.set_radius(1, 0.5);
  e.set_density(1, 1);
  e.set_normal(1, 1, 1, {});
  e.set_contact_law(std::make_shared<testing::ZeroLaw>());
  e.create({5, 0.5, 5}, 1, 1);
  e.create({5, 9.6, 5}, 1, 1);
  e.set_grid(0, 0, 0, 0.01, 0, 0);
  const int n = 300;
  e.cycle(n);
  const double dt = e.time_step();
  EXPECT_NEAR(e.measure().shear_step, 2 * 0.01 * 10 * n * dt, 1e-12);
  e.set_grid(0, 0, 0, 0, 0, 0);
  e.cycle(1);  // contacts are found at the positions the sheared cycles produced
  ASSERT_EQ(e.contact_count(), 1);
  const ContactView c = e.contact(0);
  EXPECT_NEAR(c.branch.x(), 2 * 0.01 * (-0.9) * n * dt, 1e-12);
  EXPECT_NEAR(c.branch.y(), -0.9, 1e-12);
  EXPECT_NEAR(c.gap, c.branch.norm() - 1.0, 1e-15);
  EXPECT_NEAR(e.particles().pos[1].x() - e.particles().pos[0].x(), 2 * 0.01 * 9.1 * n * dt, 1e-12);
}

TEST(Cell, FixAndTwoDimensionalMode) {
  // FIX holds a component at its value (ZERO is the only way to zero it); 2-D keeps vz = ωx = ωy = 0.
  Engine e(50, 50, 50, 0, 1, 0);
  e.set_radius(1, 1);
  e.set_density(1, 1);
  e.set_normal(1, 1, 1, {});
  e.create({25, 25, 25}, 1, 1);
  e.set_velocity(0, {0.1, 0.2, 0.3}, {0.01, 0.02, 0.03});
  e.fix(0, {true, false, false, false, false, false});
  e.set_gravity({1e-3, 1e-3, 0});
  e.cycle(5);
  EXPECT_EQ(e.particles().vel[0].x(), 0.1);
  EXPECT_GT(e.particles().vel[0].y(), 0.2);
  e.set_2d(true);
  e.cycle(1);
  EXPECT_EQ(e.particles().vel[0].z(), 0.0);
  EXPECT_EQ(e.particles().spin[0].x(), 0.0);
  EXPECT_EQ(e.particles().spin[0].z(), 0.03);
  e.zero_velocities();
  EXPECT_EQ(e.particles().vel[0], Vec3::Zero());
  EXPECT_THROW(e.fix(1, {}), std::invalid_argument);
}

}  // namespace
}  // namespace asbal::dem
