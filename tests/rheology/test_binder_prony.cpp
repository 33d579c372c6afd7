// Prony series / two-parallel-Maxwell fits against Appendix G (the 1994 PACE output).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rheology/aab1.hpp"
#include "rheology/conversion.hpp"
#include "rheology/prony.hpp"

namespace asbal::rheology {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(BinderProny, Exact2ReproducesItsTwoPointsExactly) {
  for (const auto& iso : aab1::appendix_g_sweep().isotherms) {
    const auto pts = iso.extensional();
    const auto s = fit_prony_exact2(pts);
    ASSERT_EQ(s.terms.size(), 2u);
    EXPECT_GT(s.terms[0].time_s, s.terms[1].time_s);
    for (std::size_t j = 0; j < 2; ++j) {  // 1e-10 relative: rounding of a 4×4 solve
      const auto e = s.complex_modulus(pts[j].omega_rad_s);
      EXPECT_NEAR(e.real() / pts[j].storage_Pa, 1.0, 1e-10) << iso.temperature_C;
      EXPECT_NEAR(e.imag() / pts[j].loss_Pa, 1.0, 1e-10) << iso.temperature_C;
    }
  }
}

TEST(BinderProny, Exact2OfThePrintedSweepReproducesAppendixG) {
  // The sweep prints phases to 0.1°; strengths within 1 % and times within 2 % of PACE's
  // (found: ≤ 0.2 % and ≤ 1.4 %, the largest at 5 °C where 9.3° was 9.35° in PACE's file).
  for (const auto& iso : aab1::appendix_g_sweep().isotherms) {
    const auto& g = aab1::appendix_g_at(iso.temperature_C);
    const auto s = fit_prony_exact2(iso.extensional());
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(s.terms[k].strength_Pa / (g.strength_MPa[k] * 1e6), 1.0, 0.01) << iso.temperature_C << " " << k;
      EXPECT_NEAR(s.terms[k].time_s / g.time_s[k], 1.0, 0.02) << iso.temperature_C << " " << k;
    }
  }
}

TEST(BinderProny, Exact2WithPacesPhaseDigitsGivesAppendixGToItsPrintedDigits) {
  // PACE's "derived extensional" phases carry two more digits (21.320° for 21.3°). With those, the
  // fit gives the printed strengths (4 digits: 0.05 %) and times (0.05 %: 0.01885 vs 0.018855).
  const auto sweep = aab1::appendix_g_sweep();
  for (const auto& g : aab1::appendix_g()) {
    const auto& iso = sweep.at(g.T_C);
    std::vector<ModulusPoint> pts;
    for (std::size_t j = 0; j < 2; ++j) {
      const double E = 3.0 * iso.points[j].G_star_Pa;
      pts.push_back({2.0 * std::numbers::pi * iso.points[j].frequency_Hz, E * std::cos(g.phase_deg[j] * kDeg),
                     E * std::sin(g.phase_deg[j] * kDeg)});
    }
    const auto s = fit_prony_exact2(pts);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(s.terms[k].strength_Pa / (g.strength_MPa[k] * 1e6), 1.0, 5e-4) << g.T_C << " " << k;
      EXPECT_NEAR(s.terms[k].time_s / g.time_s[k], 1.0, 5e-4) << g.T_C << " " << k;
      // ... and Appendix G's derived E', E'' at 10 and 5 Hz (printed to 0.01 MPa) to 0.1 MPa.
      const auto e = s.complex_modulus(pts[k].omega_rad_s) / 1e6;
      EXPECT_NEAR(e.real(), g.storage_MPa[k], 0.1) << g.T_C << " " << k;
      EXPECT_NEAR(e.imag(), g.loss_MPa[k], 0.1) << g.T_C << " " << k;
    }
  }
}

TEST(BinderProny, AppendixGStrengthsReproduceTheDerivedModuli) {
  // Appendix G's mode strengths (E/2) and times reproduce its derived E', E'' at 10 and 5 Hz to
  // 0.1 MPa (e.g. 25 °C: E' 313.8 / 249.4, E'' 122.5 / 107.5 MPa). Its E column gives twice that.
  for (const auto& g : aab1::appendix_g()) {
    const auto s = to_prony(aab1::appendix_g_two_maxwell(g, Convention::strength), Convention::strength);
    const auto pace = aab1::appendix_g_two_maxwell(g, Convention::pace);
    const double omega[2] = {2.0 * std::numbers::pi * 10.0, 2.0 * std::numbers::pi * 5.0};
    for (std::size_t j = 0; j < 2; ++j) {
      const auto e = s.complex_modulus(omega[j]) / 1e6;
      EXPECT_NEAR(e.real(), g.storage_MPa[j], 0.1) << g.T_C << " Hz index " << j;
      EXPECT_NEAR(e.imag(), g.loss_MPa[j], 0.1) << g.T_C << " Hz index " << j;
      // PACE's E, V as moduli: twice the derived moduli (2 % band: E and strength each rounded).
      EXPECT_NEAR(pace.complex_modulus(omega[j]).real() / 1e6 / g.storage_MPa[j], 2.0, 0.02) << g.T_C;
    }
    for (std::size_t k = 0; k < 2; ++k) {  // the printed columns: E = 2 strength, V = E time (0.2 %)
      EXPECT_NEAR(g.E_MPa[k] / (2.0 * g.strength_MPa[k]), 1.0, 2e-3) << g.T_C;
      EXPECT_NEAR(g.V_MPa_s[k] / (g.E_MPa[k] * g.time_s[k]), 1.0, 2e-3) << g.T_C;
    }
  }
}

TEST(BinderProny, LeastSquaresReducesTheAllPointsResidual) {
  for (const auto& iso : aab1::appendix_g_sweep().isotherms) {
    const auto pts = iso.extensional();
    const double exact2 = rms_relative_residual(fit_prony_exact2(pts), pts);
    const auto lsq = fit_prony_lsq(pts, 2);
    // Found: exact2 0.41–0.74, lsq 0.19–0.20 (rms relative misfit of E' and E'' over 7 points).
    EXPECT_LT(lsq.rms_relative, 0.5 * exact2) << iso.temperature_C;
    EXPECT_NEAR(lsq.rms_relative, rms_relative_residual(lsq.series, pts), 1e-15);
    // More terms fit better (each N-term optimum is at worst the (N−1)-term one).
    EXPECT_LT(fit_prony_lsq(pts, 4).rms_relative, fit_prony_lsq(pts, 3).rms_relative) << iso.temperature_C;
  }
}

TEST(BinderProny, LeastSquaresRecoversAnExactThreeTermSeries) {
  const PronySeries truth{{{3e8, 1.0}, {2e8, 0.05}, {1e8, 0.002}}};
  std::vector<ModulusPoint> pts;
  for (double f : {100.0, 30.0, 10.0, 3.0, 1.0, 0.3, 0.1, 0.03}) {
    const double om = 2.0 * std::numbers::pi * f;
    const auto e = truth.complex_modulus(om);
    pts.push_back({om, e.real(), e.imag()});
  }
  const auto fit = fit_prony_lsq(pts, 3);
  EXPECT_LT(fit.rms_relative, 1e-6);  // noise-free data: residual at the optimiser's tolerance
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(fit.series.terms[k].strength_Pa / truth.terms[k].strength_Pa, 1.0, 1e-4) << k;
    EXPECT_NEAR(fit.series.terms[k].time_s / truth.terms[k].time_s, 1.0, 1e-4) << k;
  }
  EXPECT_THROW(static_cast<void>(fit_prony_lsq(pts, 9)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(fit_prony_lsq(pts, 0)), std::invalid_argument);
}

TEST(BinderProny, Exact2RejectsPointsNoTwoMaxwellElementFits) {
  // E'' = 50 E' at 10 Hz, E'' = E' at 5 Hz: the exact solution has τ1 + τ2 < 0.
  std::vector<ModulusPoint> pts{{62.83, 1e8, 5e9}, {31.42, 1e8, 1e8}};
  EXPECT_THROW(static_cast<void>(fit_prony_exact2(pts)), std::runtime_error);
  // The moduli of one Maxwell element (1e8 Pa, 0.1 s): a singular system, not a 2PM.
  std::vector<ModulusPoint> one;
  for (double w : {62.83, 31.42}) {
    const double x = 0.1 * w;
    one.push_back({w, 1e8 * x * x / (1 + x * x), 1e8 * x / (1 + x * x)});
  }
  EXPECT_THROW(static_cast<void>(fit_prony_exact2(one)), std::runtime_error);
  EXPECT_THROW(static_cast<void>(fit_prony_exact2({pts[0]})), std::invalid_argument);
  EXPECT_EQ(parse_convention("pace"), Convention::pace);
  EXPECT_THROW(static_cast<void>(parse_convention("E")), std::invalid_argument);
}

}  // namespace
}  // namespace asbal::rheology
