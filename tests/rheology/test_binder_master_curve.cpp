// Christensen–Anderson and CAM master curves (docs/model.md §3) and their fit to shifted isotherms.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rheology/aab1.hpp"
#include "rheology/master_curve.hpp"

namespace asbal::rheology {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

TEST(BinderMasterCurve, CrossoverIsFortyFiveDegreesAndDefinesR) {
  const auto ca = aab1::printed_master_curve();
  // δ(ωc) = 90/(1+1) exactly; |G*(ωc)| = Gg 2^(−R/log 2) = Gg 10^(−R) (definition of R).
  EXPECT_NEAR(ca.phase_deg(ca.omega_c_rad_s), 45.0, 1e-12);
  EXPECT_NEAR(ca.G_star(ca.omega_c_rad_s) / (aab1::Gg_Pa * std::pow(10.0, -aab1::R)), 1.0, 1e-12);
  EXPECT_NEAR(ca.R(), 1.76, 1e-14);
  // Limits: glassy at high frequency, 90° (Newtonian) at low frequency.
  EXPECT_NEAR(ca.G_star(1e30) / aab1::Gg_Pa, 1.0, 1e-4);
  EXPECT_NEAR(ca.phase_deg(1e-60), 90.0, 1e-6);
}

TEST(BinderMasterCurve, PrintedAab1AtTenHertzMatchesHandComputation) {
  // By hand: v = log2/1.76 = 0.171040, (ωc/ω)^v = (0.010715/62.8319)^v = 0.226717,
  // |G*| = 8.91e8 × 1.226717^(−5.84662) = 2.69786e8 Pa, δ = 90/(1 + 1/0.226717) = 16.6336°.
  // the dissertation's printed values: 270 MPa and 16.6° (the data say 112 MPa, 21.3°).
  const auto ca = aab1::printed_master_curve();
  EXPECT_NEAR(ca.G_star(kTwoPi * 10.0), 2.697857e8, 2e2);  // 1e-6 relative
  EXPECT_NEAR(ca.phase_deg(kTwoPi * 10.0), 16.63363, 1e-5);
}

TEST(BinderMasterCurve, CamHandValuesAndReductionToCa) {
  // Gg 1e9, ωc 1, v 0.5, w 0.8 at ω = 4: (ωc/ω)^v = 0.5, |G*| = 1e9 × 1.5^(−1.6) = 5.22702e8 Pa,
  // δ = 72/(1 + 2) = 24°; at ω = 1: δ = 36°, R = 0.8 log2/0.5 = 0.481648.
  const auto cam = MasterCurve::cam(1e9, 1.0, 0.5, 0.8);
  EXPECT_NEAR(cam.G_star(4.0), 1e9 * std::exp(-1.6 * std::log(1.5)), 1e-3);
  EXPECT_NEAR(cam.G_star(4.0), 5.22702e8, 1e3);
  EXPECT_NEAR(cam.phase_deg(4.0), 24.0, 1e-12);
  EXPECT_NEAR(cam.phase_deg(1.0), 36.0, 1e-12);
  EXPECT_NEAR(cam.R(), 0.8 * std::log10(2.0) / 0.5, 1e-15);
  // CAM with w = 1 and v = log2/R is CA (1e-14 relative, rounding only).
  const auto ca = MasterCurve::christensen_anderson(8.91e8, 0.010715, 1.76);
  const auto cam1 = MasterCurve::cam(8.91e8, 0.010715, std::log10(2.0) / 1.76, 1.0);
  for (double om : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
    EXPECT_NEAR(cam1.G_star(om) / ca.G_star(om), 1.0, 1e-14);
    EXPECT_NEAR(cam1.phase_deg(om), ca.phase_deg(om), 1e-12);
  }
  EXPECT_THROW(MasterCurve::christensen_anderson(1e9, -1.0, 1.76), std::invalid_argument);
}

// Isotherms made from a known CA curve at 25 °C and the AAB-1 shift law.
SweepData synthetic(const MasterCurve& c, const ShiftLaw& law, double Tref) {
  SweepData d{"synthetic", {}};
  for (double T : {5.0, 15.0, 25.0, 35.0}) {
    Isotherm iso{T, {}};
    const double a = std::pow(10.0, law.log_shift(T, Tref));
    for (double f : {10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1})
      iso.points.push_back({f, c.G_star(kTwoPi * f * a), c.phase_deg(kTwoPi * f * a), 0});
    d.isotherms.push_back(iso);
  }
  return d;
}

TEST(BinderMasterCurve, FitRecoversKnownCaParameters) {
  const auto law = aab1::shift_law();
  const auto truth = MasterCurve::christensen_anderson(6e8, 0.3, 1.6);
  const auto fit = fit_master_curve(synthetic(truth, law, 25.0), law, 25.0, MasterCurveKind::christensen_anderson);
  // Noise-free data: the fit must land on the truth (1e-5 relative; the optimiser's tolerance).
  EXPECT_NEAR(fit.curve.Gg_Pa / 6e8, 1.0, 1e-5);
  EXPECT_NEAR(fit.curve.omega_c_rad_s / 0.3, 1.0, 1e-5);
  EXPECT_NEAR(fit.curve.R(), 1.6, 1e-5);
  EXPECT_LT(fit.rms_log10_G, 1e-7);
}

TEST(BinderMasterCurve, FitRecoversKnownCamParametersAndShifts) {
  const auto law = aab1::shift_law();
  const auto truth = MasterCurve::cam(7e8, 0.05, 0.16, 1.1);
  const auto data = synthetic(truth, law, 25.0);
  const auto fit = fit_master_curve(data, law, 25.0, MasterCurveKind::cam, /*free_shifts=*/true);
  // Free shifts start from the law's and must come back to them (1e-4 decades), the curve to 1e-4.
  ASSERT_EQ(fit.log_shifts.size(), 4u);
  EXPECT_NEAR(fit.log_shifts[0], law.log_shift(5.0, 25.0), 1e-4);
  EXPECT_NEAR(fit.log_shifts[3], law.log_shift(35.0, 25.0), 1e-4);
  EXPECT_EQ(fit.log_shifts[2], 0.0);
  EXPECT_NEAR(fit.curve.w, 1.1, 1e-4);
  EXPECT_NEAR(fit.curve.v, 0.16, 1e-4);
  EXPECT_LT(fit.rms_phase_deg, 1e-4);
}

TEST(BinderMasterCurve, PrintedAab1ParametersDoNotReproduceTheData) {
  const auto data = aab1::appendix_g_sweep();
  const auto law = aab1::shift_law();
  const auto pts = build_master_curve(data, law, 25.0);
  const auto printed = misfit(aab1::printed_master_curve(), pts);
  const auto fit = fit_master_curve(data, law, 25.0, MasterCurveKind::christensen_anderson);
  // The printed curve is off by ~0.3 decades in |G*|; the fitted one by < 0.06 (found 0.046) and
  // below 4° in δ (found 3.4°).
  EXPECT_GT(printed.rms_log10_G, 0.2);
  EXPECT_LT(fit.rms_log10_G, 0.06);
  EXPECT_LT(fit.rms_phase_deg, 4.0);
  EXPECT_LT(fit.rms_log10_G, printed.rms_log10_G / 4.0);
}

TEST(BinderMasterCurve, SampledSweepIsTheShiftedCurveTimesThree) {
  const auto law = aab1::shift_law();
  const auto c = MasterCurve::christensen_anderson(5.56e8, 0.283, 1.59);
  const auto pts = sample_extensional(c, law, 25.0, 35.0, {10.0, 5.0});
  // At 35 °C a 10 Hz load acts at 10·10^(−0.9807) Hz on the 25 °C curve; E* = 3 G* (1e-12 relative).
  const double wr = 2.0 * std::numbers::pi * 10.0 * std::pow(10.0, law.log_shift(35.0, 25.0));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].omega_rad_s, 2.0 * std::numbers::pi * 10.0, 1e-12);
  EXPECT_NEAR(std::hypot(pts[0].storage_Pa, pts[0].loss_Pa) / (3.0 * c.G_star(wr)), 1.0, 1e-12);
  EXPECT_NEAR(std::atan2(pts[0].loss_Pa, pts[0].storage_Pa) * 180.0 / std::numbers::pi, c.phase_deg(wr), 1e-10);
}

}  // namespace
}  // namespace asbal::rheology
