// The engine's typed API: every setter checks its range (and says the value and what was expected),
// the getters read back what was set, cycle() refuses what cannot run, the stop flag ends cycle().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dem/engine.hpp"

namespace asbal::dem {
namespace {

// The call throws std::invalid_argument whose message contains `part`.
template <class F>
void expect_refused(F&& call, const std::string& part) {
  try {
    call();
    ADD_FAILURE() << "accepted; expected a refusal with '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

Engine small() {
  Engine e(40, 40, 40, 8, 20, 1);
  e.set_radius(1, 5);
  e.set_density(1, 1000);
  e.set_normal(1, 1, 2e8, {2e6, 2e5, 2e4, 2e2});
  return e;
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(EngineChecks, SettersRefuseOutOfRangeValues) {
  Engine e = small();
  expect_refused([&] { Engine(200, 200, 200, 27, kMaxParticles + 1, 1); }, "nball = 10000001 is out of range");
  expect_refused([&] { Engine(200, kInf, 200, 27, 10, 1); }, "cell edges must be positive and finite");
  expect_refused([&] { e.set_radius(1, 20); }, "a sphere of radius 20 does not fit the cell 40 x 40 x 40");
  expect_refused([&] { e.set_radius(1, kNan); }, "radius must be positive and finite (got nan)");
  expect_refused([&] { e.set_density(1, kInf); }, "DENSITY: density must be positive and finite");
  expect_refused([&] { e.set_friction(1, 1, -1, 0); }, "FRICTION: amu (particle friction coefficient) = -1");
  expect_refused([&] { e.set_friction(1, 1, 0, kNan); }, "asmu (asphalt friction coefficient) = nan");
  expect_refused([&] { e.set_cohesion(1, 1, -1, 0, 0); }, "COHESION: coh (particle cohesion) = -1");
  expect_refused([&] { e.set_cohesion(1, 1, 0, 0, -0.4); }, "dmin (Lmin, the binder film's reach) = -0.4");
  expect_refused([&] { e.set_normal(1, 1, -1, {}); }, "NORMAL: akn = -1 is out of range");
  expect_refused([&] { e.set_shear(1, 1, 1, {-2, 0, 0, 0}); }, "SHEAR: the binder's E1 (Maxwell spring) = -2");
  expect_refused([&] { e.set_damping(-5, 1, true, false); }, "DAMPING: frac = -5 is out of range");
  expect_refused([&] { e.set_damping(0.5, 0, true, false); }, "freq = 0 must be positive and finite when frac > 0");
  expect_refused([&] { e.set_fraction(1.5); }, "FRACTION: f = 1.5 is out of range");
  expect_refused([&] { e.set_hertz(1, 1e9, 0.7); }, "HERTZ: poiss = 0.7 is out of range");
  expect_refused([&] { e.set_gain(-1, 0); }, "GAIN: g = -1 is out of range");
  expect_refused([&] { e.set_grid(kInf, 0, 0, 0, 0, 0); }, "GRID: ed11 = inf is not finite");
  expect_refused([&] { e.set_gravity({0, kNan, 0}); }, "GRAVITY: expected finite components");
  expect_refused([&] { e.set_servo_mode(static_cast<ServoMode>(7)); }, "MODE: expected 0 or 1 (got 7)");
  expect_refused([&] { e.set_constants_mode(static_cast<ConstantsMode>(3)); }, "CONSTANTS: unknown mode 3");
  expect_refused([&] { e.set_threads(0); }, "threads: 0 is out of range");
  expect_refused([&] { e.set_overlap_limit(0); }, "overlap limit: 0 is out of range");
  expect_refused([&] { e.create({kNan, 0, 0}, 1, 1); }, "CREATE: expected a finite position");
}

TEST(EngineChecks, GettersReadBackTheSettings) {
  Engine e = small();
  e.set_friction(2, 3, 0.5, 0.25);
  e.set_cohesion(3, 2, 1e3, 1e5, 0.4);
  e.set_servo_mode(ServoMode::Direct);
  e.set_constants_mode(ConstantsMode::FromBinderFilm);
  e.set_grid(-1e-3, 0, 2e-3, 0, 0, 0);
  EXPECT_EQ(e.surface_pair(3, 2).mu_p, 0.5);  // symmetric
  EXPECT_EQ(e.surface_pair(2, 3).mu_a, 0.25);
  EXPECT_EQ(e.surface_pair(2, 3).lmin, 0.4);
  EXPECT_EQ(e.surface_pair(1, 1).kn, 2e8);
  EXPECT_EQ(e.size_type(1).radius, 5);
  EXPECT_EQ(e.size_type(1).density, 1000);
  EXPECT_EQ(e.settings().servo_mode, ServoMode::Direct);
  EXPECT_EQ(e.settings().constants_mode, ConstantsMode::FromBinderFilm);
  EXPECT_EQ(e.strain_rates()[2], 2e-3);
  expect_refused([&] { (void)e.surface_pair(0, 1); }, "surface type 0 is out of range (expected 1..5)");
  // set_seed is the generator's seed: the same packing as an engine built with it
  Engine a = small(), b(40, 40, 40, 8, 20, 77);
  a.set_seed(77);
  b.set_radius(1, 5);
  a.generate(6, 1, 1);
  b.generate(6, 1, 1);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.particles().pos[i], b.particles().pos[i]);
}

TEST(EngineChecks, CycleRefusesWhatCannotRun) {
  Engine e = small();
  e.generate(4, 1, 1);
  e.set_grid(1e3, 0, 0, 0, 0, 0);  // Δt = 0.05·2·sqrt(m/kn) ≈ 5.1e-3 s: 5 strain a cycle
  expect_refused([&] { e.cycle(1); }, "the strain rate ed11 = 1000 strains the cell by 5.1");
  e.set_grid(0, 0, 0, 0, 0, 0);
  ServoTargets t;
  t.s0 = -1e5;
  t.s33 = -2e5;
  expect_refused([&] { e.cycle(1, t); }, "S0 servos the mean of all three normal stresses");
  ServoTargets u;
  u.s1ms2 = 0;
  u.s22 = 0;
  expect_refused([&] { e.cycle(1, u); }, "S1MS2 servos the mean of s11 and s22");
  ServoTargets w;
  w.s11 = kNan;
  expect_refused([&] { e.cycle(1, w); }, "servo target S11 is not finite");
  EXPECT_EQ(e.cycle_count(), 0);
  // a cell strained 0.5 % a cycle stops when an edge passes 1000 times its START value
  e.set_grid(1, 0, 0, 0, 0, 0);
  const double strain = e.time_step();
  try {
    e.cycle(100000);
    FAIL() << "the cell grew without bound";
  } catch (const NumericalError& err) {
    EXPECT_NE(std::string(err.what()).find("the cell edge lx"), std::string::npos) << err.what();
    // e^(strain·n) = 1000
    EXPECT_NEAR(static_cast<double>(err.cycle()), std::log(1000.0) / std::log1p(strain), 2.0);
  }
}

TEST(EngineChecks, GenerateRefusesAnOverfullCellAtOnce) {
  Engine e(200, 200, 200, 27, 100000, 1);
  e.set_radius(1, 10);
  try {
    e.generate(2000, 1, 1);  // 1.05 of the cell
    FAIL();
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("would fill 1.05 of the cell's volume"), std::string::npos) << err.what();
  }
  EXPECT_EQ(e.particle_count(), 0);
  try {
    e.generate(1000, 1, 1, 1000);  // 0.52: random placement jams first
    FAIL();
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("1000 candidates in a row overlapped"), std::string::npos) << err.what();
  }
  EXPECT_GT(e.particle_count(), 500);  // close to the jam, 0.38 of the cell ≈ 730
  EXPECT_LT(e.particle_count(), 1000);
}

TEST(EngineChecks, StopFlagEndsCycleAfterOneMore) {
  Engine e = small();
  e.generate(4, 1, 1);
  std::atomic<int> stop{0};
  e.set_stop_flag(&stop);
  EXPECT_EQ(e.cycle(10), 10);
  stop = 2;
  EXPECT_EQ(e.cycle(1000), 1);
  EXPECT_EQ(e.cycle_count(), 11);
  EXPECT_EQ(e.measure().cycle, 11);
  e.set_stop_flag(nullptr);
  EXPECT_EQ(e.cycle(5), 5);
}

}  // namespace
}  // namespace asbal::dem
