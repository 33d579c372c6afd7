// The engine's cycle: time-step rule, cell compounding of the dissertation's decks, energy
// conservation, determinism (seed, capture/restore, serialization, threads) and the guards.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dem/engine.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

using testing::kSanitized;

// The materials of Example 1 (examples/example1_150.dat) and `large`, `small` spheres of its two
// sizes (radius 15 and 10 mm), generated in that order.
void example1_materials(Engine& e, int large, int small) {
  e.set_radius(1, 10);
  e.set_radius(2, 15);
  if (large > 0) e.generate(large, 2, 1);
  if (small > 0) e.generate(small, 1, 1);
  e.set_shear(1, 1, 1e8, {2e6, 2e5, 2e4, 2e2});
  e.set_normal(1, 1, 2e8, {2e6, 2e5, 2e4, 2e2});
  e.set_friction(1, 1, 1, 0);
  e.set_cohesion(1, 1, 0, 1e5, 0.4);
  e.set_damping(0.5, 0.25, true, false);
  e.set_density(1, 1000);
  e.set_density(2, 1000);
  e.set_fraction(0.05);
}

// Example 1 of the dissertation, up to its first GRID.
Engine example1(bool particles) {
  Engine e(200, 200, 200, 27, 152, 1);
  example1_materials(e, particles ? 50 : 0, particles ? 100 : 0);
  return e;
}

// Example 2 (examples/example2_512.dat), up to its first GRID.
Engine example2(bool particles) {
  Engine e(50, 50, 100, 16, 514, 1);
  e.set_radius(1, 3);
  if (particles) e.generate(512, 1, 1);
  e.set_shear(1, 1, 1e8, {2e1, 2e1, 2e1, 2e1});
  e.set_normal(1, 1, 2e8, {2e1, 2e1, 2e1, 2e1});
  e.set_friction(1, 1, 0.7, 0);
  e.set_cohesion(1, 1, 0, 0, 0);
  e.set_damping(0.5, 0.25, true, false);
  e.set_density(1, 2230);
  e.set_fraction(0.05);
  return e;
}

TEST(EngineTimeStep, DissertationValues) {
  // §3.4.1.4: 1.4472e-2 s (Example 1), 3.5511e-3 s (Example 2 compaction, kn 2e8), 3.1762e-3 s
  // (Example 2 test, kn 2.5e8); the printed digits must be reproduced (half a unit of the last digit).
  Engine e1 = example1(true);
  EXPECT_NEAR(e1.time_step(), 1.4472e-2, 0.5e-6);
  Engine e2 = example2(false);
  EXPECT_NEAR(e2.time_step(), 3.5511e-3, 0.5e-7);
  e2.set_normal(1, 1, 2.5e8, {2e9, 2e7, 2e5, 2e5});
  EXPECT_NEAR(e2.time_step(), 3.1762e-3, 0.5e-7);
  e2.set_fraction(0.1);  // recomputed when the fraction changes
  EXPECT_NEAR(e2.time_step(), 2 * 3.1762e-3, 1e-7);
}

TEST(EngineCell, Example1CompactionGives118_78Cube) {
  // The deck's GRID/CYCLE sequence: 1000 cycles at −2e-2, 1000 at −1e-2, 1200 at −5e-3, 1800 at rest.
  // The cell is kinematic under GRID, so no particles are needed. Printed 118.78 mm (±0.005).
  Engine e = example1(false);
  e.set_grid(-2e-2, -2e-2, -2e-2, 0, 0, 0);
  e.cycle(1000);
  e.set_grid(-1e-2, -1e-2, -1e-2, 0, 0, 0);
  e.cycle(1000);
  e.set_grid(-5e-3, -5e-3, -5e-3, 0, 0, 0);
  e.cycle(1200);
  e.set_grid(0, 0, 0, 0, 0, 0);
  e.cycle(1800);
  EXPECT_EQ(e.cycle_count(), 5000);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.cell()[k], 118.78, 0.005);
}

TEST(EngineCell, Example2CompactionGives35_05x35_05x76_07) {
  // 1000 cycles at (−0.1, −0.1, −0.05), 1800 at (0, 0, −1.5e-2), the rest at zero rate; ±0.005 mm.
  Engine e = example2(false);
  e.set_grid(-1e-1, -1e-1, -5e-2, 0, 0, 0);
  e.cycle(1000);
  e.set_grid(0, 0, -1.5e-2, 0, 0, 0);
  e.cycle(1800);
  e.set_grid(0, 0, 0, 0, 0, 0);
  e.cycle(2000);
  EXPECT_NEAR(e.cell().x(), 35.05, 0.005);
  EXPECT_NEAR(e.cell().y(), 35.05, 0.005);
  EXPECT_NEAR(e.cell().z(), 76.07, 0.005);
  // strains are Σ ė Δt: e11 = −0.1·1000·Δt
  EXPECT_NEAR(e.measure().e11, -0.1 * 1000 * 3.5511e-3, 1e-6);
}

TEST(EngineEnergy, ElasticFrictionlessAssemblyConservesEnergy) {
  // 1000 spheres placed without overlap, then grown by 10 %: the overlaps' elastic energy turns into
  // motion. Undamped, frictionless, linear springs: the leapfrog invariant
  // E_n = Σ ½ m v(n−½)·v(n+½) + Σ ½ kn δ(x_n)² stays constant up to contact onsets; 1e-3 relative.
  // 10,000 cycles; FRACTION 0.02. Under sanitizers 200 spheres and 300 cycles (about 3 periods of a
  // contact oscillation), to stay within seconds.
  const int n = kSanitized ? 200 : 1000;
  const double edge = 30 * std::cbrt(n / 1000.0);
  Engine e(edge, edge, edge, 0, n, 7);
  e.set_radius(1, 1.0);
  e.generate(n, 1, 1);
  e.set_radius(1, 1.1);
  e.set_density(1, 1.0);
  e.set_normal(1, 1, 100.0, {});
  e.set_fraction(0.02);  // the error scales as Δt²: 3.5e-3 at the decks' 0.05, 5.2e-4 at 0.02, 9e-5 at 0.01
  e.set_contact_law(std::make_shared<testing::ElasticLaw>());
  const long cycles = kSanitized ? 300 : 10000;
  const double kn = 100.0;
  LargeVector<Vec3> v_prev(n, Vec3::Zero());
  double e0 = 0, worst = 0, ke_max = 0;
  for (long c = 0; c < cycles; ++c) {
    e.cycle(1);
    const Particles& p = e.particles();
    double ke = 0, pe = 0;
    for (int i = 0; i < n; ++i) ke += 0.5 * p.mass[i] * v_prev[i].dot(p.vel[i]);
    for (const ContactView& cv : e.contacts())
      if (cv.gap < 0) pe += 0.5 * kn * cv.gap * cv.gap;
    v_prev = p.vel;
    const double total = ke + pe;
    if (c == 0) e0 = total;
    worst = std::max(worst, std::abs(total - e0));
    ke_max = std::max(ke_max, ke);
  }
  EXPECT_GT(e0, 0);
  EXPECT_GT(ke_max, 0.5 * e0);  // the energy really moved into the motion
  EXPECT_LT(worst / e0, 1e-3);
}

// A small compacted-and-tested run with the real "asbal" law (binder, friction, servo).
// Under sanitizers the run lengths below are divided by kShorter.
constexpr long kShorter = kSanitized ? 10 : 1;

void run_sample(Engine& e, long cycles) {
  const long chunk = 100 / kShorter, compaction = 300 / kShorter;
  for (long c = 0; c < cycles; c += chunk) {
    if (c < compaction) {
      e.set_grid(-2e-2, -2e-2, -2e-2, 0, 0, 0);
      e.cycle(chunk);
    } else {
      if (c == compaction) {
        e.set_gain(5e-8, 3e-3);
        e.set_grid(0, 0, -1e-3, 0, 0, 0);
      }
      ServoTargets t;
      t.s0 = -2e4;
      e.cycle(chunk, t);
    }
  }
}

Engine small_sample(std::uint64_t seed) {
  Engine e(140, 140, 140, 0, 200, seed);
  example1_materials(e, 20, 100);
  return e;
}

TEST(EngineDeterminism, SameSeedSameStateAfter1000Cycles) {
  Engine a = small_sample(42), b = small_sample(42), c = small_sample(43);
  run_sample(a, 1000 / kShorter);
  run_sample(b, 1000 / kShorter);
  c.cycle(1);
  EXPECT_GT(a.measure().n_force, 0);  // the sample is in contact: the test exercises the law
  EXPECT_TRUE(a.serialize() == b.serialize());  // bitwise
  EXPECT_NE(a.particles().pos[0], c.particles().pos[0]);
}

TEST(EngineDeterminism, CaptureRestoreAndSerializationContinueBitwise) {
  Engine a = small_sample(5);
  run_sample(a, 500 / kShorter);
  const EngineState mid = a.capture();
  const std::vector<std::uint8_t> bytes = a.serialize();
  ServoTargets t;
  t.s0 = -2e4;
  a.cycle(500 / kShorter, t);
  const auto end = a.serialize();
  a.restore(mid);
  a.cycle(500 / kShorter, t);
  EXPECT_TRUE(a.serialize() == end);
  Engine fresh(1, 1, 1, 0, 0, 0);
  fresh.deserialize(bytes);
  fresh.cycle(500 / kShorter, t);
  EXPECT_TRUE(fresh.serialize() == end);
}

TEST(EngineDeterminism, OneAndTwoThreadsBitwiseIdentical) {
  Engine a = small_sample(9), b = small_sample(9);
  b.set_threads(2);
  run_sample(a, 600 / kShorter);
  run_sample(b, 600 / kShorter);
  EXPECT_TRUE(a.serialize() == b.serialize());
}

TEST(EngineSerialization, MalformedBytesAreRejected) {
  Engine a = small_sample(1);
  auto bytes = a.serialize();
  bytes.resize(bytes.size() / 2);
  Engine b(1, 1, 1, 0, 0, 0);
  EXPECT_THROW(b.deserialize(bytes), std::runtime_error);
  bytes[0] = 'X';
  EXPECT_THROW(b.deserialize(bytes), std::runtime_error);
}

Engine two_spheres(double distance) {
  Engine e(20, 20, 20, 0, 2, 0);
  e.set_radius(1, 1);
  e.set_density(1, 1);
  e.set_normal(1, 1, 1, {});
  e.create({5, 5, 5}, 1, 1);
  e.create({5 + distance, 5, 5}, 1, 1);
  return e;
}

TEST(EngineGuards, OverlapNamesContactParticlesAndCycle) {
  Engine e = two_spheres(1.0);  // overlap 1.0 = the radius, beyond the default limit 0.5
  e.set_contact_law(std::make_shared<testing::ElasticLaw>());
  try {
    e.cycle(10);
    FAIL() << "no guard";
  } catch (const NumericalError& err) {
    EXPECT_EQ(err.cycle(), 1);
    EXPECT_EQ(err.contact(), 0);
    EXPECT_NE(std::string(err.what()).find("cycle 1: contact 1 (particles 1 and 2): overlap 1"), std::string::npos)
        << err.what();
  }
}

TEST(EngineGuards, ParticleMovingMoreThanItsRadius) {
  Engine e = two_spheres(5.0);
  const double dt = e.time_step();
  e.set_gravity({0, 0, 0.6 / (dt * dt)});  // v·dt grows by 0.6 a step: the radius is passed in cycle 2
  try {
    e.cycle(10);
    FAIL() << "no guard";
  } catch (const NumericalError& err) {
    EXPECT_EQ(err.cycle(), 2);
    EXPECT_EQ(err.particle(), 0);
    EXPECT_NE(std::string(err.what()).find("cycle 2: particle 1 moved 1"), std::string::npos) << err.what();
  }
}

TEST(EngineGuards, NotFiniteForce) {
  Engine e = two_spheres(1.9);
  e.set_contact_law(std::make_shared<testing::NanLaw>());
  try {
    e.cycle(1);
    FAIL() << "no guard";
  } catch (const NumericalError& err) {
    EXPECT_NE(std::string(err.what()).find("particles 1 and 2): force is not finite"), std::string::npos)
        << err.what();
  }
}

TEST(EngineDamping, MassProportionalDecayIsAnalytic) {
  // A free sphere: v_n = v0·[(1 − αΔt/2)/(1 + αΔt/2)]^n with α = 2·frac·(2π·freq); 1e-12 relative.
  Engine e = two_spheres(10.0);
  e.set_damping(0.5, 0.25, true, false);
  e.set_velocity(0, {0.01, 0, 0}, {0, 0, 0.02});
  const int n = 40;
  e.cycle(n);
  const double h = e.time_step(), alpha = 2 * 0.5 * (2 * M_PI * 0.25);
  const double f = std::pow((1 - 0.5 * alpha * h) / (1 + 0.5 * alpha * h), n);
  EXPECT_NEAR(e.particles().vel[0].x(), 0.01 * f, 1e-12 * 0.01);
  EXPECT_NEAR(e.particles().spin[0].z(), 0.02 * f, 1e-12 * 0.02);
}

TEST(EngineDamping, StiffnessProportionalDampingDissipatesACollision) {
  // Head-on collision of two spheres on frictionless linear springs: without damping the relative
  // speed comes back to 1e-3 relative; with β = 2·frac/(2π·freq) on Type I contacts it comes back slower.
  auto rebound = [](bool stiff) {
    Engine e = two_spheres(2.02);
    e.set_fraction(0.02);
    e.set_contact_law(std::make_shared<testing::ElasticLaw>());
    e.set_damping(0.05, 1.0 / (2 * M_PI), false, stiff);  // β = 0.1 s; contact period about 9 s
    e.set_velocity(0, {1e-3, 0, 0}, Vec3::Zero());
    e.set_velocity(1, {-1e-3, 0, 0}, Vec3::Zero());
    e.cycle(3000);
    EXPECT_EQ(e.contact_count(), 0);  // apart again
    return (e.particles().vel[1] - e.particles().vel[0]).x() / 2e-3;
  };
  EXPECT_NEAR(rebound(false), 1.0, 1e-3);
  EXPECT_LT(rebound(true), 0.99);
}

TEST(EngineGeneration, ReproducibleAndWithoutOverlaps) {
  // Same seed → same positions; GEN SEED shifts the stream; no two spheres overlap (exact check).
  Engine a = example2(true), b = example2(true);
  EXPECT_EQ(a.particles().pos, b.particles().pos);
  Engine c(50, 50, 100, 16, 514, 1);
  c.set_radius(1, 3);
  c.discard_random(3);
  c.generate(511, 1, 1);
  EXPECT_EQ(c.particles().pos[0], a.particles().pos[1]);  // one candidate = three draws
  const auto& p = a.particles();
  ASSERT_EQ(p.size(), 512);
  double closest = 1e9;
  for (int i = 0; i < p.size(); ++i)
    for (int j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.pos[j] - p.pos[i];
      for (int k = 0; k < 3; ++k) d[k] -= std::round(d[k] / a.cell()[k]) * a.cell()[k];
      closest = std::min(closest, d.norm());
    }
  EXPECT_GE(closest, 6.0);
  EXPECT_THROW(a.generate(10, 1, 1), std::invalid_argument);  // capacity 514
  Engine full(10, 10, 10, 0, 100, 1);
  full.set_radius(1, 2);
  EXPECT_THROW(full.generate(100, 1, 1, 50), std::runtime_error);  // cannot fit
}

}  // namespace
}  // namespace asbal::dem
