// Servo control (docs/model.md §8) on a bonded elastic network: constant mean stress under imposed axial
// strain rate, and unconfined compression (S11 = S22 = 0), in the decks' units (mm, s, Pa).
// The holding tests use mode 1 (proportional): mode 0 is an integral controller (TRUBAL's velocity
// increment) and hunts on a stiff elastic solid with the decks' gain 5e-8 (observed: S0 swings about
// ±6 % and the rates ride on edmax), as the ASBAL manual warns; its arithmetic is checked below.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dem/engine.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

// Spheres of radius 3 mm (density 2230, kn 2e8, ks 1e8: Example 2's Δt 3.5511e-3 s), packed by an
// isotropic compression with frictionless elastic contacts (solid fraction 0.125 → about 0.36), then
// every pair within Lmin = 0.6 mm is bonded (rest gap = gap then): a stress-free elastic solid.
// Built once and copied into each test. Under sanitizers: 60 spheres, half the cycles.
constexpr int kParticles = testing::kSanitized ? 60 : 120;

const Engine& bonded_sample() {
  static const Engine sample = [] {
    const int n = kParticles;
    const double edge = 39 * std::cbrt(n / 120.0);
    Engine e(edge, edge, edge, 0, n, 11);
    e.set_radius(1, 3);
    e.generate(n, 1, 1);
    e.set_density(1, 2230);
    e.set_normal(1, 1, 2e8, {});
    e.set_shear(1, 1, 1e8, {});
    e.set_damping(0.5, 0.25, true, false);
    e.set_fraction(0.05);
    e.set_contact_law(std::make_shared<testing::ElasticLaw>());
    const long shorter = testing::kSanitized ? 2 : 1;
    e.set_grid(-0.2 * shorter, -0.2 * shorter, -0.2 * shorter, 0, 0, 0);
    e.cycle(500 / shorter);
    e.set_grid(0, 0, 0, 0, 0, 0);
    e.cycle(100 / shorter);
    e.set_cohesion(1, 1, 0, 0, 0.6);
    e.set_contact_law(std::make_shared<testing::BondedLaw>());
    e.zero_velocities();
    e.cycle(1);
    e.zero_strains();
    return e;
  }();
  return sample;
}

// settling and checking cycles (fewer under sanitizers)
constexpr long kSettle = testing::kSanitized ? 150 : 1000;
constexpr long kCheck = testing::kSanitized ? 150 : 1000;

TEST(Servo, ConstantMeanStressHeldWithinOnePercent) {
  // S0 = −1e5 Pa with ed33 = −1e-3 /s imposed (mode 1, GAIN 3e-6 3e-2): after settling,
  // |S0 − target| < 1 % of target over the checked cycles while the axial stress keeps changing.
  Engine e = bonded_sample();
  ASSERT_GT(2.0 * static_cast<double>(e.measure().n_contacts) / kParticles, 5.0);  // a connected network
  e.set_servo_mode(ServoMode::Direct);
  e.set_gain(3e-6, 3e-2);  // edmax high enough to reach the target within the settling cycles
  e.set_grid(0, 0, -1e-3, 0, 0, 0);
  ServoTargets t;
  t.s0 = -1e5;
  e.cycle(kSettle, t);
  double worst = 0;
  e.cycle(kCheck, t, [&](const Measurement& m) { worst = std::max(worst, std::abs(m.s0 - *t.s0)); }, 1);
  const Measurement m = e.measure();
  EXPECT_LT(worst, 0.01 * 1e5);
  EXPECT_GT(m.q, (testing::kSanitized ? 0.1 : 0.2) * 1e5);  // deviatoric stress has built up
  EXPECT_NEAR(m.ed33, m.ed11 - 1e-3, 1e-12);      // the imposed deviatoric rate is kept
  EXPECT_NEAR(m.ed, (2.0 / 3.0) * (-1e-3) * (kSettle + kCheck) * m.dt, 1e-12);  // 2/3 of the axial strain
}

TEST(Servo, UnconfinedCompressionHoldsLateralStressesAtZero) {
  // S11 = S22 = 0 (mode 1) with ed33 = −1e-3 /s: |S11|, |S22| < 1 kPa after settling while S33
  // builds up in compression (beyond 10 kPa) and the sides expand (Poisson effect).
  Engine e = bonded_sample();
  e.set_servo_mode(ServoMode::Direct);
  e.set_gain(3e-6, 3e-3);
  e.set_grid(0, 0, -1e-3, 0, 0, 0);
  ServoTargets t;
  t.s11 = 0;
  t.s22 = 0;
  e.cycle(kSettle, t);
  double worst = 0;
  e.cycle(kCheck, t, [&](const Measurement& m) { worst = std::max({worst, std::abs(m.s11), std::abs(m.s22)}); }, 1);
  const Measurement m = e.measure();
  EXPECT_LT(worst, 1e3);
  EXPECT_LT(m.s33, -1e4);
  EXPECT_GT(m.e11, 0);
  EXPECT_GT(m.e22, 0);
}

TEST(Servo, RatesAreClippedToEdmaxAndModeOneSetsThemDirectly) {
  // mode 1: ė11 = g·(S11 − σ11) on the first cycle from a stress-free state is g·target; clipped at edmax.
  Engine e = bonded_sample();
  e.set_servo_mode(ServoMode::Direct);
  e.set_gain(1e-9, 1e-4);
  ServoTargets t;
  t.s11 = -5e4;
  e.cycle(1, t);
  EXPECT_NEAR(e.measure().ed11, -5e-5, 1e-12);  // |g·err| = 5e-5 < edmax
  e.set_gain(1e-8, 1e-4);
  e.cycle(1, t);
  EXPECT_DOUBLE_EQ(e.measure().ed11, -1e-4);     // 5e-4 clipped to edmax
  EXPECT_THROW(e.set_servo_mode(static_cast<ServoMode>(2)), std::invalid_argument);
}

TEST(Servo, ModeZeroAddsGainTimesErrorEachCycle) {
  // mode 0: ė ← ė + g (target − measured), with the stress of the same cycle; S0 shifts all three rates
  // by the same amount so ed33 − ed11 stays as imposed. Exact arithmetic (1e-15).
  Engine e = bonded_sample();
  e.set_gain(2e-9, 1.0);
  e.set_grid(0, 0, -1e-3, 0, 0, 0);
  ServoTargets t;
  t.s0 = -1e4;
  e.cycle(1, t);
  const Measurement m1 = e.measure();
  EXPECT_NEAR(m1.ed11, 2e-9 * (-1e4 - m1.s0), 1e-15);
  e.cycle(1, t);
  const Measurement m2 = e.measure();
  EXPECT_NEAR(m2.ed11, m1.ed11 + 2e-9 * (-1e4 - m2.s0), 1e-15);
  EXPECT_NEAR(m2.ed33 - m2.ed11, -1e-3, 1e-15);
}

}  // namespace
}  // namespace asbal::dem
