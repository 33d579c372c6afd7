// The test set-up (lab/test_setup.hpp) and the schedule's rules (lab/dm_schedule.hpp, the quasi-static
// step): the binder set at a temperature against the model's own series, the lateral servo on a
// compacted specimen against the same test with the lateral strains held, the quasi-static rule's
// step and density, the inertia check on a lattice (affine: inertia cannot enter), and bad input.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "lab/dm_schedule.hpp"
#include "lab/specimen.hpp"
#include "lab/test_setup.hpp"

using namespace asbal;

namespace {
const std::string kWlf = std::string(ASBAL_SOURCE_DIR) + "/data/aab1_binder_model_wlf.json";
const std::string kFree = std::string(ASBAL_SOURCE_DIR) + "/data/aab1_binder_model.json";

// A simple cubic lattice of spheres joined by binder bridges (as tests/lab/test_dynamic_modulus.cpp).
dem::Engine lattice() {
  constexpr double R = 1.0, a = 2.05;
  dem::Engine e(3 * a, 3 * a, 3 * a, 1, 27, 1);
  e.set_radius(1, R);
  e.set_density(1, 1000);
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) e.create({(x + 0.5) * a, (y + 0.5) * a, (z + 0.5) * a}, 1, 1);
  const rheology::Burgers b{1e6, 2e4, 5e5, 1e5};
  e.set_normal(1, 1, 1e7, b);
  e.set_shear(1, 1, 5e6, b);
  e.set_friction(1, 1, 0.5, 10.0);
  e.set_cohesion(1, 1, 0, 1e12, 0.1);
  e.set_binder_tension(true);
  e.set_fraction(0.05);
  return e;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& x) {
    return x.what();
  }
  return "(no error)";
}
}  // namespace

TEST(TestSetup, TheBinderAtATemperatureIsTheModelsSeriesShifted) {
  auto e = lattice();
  const auto b = lab::load_binder_for({kWlf, 37.8, 2.5}, {37.8});
  (void)lab::set_binder_at(e, b, 37.8);
  const auto& p = e.surface_pair(1, 1);
  const double a = std::pow(10.0, b.model.log_shift(37.8));
  ASSERT_EQ(p.pn.n, static_cast<int>(b.model.prony.terms.size()));
  for (int j = 0; j < p.pn.n; ++j) {
    const auto& t = b.model.prony.terms[static_cast<std::size_t>(j)];
    EXPECT_NEAR(p.pn.k[static_cast<std::size_t>(j)], 2.5 * t.strength_Pa, 1e-12 * t.strength_Pa);
    EXPECT_NEAR(p.pn.tau[static_cast<std::size_t>(j)], a * t.time_s, 1e-12 * a * t.time_s);
  }
  EXPECT_EQ(e.settings().constants_mode, dem::ConstantsMode::FromBinderFilm);
}

TEST(TestSetup, ATemperatureOutsideTheModelsShiftLawOrABadMasticNamesTheOption) {
  // AAB-1's free shifts cover 5-35 C only
  EXPECT_NE(error_of([] { (void)lab::load_binder_for({kFree, 25, 1}, {-10}); }).find("--temperature -10"), std::string::npos);
  EXPECT_NE(error_of([] { (void)lab::load_binder_for({kWlf, 25, 0}, {25}); }).find("--mastic"), std::string::npos);
  EXPECT_NE(error_of([] { (void)lab::load_binder_for({kWlf, 25, 1}, {-200}); }).find("--temperature"), std::string::npos);
  EXPECT_EQ(error_of([] { (void)lab::load_binder_for({kWlf, 25, 1}, lab::kT342TemperaturesC); }), "(no error)");
}

TEST(TestSetup, TheQuasiStaticRuleGivesTheStepAndTheDensity) {
  auto e = lattice();
  for (double f : {25.0, 0.1}) {
    const auto q = lab::quasi_static_step(e, f, 200, 0.2);
    EXPECT_DOUBLE_EQ(q.dt, 1 / (200 * f));
    // the step at the scaled density, at the step fraction, is the rule's step: 0.2 · 2 sqrt(m'/k)
    const double m = 1000 * q.density_factor * 4.0 / 3 * std::numbers::pi;
    EXPECT_NEAR(0.2 * 2 * std::sqrt(m / 1e7), q.dt, 1e-12 * q.dt);
  }
  // the density scales as 1/f²: the same fraction of the particle's frequency at every f
  EXPECT_NEAR(lab::quasi_static_step(e, 0.1, 200, 0.2).density_factor / lab::quasi_static_step(e, 25, 200, 0.2).density_factor,
              250.0 * 250.0, 1e-6 * 250 * 250);
  EXPECT_NE(error_of([&] { (void)lab::quasi_static_step(e, 0, 200, 0.2); }).find("--frequency"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)lab::quasi_static_step(e, 1, 200, 0.5); }).find("--step-fraction"), std::string::npos);
}

TEST(TestSetup, TheInertiaCheckOnALatticeFindsNoInertia) {
  // Every particle of a perfect lattice follows the affine field: the mass cannot change |E*|.
  lab::ScheduleOptions o;
  o.frequencies_Hz = {25, 1};
  o.cycles = 3, o.test.fit_cycles = 2, o.inertia_check_cycles = 3;
  o.test.lateral_servo = false;
  const auto r = lab::run_schedule(lattice(), nullptr, o);
  ASSERT_EQ(r.checks.size(), 1u);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_LT(std::abs(r.checks[0].change()), 1e-6);
  EXPECT_EQ(r.points[0].cycles, 3);
  EXPECT_DOUBLE_EQ(r.points[1].r.dt, 1 / 200.0);
  // a check above the tolerance doubles the steps per period, at most max_doublings times
  auto strict = o;
  strict.inertia_tolerance = 1e-300, strict.max_doublings = 2, strict.frequencies_Hz = {1};
  const auto s = lab::run_schedule(lattice(), nullptr, strict);
  ASSERT_EQ(s.checks.size(), 3u);
  EXPECT_EQ(s.checks[2].steps_per_period, 800);
  EXPECT_DOUBLE_EQ(s.points[0].r.dt, 1 / 800.0);
  EXPECT_NE(error_of([&] {
              auto p = o;
              p.frequencies_Hz = {-1};
              (void)lab::run_schedule(lattice(), nullptr, p);
            }).find("--frequency -1"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              auto p = o;
              p.test.strain_amplitude = 0.01;
              (void)lab::run_schedule(lattice(), nullptr, p);
            }).find("--amplitude"),
            std::string::npos);
}

TEST(TestSetup, TheLateralServoHoldsZeroOnACompactedSpecimen) {
  lab::SpecimenOptions so;
  so.particles = 700, so.strain_per_cycle = 2e-4, so.rest_cycles = 200;
  const auto s = lab::build_specimen({lab::read_gradation_file(std::string(ASBAL_SOURCE_DIR) + "/data/gradations/dense_12.5mm.csv")}, so);
  const auto b = lab::load_binder_for({kWlf, 21.1, 1}, {21.1});
  lab::DynamicModulusOptions o;
  o.frequency_Hz = 10, o.cycles = 3, o.fit_cycles = 2;
  auto run = [&](bool servo) {
    dem::Engine e = s.engine;
    e.set_binder_tension(true);
    (void)lab::set_binder_at(e, b, 21.1);
    o.lateral_servo = servo;
    return lab::dynamic_modulus(e, o);
  };
  const auto held = run(true), fixed = run(false);
  std::printf("lateral rms / axial stress amplitude: servo %.4f, lateral strains held %.4f\n",
              held.lateral_rms_Pa / held.stress_amplitude_Pa, fixed.lateral_rms_Pa / fixed.stress_amplitude_Pa);
  EXPECT_LT(held.lateral_rms_Pa, 0.01 * held.stress_amplitude_Pa);
  EXPECT_GT(fixed.lateral_rms_Pa, 0.1 * fixed.stress_amplitude_Pa);  // what the servo takes away
  EXPECT_GT(held.lateral_stiffness_Pa, 0);
}
