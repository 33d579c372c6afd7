// Shift factors: WLF above Td, Arrhenius below (docs/model.md §3), and Table 4.1.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rheology/aab1.hpp"
#include "rheology/shift.hpp"

namespace asbal::rheology {
namespace {

TEST(BinderShift, Table41ToThePrintedDigits) {
  const auto law = aab1::shift_law();
  // the dissertation's printed values "Exact": 2.50, 1.15, 0, −0.98 (printed 2.5, 1.1, 0.0, −1.0); ±0.005.
  EXPECT_NEAR(law.log_shift(5.0, 25.0), 2.50, 0.005);
  EXPECT_NEAR(law.log_shift(15.0, 25.0), 1.15, 0.005);
  EXPECT_EQ(law.log_shift(25.0, 25.0), 0.0);
  EXPECT_NEAR(law.log_shift(35.0, 25.0), -0.98, 0.005);
  // By hand: −19·16.6/108.6 + 19·36.6/128.6 = −2.904236 + 5.407465 = 2.503229.
  EXPECT_NEAR(law.log_shift(5.0, 25.0), 2.503229, 1e-6);
  for (const auto& p : aab1::printed_table_4_1())  // the printed one-decimal values
    EXPECT_NEAR(law.log_shift(p.T_C, 25.0), p.log_a, 0.05 + 1e-12) << p.T_C;
}

TEST(BinderShift, WlfAboveArrheniusBelowAndContinuousAtTd) {
  const auto law = aab1::shift_law();
  EXPECT_EQ(law.law_at(-11.6), "WLF");
  EXPECT_EQ(law.law_at(-11.7), "Arrhenius");
  EXPECT_EQ(law.log_shift_from_Td(aab1::Td_C), 0.0);
  // Both laws vanish at Td: |log a| at Td ± 1e-9 °C below 1e-8 (slopes are ~0.2 and ~0.2 per °C).
  EXPECT_LT(std::abs(law.log_shift_from_Td(aab1::Td_C + 1e-9)), 1e-8);
  EXPECT_LT(std::abs(law.log_shift_from_Td(aab1::Td_C - 1e-9)), 1e-8);
  // Slopes at Td: WLF −C1/C2 per °C; Arrhenius −Ea/(ln10 R Td²) per K: −0.20652 and −0.19930.
  const double h = 1e-6;
  EXPECT_NEAR(law.log_shift_from_Td(aab1::Td_C + h) / h, -19.0 / 92.0, 1e-5);
  EXPECT_NEAR(law.log_shift_from_Td(aab1::Td_C - h) / -h,
              -261e3 / (std::numbers::ln10 * 8.314 * 261.55 * 261.55), 1e-5);
  // Arrhenius by hand at −20 °C: 13633.733 × (1/253.15 − 1/261.55) = 1.729663.
  EXPECT_NEAR(law.log_shift_from_Td(-20.0), 1.729663, 1e-6);
}

TEST(BinderShift, ShiftsBetweenTemperaturesCompose) {
  const auto law = aab1::shift_law();
  // Differences of logs: a(T1→T3) = a(T1→T2) + a(T2→T3), across Td too (rounding only).
  for (double T1 : {-30.0, -11.6, 5.0})
    for (double T2 : {-20.0, 15.0})
      for (double T3 : {-15.0, 35.0}) {
        EXPECT_NEAR(law.log_shift(T1, T3), law.log_shift(T1, T2) + law.log_shift(T2, T3), 1e-12);
        EXPECT_NEAR(law.log_shift(T1, T3), -law.log_shift(T3, T1), 1e-12);
      }
  EXPECT_THROW(static_cast<void>(law.log_shift(-300.0, 25.0)), std::invalid_argument);
}

TEST(BinderShift, MasterCurveFromIsothermsUsesReducedFrequency) {
  const auto data = aab1::appendix_g_sweep();
  const auto pts = build_master_curve(data, aab1::shift_law(), 25.0);
  ASSERT_EQ(pts.size(), 28u);
  // 5 °C, 10 Hz: ωr = 2π·10·10^(−19·16.6/108.6 + 19·36.6/128.6) = 20017.47 rad/s; 25 °C keeps 2π f.
  const double expected = 2.0 * std::numbers::pi * 10.0 * std::pow(10.0, -19.0 * 16.6 / 108.6 + 19.0 * 36.6 / 128.6);
  EXPECT_NEAR(pts[0].reduced_omega_rad_s / expected, 1.0, 1e-12);
  EXPECT_NEAR(pts[0].reduced_omega_rad_s, 20017.47, 0.01);
  EXPECT_NEAR(pts[14].reduced_omega_rad_s, 2.0 * std::numbers::pi * 10.0, 1e-12);
  EXPECT_EQ(pts[14].temperature_C, 25.0);
  EXPECT_EQ(pts[14].G_star_Pa, 16286 * kPaPerPsi);
}

}  // namespace
}  // namespace asbal::rheology
