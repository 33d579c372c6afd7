// Generalised Maxwell model (Prony series) with zero equilibrium modulus (docs/model.md §3):
//   E*(ω) = Σ_k g_k iωτ_k / (1 + iωτ_k)
// g_k: mode strength (Pa), τ_k: relaxation time (s); the dashpot of mode k has viscosity g_k τ_k.
// The two-term series is the two-parallel-Maxwell (2PM) element.
#pragma once

#include <complex>
#include <string_view>
#include <vector>

#include "rheology/sweep_data.hpp"

namespace asbal::rheology {

struct PronyTerm {
  double strength_Pa;
  double time_s;
  [[nodiscard]] double viscosity_Pa_s() const { return strength_Pa * time_s; }
};

struct PronySeries {
  std::vector<PronyTerm> terms;  // sorted by decreasing time (PACE's unit 1 is the slow one)
  [[nodiscard]] std::complex<double> complex_modulus(double omega_rad_s) const;
};

// How a mode's spring constant is reported. `strength`: E = g (the model above; this is what
// reproduces the measured moduli). `pace`: the 1994 PACE output of Appendix G, whose "E" column is
// twice the mode strength (E = 2g, V = E τ); Table 4.2 of the dissertation uses those E and V.
enum class Convention { strength, pace };
std::string_view to_string(Convention c);
Convention parse_convention(std::string_view s);  // "strength" | "pace"; throws otherwise
double convention_factor(Convention c);           // E / g: 1 or 2

// Relative misfits at each point: (E'fit − E')/E' and (E''fit − E'')/E''.
struct PronyResidual {
  double omega_rad_s;
  double storage_fit_Pa, loss_fit_Pa;
  double storage_rel, loss_rel;
};
std::vector<PronyResidual> residuals(const PronySeries& s, const std::vector<ModulusPoint>& pts);
// sqrt(mean over points and both moduli of the squared relative misfit).
double rms_relative_residual(const PronySeries& s, const std::vector<ModulusPoint>& pts);

// PACE's fit: the 4 unknowns of a 2PM fitted exactly to E' and E'' at pts[0] and pts[1] (the first
// two frequencies; 10 and 5 Hz in Appendix G). The 2PM's E* = (q1 s + q2 s²)/(1 + p1 s + p2 s²),
// s = iω, is linear in (p1, p2, q1, q2) once multiplied out, so the system is solved as a 4×4 linear
// one, then τ1, τ2 are the roots of τ² − p1 τ + p2 and g1, g2 follow from q1 and q2.
// Throws std::runtime_error when the two points admit no 2PM with positive times and strengths.
PronySeries fit_prony_exact2(const std::vector<ModulusPoint>& pts);

struct PronyFit {
  PronySeries series;
  double rms_relative;  // rms_relative_residual over all points
  int evaluations;
};
// Least squares on the relative misfits of E' and E'' at every point, over log g_k and log τ_k
// (NLopt L-BFGS with analytic gradient, several starts including exact2 for N = 2 and log-spaced
// times). Needs 1 ≤ N ≤ number of points.
PronyFit fit_prony_lsq(const std::vector<ModulusPoint>& pts, int n_terms);

}  // namespace asbal::rheology
