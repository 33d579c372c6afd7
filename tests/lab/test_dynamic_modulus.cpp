// The dynamic-modulus driver on a lattice whose answer is known: a simple cubic array of spheres joined
// by binder bridges only (Type II, gap < Lmin). Under axial strain each z bridge carries K*(ω)·a·ε33 and
// the stress is σ33 = K*(ω) 2R ε33 / a², so E* = 2R K*(ω)/a² with K* the Burgers element's complex
// stiffness; the x and y bridges are not strained (the lattice has no Poisson coupling).
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "lab/dynamic_modulus.hpp"

using namespace asbal;

namespace {
constexpr double R = 1.0, gap = 0.05, a = 2 * R + gap;
const rheology::Burgers kBinder{1e6, 2e4, 5e5, 1e5};  // contact Km, Cm, Kk, Ck (force/length, force·time/length)

// The density sets the engine's time step to period/200 at the frequency; a perfect lattice in a periodic
// cell follows the affine field exactly (every particle alike), so the mass changes nothing else.
dem::Engine lattice(int k, double f) {
  dem::Engine e(k * a, k * a, k * a, 1, k * k * k, 1);
  e.set_radius(1, R);
  const double dt = 1 / (200 * f), kn = 1e7, fraction = 0.05;
  const double m = kn * std::pow(dt / (2 * fraction), 2);
  e.set_density(1, m / (4.0 / 3 * std::numbers::pi * R * R * R));
  for (int z = 0; z < k; ++z)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x) e.create({(x + 0.5) * a, (y + 0.5) * a, (z + 0.5) * a}, 1, 1);
  e.set_normal(1, 1, 1e7, kBinder);
  e.set_shear(1, 1, 5e6, kBinder);
  e.set_friction(1, 1, 0.5, 10.0);
  e.set_cohesion(1, 1, 0, 1e12, 0.1);  // Lmin 0.1 > gap: every neighbour is a Type II bridge
  e.set_binder_tension(true);           // the bridge pulls as it pushes: the linear element
  e.set_fraction(0.05);
  return e;
}

std::complex<double> burgers(const rheology::Burgers& b, double w) {
  const double p1 = b.eta1 / b.E1 + b.eta1 / b.E2 + b.eta2 / b.E2, p2 = b.eta1 * b.eta2 / (b.E1 * b.E2);
  const double q1 = b.eta1, q2 = b.eta1 * b.eta2 / b.E2;
  return std::complex<double>(-q2 * w * w, q1 * w) / std::complex<double>(1 - p2 * w * w, p1 * w);
}
}  // namespace

TEST(DynamicModulus, LatticeOfBinderBridgesGivesTheAnalyticModulusAtThreeFrequencies) {
  for (double f : {0.5, 5.0, 25.0}) {
    auto e = lattice(3, f);
    lab::DynamicModulusOptions o;
    o.frequency_Hz = f;
    o.cycles = 6, o.fit_cycles = 3;
    o.lateral_servo = false;
    const auto r = lab::dynamic_modulus(e, o);
    const auto E = 2 * R * burgers(kBinder, 2 * std::numbers::pi * f) / (a * a);
    EXPECT_EQ(r.steps, 200 * o.cycles);
    SCOPED_TRACE(testing::Message() << f << " Hz: |E*| " << r.E_star_Pa << " (analytic " << std::abs(E) << "), phase "
                                    << r.phase_deg << " (" << std::arg(E) * 180 / std::numbers::pi << ")");
    std::printf("%g Hz: |E*|/analytic %.6f, phase %.4f deg (analytic %.4f)\n", f, r.E_star_Pa / std::abs(E), r.phase_deg,
                std::arg(E) * 180 / std::numbers::pi);
    EXPECT_NEAR(r.E_star_Pa / std::abs(E), 1.0, 0.01);
    EXPECT_NEAR(r.phase_deg, std::arg(E) * 180 / std::numbers::pi, 0.5);
    EXPECT_NEAR(r.strain_amplitude, o.strain_amplitude, 1e-3 * o.strain_amplitude);
  }
}

TEST(DynamicModulus, RefusesAFrequencyOrAnAmplitudeOutOfRange) {
  auto e = lattice(3, 1.0);
  lab::DynamicModulusOptions o;
  o.frequency_Hz = 0;
  EXPECT_THROW((void)lab::dynamic_modulus(e, o), std::invalid_argument);
  o.frequency_Hz = 1, o.strain_amplitude = 0.01;
  EXPECT_THROW((void)lab::dynamic_modulus(e, o), std::invalid_argument);
}

TEST(DynamicModulus, SinusoidFitRecoversAmplitudePhaseAndDrift) {
  std::vector<double> t, y;
  const double w = 2 * std::numbers::pi * 3;
  for (int i = 0; i < 400; ++i) {
    t.push_back(1.0 + i * 1e-3);
    y.push_back(2.0 + 0.5 * t.back() + 3 * std::sin(w * t.back() + 0.3));
  }
  const auto s = lab::fit_sinusoid(t, y, w);
  EXPECT_NEAR(std::hypot(s.sin_c, s.cos_c), 3.0, 1e-9);
  EXPECT_NEAR(std::atan2(s.cos_c, s.sin_c), 0.3, 1e-9);
  EXPECT_NEAR(s.drift, 0.5, 1e-9);
}
