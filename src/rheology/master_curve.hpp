// Binder master curves (docs/model.md §3): the Christensen–Anderson (CA) model and its modified form
// (CAM, Marasteanu & Anderson 1999), and fitting them to isotherms shifted to a reference temperature.
//
//   |G*(ω)| = Gg [1 + (ωc/ω)^v]^(−w/v),   δ(ω) = 90° w / [1 + (ω/ωc)^v]
//
// ω is the reduced angular frequency (rad/s), Gg the glassy modulus (Pa, shear), ωc the crossover
// frequency (rad/s). CA is w = 1, v = log 2 / R; for both, R = w log 2 / v = log(Gg / |G*(ωc)|).
#pragma once

#include <string_view>
#include <vector>

#include "rheology/shift.hpp"
#include "rheology/sweep_data.hpp"

namespace asbal::rheology {

enum class MasterCurveKind { christensen_anderson, cam };
std::string_view to_string(MasterCurveKind k);

struct MasterCurve {
  double Gg_Pa;
  double omega_c_rad_s;
  double v;
  double w = 1.0;

  static MasterCurve christensen_anderson(double Gg_Pa, double omega_c_rad_s, double R);
  static MasterCurve cam(double Gg_Pa, double omega_c_rad_s, double v, double w);

  [[nodiscard]] double R() const;
  [[nodiscard]] double G_star(double omega_rad_s) const;    // |G*| (Pa)
  [[nodiscard]] double phase_deg(double omega_rad_s) const;  // δ (degrees)
};

struct MasterCurveFit {
  MasterCurveKind kind;
  MasterCurve curve;
  double Tref_C;
  // log a(T)/a(Tref) used for each isotherm, in the file's order (fitted when free_shifts).
  std::vector<double> temperatures_C;
  std::vector<double> log_shifts;
  double rms_log10_G;   // over all points: sqrt(mean (log10 |G*|fit − log10 |G*|)²)
  double rms_phase_deg; // sqrt(mean (δfit − δ)²)
  int evaluations;
};

// RMS misfits of a curve to points already shifted to its reference (reduced_omega).
struct MasterCurveMisfit {
  double rms_log10_G;
  double rms_phase_deg;
};
MasterCurveMisfit misfit(const MasterCurve& c, const std::vector<MasterPoint>& pts);

// Least squares on ln(|G*|fit/|G*|) and ln(δfit/δ) over every point of every isotherm, each
// isotherm shifted to Tref by `law` (free_shifts: the shift of each isotherm other than Tref's is
// fitted as well, starting from the law's). Uses NLopt (BOBYQA on log parameters).
MasterCurveFit fit_master_curve(const SweepData& data, const ShiftLaw& law, double Tref_C, MasterCurveKind kind,
                                bool free_shifts = false);

// A frequency sweep read off a master curve: extensional E' and E'' (E* = 3 G*) at the frequencies
// (Hz) measured at temperature T, the curve holding at Tref. For temperatures without a measured
// isotherm (docs/model.md §10: shift the master curve to T, then fit the 2PM).
std::vector<ModulusPoint> sample_extensional(const MasterCurve& c, const ShiftLaw& law, double Tref_C, double T_C,
                                             const std::vector<double>& frequencies_Hz);

}  // namespace asbal::rheology
