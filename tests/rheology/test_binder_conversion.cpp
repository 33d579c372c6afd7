// Two-parallel-Maxwell ⇄ Burgers (Appendix H) and Table 4.2.
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "rheology/aab1.hpp"
#include "rheology/conversion.hpp"

namespace asbal::rheology {
namespace {

// Burgers complex modulus from its ODE coefficients (docs/model.md §2.2), written out here independently
// of elements.hpp: E* = (q1 iω − q2 ω²)/(1 + p1 iω − p2 ω²).
std::complex<double> burgers_from_ode(const Burgers& b, double w) {
  const double p1 = b.eta1 / b.E1 + b.eta1 / b.E2 + b.eta2 / b.E2, p2 = b.eta1 * b.eta2 / (b.E1 * b.E2);
  const double q1 = b.eta1, q2 = b.eta1 * b.eta2 / b.E2;
  return std::complex<double>(-q2 * w * w, q1 * w) / std::complex<double>(1.0 - p2 * w * w, p1 * w);
}

double rel(std::complex<double> a, std::complex<double> b) { return std::abs(a - b) / std::abs(b); }

TEST(BinderConversion, TwoMaxwellAndItsBurgersHaveTheSameComplexModulus) {
  for (const auto c : {Convention::pace, Convention::strength})
    for (const auto& g : aab1::appendix_g()) {
      const auto m = aab1::appendix_g_two_maxwell(g, c);
      const auto b = to_burgers(m);
      for (double lf = -3.0; lf <= 3.0 + 1e-12; lf += 0.25) {  // 1e-3 … 1e3 Hz
        const double w = 2.0 * std::numbers::pi * std::pow(10.0, lf);
        EXPECT_LT(rel(b.complex_modulus(w), m.complex_modulus(w)), 1e-9) << g.T_C << " " << lf;
        EXPECT_LT(rel(burgers_from_ode(b, w), m.complex_modulus(w)), 1e-9) << g.T_C << " " << lf;
      }
    }
}

TEST(BinderConversion, BurgersToTwoMaxwellAndBackIsTheIdentity) {
  // Table 2.1 / 2.3 Burgers sets and the Table 4.2 values (1e-12 relative: rounding only).
  for (const Burgers b : {Burgers{1e12, 1e9, 1e8, 1e8}, Burgers{1e9, 1e7, 1e5, 1e5}, Burgers{8.72e8, 1.27e8, 1.04e9, 2.90e7},
                          Burgers{1.9e9, 1.4e9, 9.5e10, 1.8e10}}) {
    const auto m = to_two_parallel_maxwell(b);
    EXPECT_GT(m.Vi / m.Ei, m.Vii / m.Eii);
    EXPECT_GT(m.Eii, 0.0);
    const auto back = to_burgers(m);
    EXPECT_NEAR(back.E1 / b.E1, 1.0, 1e-12);
    EXPECT_NEAR(back.eta1 / b.eta1, 1.0, 1e-12);
    EXPECT_NEAR(back.E2 / b.E2, 1.0, 1e-9);  // E2 comes through (τi − τii)²: a few digits lost at E1 ≫ E2
    EXPECT_NEAR(back.eta2 / b.eta2, 1.0, 1e-9);
    for (double w : {1e-3, 1.0, 1e3}) EXPECT_LT(rel(m.complex_modulus(w), burgers_from_ode(b, w)), 1e-9);
  }
  EXPECT_THROW(static_cast<void>(to_burgers({1e8, 1e7, 1e8, 1e7})), std::invalid_argument);  // equal times
  EXPECT_THROW(static_cast<void>(to_burgers({-1e8, 1e7, 1e8, 1e6})), std::invalid_argument);
}

TEST(BinderConversion, Table42From15To35CelsiusToTwoFigures) {
  // Appendix G's E and V (PACE convention, as the dissertation used them) → the printed Burgers row,
  // to 2 significant figures (half a unit in the second digit), and the dissertation's printed values 3 digits.
  const auto rows = aab1::table_4_2_from_appendix_g(Convention::pace);
  const auto& printed = aab1::printed_table_4_2();
  auto two_figures = [](double x, double p) {
    return std::abs(x - p) <= 0.05 * std::pow(10.0, std::floor(std::log10(p))) * (1 + 1e-9);
  };
  for (std::size_t i = 1; i < 4; ++i) {
    const auto& b = rows[i].burgers;
    const auto& p = printed[i].burgers;
    EXPECT_TRUE(two_figures(b.E1, p.E1)) << rows[i].T_C << " E1 " << b.E1;
    EXPECT_TRUE(two_figures(b.eta1, p.eta1)) << rows[i].T_C << " eta1 " << b.eta1;
    EXPECT_TRUE(two_figures(b.E2, p.E2)) << rows[i].T_C << " E2 " << b.E2;
    EXPECT_TRUE(two_figures(b.eta2, p.eta2)) << rows[i].T_C << " eta2 " << b.eta2;
  }
  // the dissertation's printed values (3 figures, ±0.5 in the third).
  auto three = [](double x, double r) { return std::abs(x - r) <= 0.5e-2 * std::pow(10.0, std::floor(std::log10(r))) * (1 + 1e-9); };
  EXPECT_TRUE(three(rows[1].burgers.E1, 1.53e9) && three(rows[1].burgers.eta1, 4.12e8) &&
              three(rows[1].burgers.E2, 2.69e9) && three(rows[1].burgers.eta2, 7.18e7));
  EXPECT_TRUE(three(rows[2].burgers.E1, 8.72e8) && three(rows[2].burgers.eta1, 1.27e8) &&
              three(rows[2].burgers.E2, 1.04e9) && three(rows[2].burgers.eta2, 2.90e7));
  EXPECT_TRUE(three(rows[3].burgers.E1, 4.41e8) && three(rows[3].burgers.eta1, 3.65e7) &&
              three(rows[3].burgers.E2, 3.76e8) && three(rows[3].burgers.eta2, 1.11e7));
  // The physically consistent (strength) convention halves every modulus and viscosity.
  const auto half = aab1::table_4_2_from_appendix_g(Convention::strength);
  EXPECT_NEAR(half[2].burgers.E1 / rows[2].burgers.E1, 0.5, 2e-3);
  EXPECT_NEAR(half[2].burgers.eta2 / rows[2].burgers.eta2, 0.5, 2e-3);
}

TEST(BinderConversion, Table42FiveCelsiusRowIsATranscriptionSlip) {
  // With Appendix G's Eii = 666.5 MPa: E1 2.51e9, λ1 1.42e9, E2 7.41e9, λ2 1.89e8 (±0.5 % each).
  const auto b = aab1::table_4_2_from_appendix_g(Convention::pace)[0].burgers;
  EXPECT_NEAR(b.E1 / 2.51e9, 1.0, 5e-3);
  EXPECT_NEAR(b.eta1 / 1.42e9, 1.0, 5e-3);
  EXPECT_NEAR(b.E2 / 7.41e9, 1.0, 5e-3);
  EXPECT_NEAR(b.eta2 / 1.89e8, 1.0, 5e-3);
  // The printed row (1.9e9, 1.4e9, 9.5e10, 1.8e10) follows from Eii = 66.65 MPa (printed 6.7e7):
  // found 1.907e9, 1.417e9, 9.45e10, 1.83e10, within half a unit of the 2nd figure.
  const auto p = to_burgers(aab1::table_4_2_5C_as_printed());
  EXPECT_NEAR(p.E1, 1.9e9, 0.05e9);
  EXPECT_NEAR(p.eta1, 1.4e9, 0.05e9);
  EXPECT_NEAR(p.E2, 9.5e10, 0.05e10);
  EXPECT_NEAR(p.eta2, 1.8e10, 0.05e10);
  // Eii = 6.7e7 exactly is within 1.5 % of the printed E2 (9.37e10) and λ2 (1.81e10).
  auto m = aab1::table_4_2_5C_as_printed();
  m.Eii = 6.7e7;
  const auto q = to_burgers(m);
  EXPECT_NEAR(q.E2 / 9.5e10, 1.0, 0.015);
  EXPECT_NEAR(q.eta2 / 1.8e10, 1.0, 0.015);
  EXPECT_LT(b.E2 / p.E2, 0.1);  // the slip changes E2 by more than a factor 10
}

}  // namespace
}  // namespace asbal::rheology
