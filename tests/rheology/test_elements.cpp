// Closed forms of the Chapter 2 elements against docs/model.md's printed formulas, each other and limits.
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "rheology/element_sets.hpp"
#include "rheology/elements.hpp"

namespace r = asbal::rheology;

namespace {

const r::Burgers& burgers_set(int i) { return std::get<r::Burgers>(r::table_2_1_sets()[6 + i].element); }

// docs/model.md §2.1 exactly as printed: r1, r2 from A = sqrt|p1² − 4p2|, then α, β, γ.
double printed_stress(const r::Burgers& b, double t, double s0, double rate) {
  const double p1 = b.p1(), p2 = b.p2(), q1 = b.q1(), q2 = b.q2();
  const double A = std::sqrt(std::abs(p1 * p1 - 4 * p2));
  // r2 = (p1 − A)/(2 p2) as printed cancels badly when r1 ≫ r2; the equal value 1/(p2 r1) does not.
  const double r1 = (p1 + A) / (2 * p2), r2 = 1 / (p2 * r1);
  const double alpha = q1 * rate;
  const double beta = (s0 * (p2 * r1 * r1 - p1 * r1) + rate * (q1 - q2 * r1)) / (p2 * r1 * (r1 - r2));
  const double gamma = (s0 * (p1 * r2 - p2 * r2 * r2) + rate * (q2 * r2 - q1)) / (p2 * r2 * (r1 - r2));
  return alpha + beta * std::exp(-r1 * t) + gamma * std::exp(-r2 * t);
}

double printed_relaxation(const r::Burgers& b, double t) {
  const double p2 = b.p2(), q1 = b.q1(), q2 = b.q2(), r1 = b.r1(), r2 = b.r2();
  return ((q1 - q2 * r1) * std::exp(-r1 * t) - (q1 - q2 * r2) * std::exp(-r2 * t)) / (p2 * (r2 - r1));
}

}  // namespace

TEST(Elements, BurgersRootsSatisfyCharacteristicEquation) {
  // r1 + r2 = p1/p2 and r1 r2 = 1/p2 (Vieta); relative 1e-14 (a few roundings).
  for (int i = 0; i < 3; ++i) {
    const auto& b = burgers_set(i);
    EXPECT_NEAR((b.r1() + b.r2()) / (b.p1() / b.p2()), 1.0, 1e-14);
    EXPECT_NEAR(b.r1() * b.r2() * b.p2(), 1.0, 1e-14);
    EXPECT_GT(b.r1(), b.r2());
  }
}

TEST(Elements, BurgersStressMatchesPrintedAlphaBetaGamma) {
  // The well-separated Table 2.1 roots let the printed form be evaluated directly; relative 1e-10
  // of the scale |σ0| + q1|ε̇0| (the printed β, γ lose a few digits to r1/r2 ~ 1e5).
  const double rate = 1e-3, s0 = 2.5e5;
  for (int i = 0; i < 3; ++i) {
    const auto& b = burgers_set(i);
    const double scale = s0 + b.q1() * rate;
    for (double t : {0.0, 1e-5, 1e-4, 1e-3, 0.1, 1.0, 10.0, 60.0})
      EXPECT_NEAR(b.stress_at(t, s0, rate), printed_stress(b, t, s0, rate), 1e-10 * scale) << "set " << i << " t " << t;
    // σ(0) = σ0 and σ̇(0+) = E1 ε̇0 (docs/model.md §2.1 check).
    EXPECT_DOUBLE_EQ(b.stress_at(0, s0, rate), s0);
    EXPECT_NEAR(b.stress_rate_at(0, s0, rate, b.E1 * rate), b.E1 * rate, 1e-12 * b.E1 * rate);
  }
}

TEST(Elements, BurgersStressRateIsDerivativeOfStress) {
  // Central difference, h = 1e-6 s, against the analytic σ̇; relative 1e-6 of E1 ε̇0.
  const auto& b = burgers_set(1);
  const double s0 = 1e5, rate = -2e-3, sd0 = 3e8, h = 1e-6;
  for (double t : {1e-4, 1e-3, 0.5, 5.0}) {
    const double fd = (b.stress_at(t + h, s0, rate, sd0) - b.stress_at(t - h, s0, rate, sd0)) / (2 * h);
    EXPECT_NEAR(b.stress_rate_at(t, s0, rate, sd0), fd, 1e-6 * b.E1 * std::abs(rate)) << t;
  }
}

TEST(Elements, MaxwellAndKelvinClosedForms) {
  const r::Maxwell m{1e8, 1e10};  // T = 100 s
  // σ(t) = λ ε̇ (1 − e^(−t/T)) + σ0 e^(−t/T); at t = T: λ ε̇ (1 − 1/e) + σ0/e; relative 1e-14.
  EXPECT_NEAR(m.stress_at(100, 3e5, 1e-3), 1e7 * (1 - std::exp(-1.0)) + 3e5 * std::exp(-1.0), 1e-14 * 1e7);
  EXPECT_DOUBLE_EQ(m.relaxation_modulus(0), 1e8);
  EXPECT_NEAR(m.relaxation_modulus(200), 1e8 * std::exp(-2.0), 1e-6);
  EXPECT_DOUBLE_EQ(m.creep_compliance(50), 1e-8 + 50 / 1e10);
  const r::Kelvin k{1e8, 1e10};
  EXPECT_DOUBLE_EQ(k.stress_at(10, 0.01, 1e-3), 1e8 * (0.01 + 1e-2) + 1e10 * 1e-3);
  EXPECT_NEAR(k.creep_compliance(100), (1 - std::exp(-1.0)) / 1e8, 1e-22);
  EXPECT_DOUBLE_EQ(k.relaxation_modulus(5), 1e8);
}

TEST(Elements, BurgersRelaxationModulus) {
  // Against the printed E(t) (relative 1e-10 of E1), E(0+) = E1, E(∞) = 0.
  for (int i = 0; i < 3; ++i) {
    const auto& b = burgers_set(i);
    EXPECT_NEAR(b.relaxation_modulus(0), b.E1, 1e-12 * b.E1);
    for (double t : {1e-5, 1e-4, 1e-3, 1e-2, 1.0, 10.0})
      EXPECT_NEAR(b.relaxation_modulus(t), printed_relaxation(b, t), 1e-10 * b.E1) << i << " " << t;
    EXPECT_LT(std::abs(b.relaxation_modulus(60 / b.r2())), 1e-20 * b.E1);
  }
}

TEST(Elements, BurgersRelaxationAfterStrainStepFromStatefulElement) {
  // A strain step ε0 applied over τ = 1e-12 s (r1 τ ~ 1e-8), then held: σ(t)/ε0 → E(t).
  // Tolerance 1e-6 relative to E1: the finite ramp is off by O(r1 τ).
  const auto& b = burgers_set(0);
  const double eps0 = 1e-4, tau = 1e-12;
  r::BurgersState s;
  r::advance(b, s, eps0 / tau, tau);
  EXPECT_NEAR(s.stress / eps0, b.E1, 1e-6 * b.E1);
  double t = 0;
  for (double next : {1e-5, 1e-4, 3e-4, 1e-3, 1e-2, 0.1, 1.0}) {
    r::advance(b, s, 0, next - t);
    t = next;
    EXPECT_NEAR(s.stress / eps0, b.relaxation_modulus(t), 1e-6 * b.E1) << t;
  }
}

namespace {
// Drive the exact step, over each dt, with the constant rate that returns the stress to σ exactly
// (the step is affine in the rate), after an instant elastic strain σ/E1; return the strain at `times`.
std::vector<double> creep_strain(const r::Burgers& b, double sigma, double dt, const std::vector<double>& times) {
  const double tau = 1e-12;
  r::BurgersState s;
  double strain = sigma / b.E1;
  r::advance(b, s, strain / tau, tau);
  std::vector<double> out;
  long long n = 0;
  for (double t_out : times) {
    for (; static_cast<double>(n) * dt < t_out - 0.5 * dt; ++n) {
      r::BurgersState s0 = s, s1 = s;
      r::advance(b, s0, 0, dt);
      r::advance(b, s1, 1, dt);
      const double rate = (sigma - s0.stress) / (s1.stress - s0.stress);
      r::advance(b, s, rate, dt);
      strain += rate * dt;
    }
    out.push_back(strain);
  }
  return out;
}
}  // namespace

TEST(Elements, BurgersCreepUnderConstantStressFollowsCompliance) {
  // The stress wanders within each step; the strain error is second order in dt once r1 dt < 1
  // (8e-8 relative at dt = 1e-5 s, r1 ≈ 1e4 /s); tolerance 1e-6 relative to σ J(t).
  const std::vector<double> times = {0.01, 0.1, 0.5, 1.0};
  for (int i = 0; i < 3; ++i) {
    const auto& b = burgers_set(i);
    const double sigma = 1e5;
    const auto strain = creep_strain(b, sigma, 1e-5, times);
    for (std::size_t k = 0; k < times.size(); ++k)
      EXPECT_NEAR(strain[k] / (sigma * b.creep_compliance(times[k])), 1.0, 1e-6) << i << " t " << times[k];
  }
}

TEST(Elements, BurgersComplianceAndRelaxationAreInverse) {
  // ∫0^t E(τ) J(t − τ) dτ = t for any linear viscoelastic element; Simpson with 20000 intervals,
  // relative 1e-9 (roots r1 ≈ 1.6, r2 ≈ 0.3 are resolved by the grid).
  const r::Burgers b{1, 1, 1, 2};
  for (double t : {0.5, 2.0, 5.0}) {
    const int n = 20000;
    const double h = t / n;
    double sum = 0;
    for (int k = 0; k <= n; ++k) {
      const double tau = k * h, w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      sum += w * b.relaxation_modulus(tau) * b.creep_compliance(t - tau);
    }
    EXPECT_NEAR(sum * h / 3 / t, 1.0, 1e-9) << t;
  }
}

TEST(Elements, ComplexModulusMaxwellKelvinAnalytic) {
  // Maxwell: E' = E ω²T²/(1+ω²T²), E'' = E ωT/(1+ω²T²); Kelvin: E' = E, E'' = ωη. Relative 1e-13.
  const r::Maxwell m{1e9, 1e7};
  const r::Kelvin k{1e8, 1e6};
  for (double w : {1e-2, 1.0, 100.0, 1e4}) {
    const double wT = w * m.relaxation_time(), den = 1 + wT * wT;
    const auto em = m.complex_modulus(w);
    EXPECT_NEAR(em.real(), m.E * wT * wT / den, 1e-13 * m.E);
    EXPECT_NEAR(em.imag(), m.E * wT / den, 1e-13 * m.E);
    EXPECT_NEAR(std::arg(em), std::atan2(1.0, wT), 1e-13);
    const auto dm = r::dynamic_modulus(r::Element{m}, w);
    EXPECT_NEAR(dm.storage, m.E * wT * wT / den, 1e-13 * m.E);
    EXPECT_NEAR(dm.loss, m.E * wT / den, 1e-13 * m.E);
    EXPECT_NEAR(dm.magnitude, m.E * wT / std::sqrt(den), 1e-13 * m.E);
    EXPECT_NEAR(dm.phase_deg, std::atan2(1.0, wT) * 180 / std::numbers::pi, 1e-11);
    const auto ek = k.complex_modulus(w);
    EXPECT_DOUBLE_EQ(ek.real(), k.E);
    EXPECT_DOUBLE_EQ(ek.imag(), w * k.eta);
  }
}

TEST(Elements, ComplexModulusBurgersLimitsAndRelaxationTransform) {
  const r::Burgers b{1e9, 1e7, 1e5, 1e5};  // Table 2.3
  // ω → ∞: E* → q2/p2 = E1 (glassy); ω → 0: E* ≈ iωη1, phase → 90°. Relative 1e-6 at the extremes.
  EXPECT_NEAR(b.complex_modulus(1e9).real() / b.E1, 1.0, 1e-6);
  const auto low = b.complex_modulus(1e-9);
  EXPECT_NEAR(low.imag() / (1e-9 * b.eta1), 1.0, 1e-6);
  EXPECT_NEAR(std::arg(low) * 180 / std::numbers::pi, 90.0, 1e-3);
  // E*(ω) = iω ∫ E(t) e^(−iωt) dt; with E(t) = a1 e^(−r1 t) + a2 e^(−r2 t) that is Σ a_k iω/(iω + r_k).
  const double r1 = b.r1(), r2 = b.r2();
  const double a1 = (b.q1() - b.q2() * r1) / (b.p2() * (r2 - r1)), a2 = -(b.q1() - b.q2() * r2) / (b.p2() * (r2 - r1));
  for (double w : {1e-3, 0.1, 10.0, 1e3, 1e5}) {
    const std::complex<double> iw{0, w};
    const auto expect = a1 * iw / (iw + r1) + a2 * iw / (iw + r2);
    EXPECT_NEAR(std::abs(b.complex_modulus(w) - expect) / std::abs(expect), 0.0, 1e-10) << w;
  }
  // A very stiff, very viscous Kelvin part leaves the Maxwell element: relative 1e-6.
  const r::Burgers bm{1e9, 1e7, 1e16, 1e16};
  const r::Maxwell m{1e9, 1e7};
  for (double w : {0.1, 100.0, 1e4})
    EXPECT_NEAR(std::abs(bm.complex_modulus(w) - m.complex_modulus(w)) / std::abs(m.complex_modulus(w)), 0.0, 1e-6);
}

TEST(Elements, BurgersEqualRootLimit) {
  // E1 = η1 = 1 and E2 = η2 = H: x = z = 1, y = 1/H, so r1 − r2 ≈ 2/sqrt(H) → 0 as H → ∞.
  // H = 1e300 makes the roots equal to working precision (r1 = r2 = 1): the printed β, γ divide by
  // r1 − r2 ~ 1e-150 there, while the implementation must give the critically damped solution
  // σ = α + e^(−t) [(σ0 − α)(1 + t) + σ̇0 t] (relative 1e-14).
  const r::Burgers eq{1, 1, 1e300, 1e300};
  EXPECT_DOUBLE_EQ(eq.r1(), 1.0);
  EXPECT_DOUBLE_EQ(eq.r2(), 1.0);
  const double s0 = 0.3, rate = 2.0, sd0 = eq.E1 * rate, alpha = eq.q1() * rate;
  for (double t : {0.0, 0.01, 0.5, 1.0, 3.0, 20.0}) {
    const double exact = alpha + std::exp(-t) * ((s0 - alpha) * (1 + t) + sd0 * t);
    EXPECT_NEAR(eq.stress_at(t, s0, rate), exact, 1e-14 * alpha) << t;
    const double exact_rate = std::exp(-t) * ((s0 - alpha) * (1 + t) + sd0 * t) * -1 + std::exp(-t) * ((s0 - alpha) + sd0);
    EXPECT_NEAR(eq.stress_rate_at(t, s0, rate, sd0), exact_rate, 1e-14 * alpha) << t;
  }
  // A nearby non-degenerate element (H = 1e8: r1 − r2 ≈ 2e-4) differs by O(1/sqrt(H)): 1e-3 relative.
  const r::Burgers near{1, 1, 1e8, 1e8};
  EXPECT_GT(near.r1() - near.r2(), 1e-4);
  for (double t : {0.5, 1.0, 3.0, 20.0}) {
    EXPECT_NEAR(near.stress_at(t, s0, rate), eq.stress_at(t, s0, rate), 1e-3 * alpha);
    EXPECT_NEAR(near.relaxation_modulus(t), eq.relaxation_modulus(t), 1e-3);
  }
  // The exact step agrees with the closed form at the limit (state after 5 steps of 0.7 s; relative 1e-13).
  r::BurgersState s;
  for (int n = 0; n < 5; ++n) r::advance(eq, s, rate, 0.7);
  EXPECT_NEAR(s.stress, eq.stress_at(3.5, 0, rate), 1e-13 * alpha);
}

TEST(Elements, Asbal1995IncrementIsZeroStateResponse) {
  // α + β e^(−r1 dt) + γ e^(−r2 dt) with σ(0) = 0: the printed form (relative 1e-10), and E1 ε̇ dt
  // for dt ≪ 1/r1 (relative 1e-4 at r1 dt ~ 1e-4).
  for (int i = 0; i < 3; ++i) {
    const auto& b = burgers_set(i);
    const double rate = 1e-3;
    for (double dt : {1e-5, 1e-3, 0.1})
      EXPECT_NEAR(r::asbal1995_increment(b, rate, dt), printed_stress(b, dt, 0, rate), 1e-10 * b.q1() * rate);
    const double dt = 1e-8;
    EXPECT_NEAR(r::asbal1995_increment(b, rate, dt) / (b.E1 * rate * dt), 1.0, 1e-4);
  }
}

TEST(Elements, PropagatorMatchesAdvance) {
  // The precomputed step is the same arithmetic as advance(): equal to 1e-15 relative.
  const auto& b = burgers_set(2);
  const r::BurgersPropagator p(b, 0.05);
  r::BurgersState s1{1e4, 2e-5}, s2 = s1;
  for (int n = 0; n < 100; ++n) {
    const double rate = n < 50 ? 1e-3 : -2e-3;
    p.advance(s1, rate);
    r::advance(b, s2, rate, 0.05);
  }
  EXPECT_NEAR(s1.stress, s2.stress, 1e-15 * std::abs(s2.stress));
  EXPECT_NEAR(s1.kelvin_strain, s2.kelvin_strain, 1e-15 * std::abs(s2.kelvin_strain));
}

TEST(Elements, ValidateRejectsNonPositiveParameters) {
  EXPECT_THROW((r::Burgers{1e9, 0, 1, 1}.validate()), std::invalid_argument);
  EXPECT_THROW((r::Maxwell{-1, 1}.validate()), std::invalid_argument);
  EXPECT_THROW((r::Kelvin{1, std::nan("")}.validate()), std::invalid_argument);
  EXPECT_NO_THROW((r::Burgers{1, 1, 1, 1}.validate()));
  EXPECT_THROW(r::element_set("maxwell4"), std::invalid_argument);
  EXPECT_EQ(r::element_kind(r::element_set("kelvin2").element), "kelvin");
  EXPECT_DOUBLE_EQ(std::get<r::Burgers>(r::element_set("burgers").element).E2, 1e5);
}
