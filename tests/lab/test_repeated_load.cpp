// The repeated-load driver on the lattice of binder bridges (lattice.hpp): the axial stress follows the
// haversine within the stated error, and the strains are those of the bridge's Burgers element under
// the pulses, integrated here independently (RK4 at a hundredth of the engine's step): the spring's
// σ/Km, the Maxwell dashpot's ∫σ dt/Cm (the permanent strain: σd t_load/2 a cycle), the Kelvin unit's
// Ck ẋ + Kk x = σ; all × a²/2R.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "lab/repeated_load.hpp"
#include "lattice.hpp"

using namespace asbal;

namespace {
struct Expected {
  std::vector<double> permanent, peak;  // per cycle, lattice strains
};

Expected burgers_under_pulses(const asbal::testing::Lattice& L, const lab::RepeatedLoadOptions& o, int cycles) {
  const auto& b = L.binder;
  const double h = o.schedule.load_s / o.schedule.steps_per_load / 100, period = o.schedule.load_s + o.schedule.rest_s;
  const long n = std::lround(period / h);
  auto sigma = [&](double t) { return lab::haversine(std::fmod(t, period), o.schedule.load_s, o.deviator_Pa); };
  auto f = [&](double t, const double y[2], double dy[2]) {  // y = (Maxwell dashpot, Kelvin) bridge strains per force
    dy[0] = sigma(t) / b.eta1;
    dy[1] = (sigma(t) - b.E2 * y[1]) / b.eta2;
  };
  Expected x;
  double y[2] = {0, 0}, t = 0;
  for (int c = 0; c < cycles; ++c) {
    double peak = 0;
    for (long k = 0; k < n; ++k) {
      double k1[2], k2[2], k3[2], k4[2], yt[2];
      f(t, y, k1);
      for (int i = 0; i < 2; ++i) yt[i] = y[i] + h / 2 * k1[i];
      f(t + h / 2, yt, k2);
      for (int i = 0; i < 2; ++i) yt[i] = y[i] + h / 2 * k2[i];
      f(t + h / 2, yt, k3);
      for (int i = 0; i < 2; ++i) yt[i] = y[i] + h * k3[i];
      f(t + h, yt, k4);
      for (int i = 0; i < 2; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
      t += h;
      peak = std::max(peak, L.lattice_factor() * (sigma(t) / b.E1 + y[0] + y[1]));
    }
    x.permanent.push_back(L.lattice_factor() * (y[0] + y[1]));
    x.peak.push_back(peak);
  }
  return x;
}
}  // namespace

TEST(RepeatedLoad, HaversineStressAndBurgersStrainsOnTheLattice) {
  const asbal::testing::Lattice L;
  auto e = L.build(3, 1e-3);
  lab::RepeatedLoadOptions o;
  o.deviator_Pa = 200;  // 0.1 % permanent strain a cycle: the gaps (2.4 %) stay open
  o.max_cycles = 6;
  o.schedule.control.beta = 1;  // the drift (the Maxwell unit's relaxation, 5 % a step) followed at once
  const auto r = lab::repeated_load(e, o);
  ASSERT_EQ(r.cycles.size(), 6u);
  EXPECT_EQ(r.stop_reason, "cycles");
  EXPECT_NEAR(r.dt, 1e-3, 1e-12);
  EXPECT_EQ(r.steps_per_cycle, 1000);
  const auto x = burgers_under_pulses(L, o, 6);
  const auto rate = lab::permanent_strain_rate(r.cycles);
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const auto& c = r.cycles[i];
    std::printf("cycle %d: permanent %.6e (expected %.6e), peak %.6e (%.6e), peak stress %.2f Pa, error %.3f Pa, "
                "lateral %.3f Pa\n", c.cycle, c.permanent_strain, x.permanent[i], c.peak_strain, x.peak[i],
                c.peak_stress_Pa, c.stress_error_Pa, c.lateral_error_Pa);
    EXPECT_NEAR(c.permanent_strain / x.permanent[i], 1.0, 1e-2) << "cycle " << c.cycle;
    EXPECT_NEAR(c.peak_strain / x.peak[i], 1.0, 1e-2) << "cycle " << c.cycle;
    EXPECT_NEAR(c.peak_stress_Pa, o.deviator_Pa, 1e-2 * o.deviator_Pa);
    EXPECT_LT(c.stress_error_Pa, 1e-2 * o.deviator_Pa);  // the haversine followed within 1 % of its peak
    EXPECT_LT(c.lateral_error_Pa, 1e-3 * o.deviator_Pa);
    if (i > 0) {
      EXPECT_GT(c.permanent_strain, r.cycles[i - 1].permanent_strain);
      // the Maxwell dashpot's σd t_load/2 a cycle once the Kelvin unit recovers within each rest
      EXPECT_NEAR(rate[i] / (L.lattice_factor() * o.deviator_Pa * 0.05 / L.binder.eta1), 1.0, 2e-2);
    }
  }
  ASSERT_TRUE(r.flow.has_value());
  EXPECT_LT(r.flow->rms, 1e-2 * r.cycles.back().permanent_strain);
}

TEST(RepeatedLoad, StopsAtThePermanentStrainOrTheCycles) {
  asbal::testing::Lattice L;
  L.gap = 0.2, L.lmin = 0.3;                 // the gaps close only beyond 9 % strain
  L.binder.eta1 = 2.42e4;                    // about 1 % permanent strain a cycle at 2 kPa
  auto e = L.build(3, 1e-3);
  lab::RepeatedLoadOptions o;
  o.deviator_Pa = 2e3;
  o.max_strain = 0.025;
  auto r = lab::repeated_load(e, o);
  const double per_cycle = L.lattice_factor() * o.deviator_Pa * 0.05 / L.binder.eta1;
  EXPECT_NEAR(per_cycle, 0.01, 1e-4);
  EXPECT_EQ(r.stop_reason, "strain");
  ASSERT_EQ(r.cycles.size(), 3u);
  EXPECT_GE(r.cycles.back().permanent_strain, o.max_strain);
  EXPECT_LT(r.cycles[1].permanent_strain, o.max_strain);
  EXPECT_FALSE(r.flow.has_value());          // fewer than six cycles: no fit

  auto e2 = L.build(3, 1e-3);
  o.max_strain = 0.5, o.max_cycles = 2;
  r = lab::repeated_load(e2, o);
  EXPECT_EQ(r.stop_reason, "cycles");
  EXPECT_EQ(r.cycles.size(), 2u);
}

TEST(RepeatedLoad, HaversineAndStrainRate) {
  EXPECT_DOUBLE_EQ(lab::haversine(0.05, 0.1, 600e3), 600e3);
  EXPECT_NEAR(lab::haversine(0.025, 0.1, 600e3), 300e3, 1e-9);
  EXPECT_EQ(lab::haversine(0.1, 0.1, 600e3), 0);
  EXPECT_EQ(lab::haversine(0.5, 0.1, 600e3), 0);
  std::vector<lab::PulseCycle> c(4);
  for (int i = 0; i < 4; ++i) c[i].cycle = i + 1, c[i].permanent_strain = 0.001 * (i + 1) * (i + 1);
  const auto r = lab::permanent_strain_rate(c);
  EXPECT_NEAR(r[0], 0.003, 1e-15);   // one-sided: (4 − 1)e-3 / 1
  EXPECT_NEAR(r[1], 0.004, 1e-15);   // central: (9 − 1)e-3 / 2
  EXPECT_NEAR(r[2], 0.006, 1e-15);
  EXPECT_NEAR(r[3], 0.007, 1e-15);
}

TEST(RepeatedLoad, RefusesInputOutOfRangeNamingTheOption) {
  const asbal::testing::Lattice L;
  auto refuses = [&](lab::RepeatedLoadOptions o, const std::string& option) {
    auto e = L.build(3, 1e-3);
    asbal::testing::expect_refused([&] { (void)lab::repeated_load(e, o); }, option);
  };
  lab::RepeatedLoadOptions o;
  o.deviator_Pa = -1;
  refuses(o, "--deviator");
  o = {}, o.deviator_Pa = 0;
  refuses(o, "--deviator");
  o = {}, o.confinement_Pa = std::nan("");
  refuses(o, "--confinement");
  o = {}, o.max_cycles = 0;
  refuses(o, "--cycles");
  o = {}, o.max_strain = 0.6;
  refuses(o, "--max-strain");
  o = {}, o.schedule.load_s = 0;
  refuses(o, "--load");
  o = {}, o.schedule.rest_s = -1;
  refuses(o, "--rest");
  o = {}, o.schedule.steps_per_load = 5;
  refuses(o, "--steps-per-pulse");
  o = {}, o.schedule.density_factor = -1;
  refuses(o, "--density-factor");
  o = {}, o.schedule.control.beta = 2;
  refuses(o, "--beta");
  o = {}, o.schedule.step_fraction = 0.5;
  refuses(o, "--step-fraction");
}
