// The mixture's |E*| master curve: the sigmoidal model of the pavement design guide,
//   log10 |E*| = δ + α / (1 + exp(β + γ log10 f_r)),   f_r = f · a(T),
// with free shift factors log a(T) (zero at the reference temperature) fitted with the four constants;
// and the Hirsch model (Christensen, Pellinen and Bonaquist 2003), the mixture's |E*| and phase angle
// from the binder's |G*|, VMA and VFA, the closed-form anchor beside it.
#pragma once

#include <vector>

namespace asbal::lab {

struct ModulusPoint {
  double T_C;
  double f_Hz;
  double E_star;  // any unit; log10 of it is fitted
};

struct Sigmoid {
  double delta = 0, alpha = 0, beta = 0, gamma = 0;
  [[nodiscard]] double log10_E(double log10_fr) const;
};

struct SigmoidFit {
  Sigmoid curve;
  double Tref_C = 0;
  std::vector<double> temperatures_C, log_shifts;  // ascending temperatures, log a(T), 0 at Tref
  double rms_log10 = 0;                            // of the fit over every point
  double rms_relative = 0;                         // sqrt(mean (|E*|fit/|E*| − 1)²)
};

// Least squares on log10 |E*| (NLopt BOBYQA). Needs points at Tref, and at least five points; throws
// std::invalid_argument otherwise.
SigmoidFit fit_sigmoid(const std::vector<ModulusPoint>& pts, double Tref_C);

// Hirsch: |G*| of the binder (Pa), VMA and VFA (%); |E*| (Pa) and phase angle (degrees).
struct Hirsch {
  double E_star_Pa = 0, phase_deg = 0, Pc = 0;
};
Hirsch hirsch(double G_binder_Pa, double VMA_pct, double VFA_pct);

}  // namespace asbal::lab
