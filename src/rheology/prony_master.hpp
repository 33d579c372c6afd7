// A Prony series fitted to a binder's whole master curve: every isotherm of a sweep shifted to Tref by
// one shift law, relaxation times fixed and log-spaced over the reduced frequencies (so many a decade),
// mode strengths by non-negative least squares (Lawson–Hanson) on the misfit of E* relative to
// |E*|, split into its parts along E* (|E*|) and across it (the phase angle).
// At another temperature only the times change (τ_k · a(T)/a(Tref)): one fit serves every temperature.
#pragma once

#include <complex>
#include <functional>
#include <vector>

#include "rheology/master_curve.hpp"
#include "rheology/prony.hpp"
#include "rheology/shift.hpp"
#include "rheology/sweep_data.hpp"

namespace asbal::rheology {

struct PronyMasterOptions {
  double f_min_Hz = 1e-8, f_max_Hz = 1e6;  // reduced frequencies the times span (τ = 1/(2π f))
  double terms_per_decade = 2.0;
  // Weight of the phase misfit (radians) against the relative misfit of |E*| in the least squares.
  double phase_weight = 2.0;
  // Extra targets at Tref (e.g. a fitted CAM curve sampled beyond the data), weighted like the data.
  std::vector<ModulusPoint> tail;
};

// The misfit at one isotherm of a model E*(ω, T) against the measured points.
struct IsothermMisfit {
  double T_C = 0;
  int points = 0;
  double rms_rel_E = 0;      // sqrt(mean (|E*|model/|E*|data − 1)²)
  double rms_phase_deg = 0;  // sqrt(mean (δmodel − δdata)²)
};
using ComplexModulusAt = std::function<std::complex<double>(double omega_rad_s, double T_C)>;
std::vector<IsothermMisfit> isotherm_misfits(const SweepData& data, const ComplexModulusAt& model);

// Non-negative least squares, min |A x − b| with x ≥ 0 (Lawson & Hanson 1974, the active-set method).
std::vector<double> nnls(const std::vector<std::vector<double>>& rows, const std::vector<double>& rhs);

// Terms with zero strength are dropped; the rest are sorted by decreasing time. Throws
// std::invalid_argument when the frequency span or the density is not positive, or gives more than
// kMaxPronyTerms times.
inline constexpr int kMaxPronyTerms = 64;
PronySeries fit_prony_master(const SweepData& data, const ShiftLaw& law, double Tref_C,
                             const PronyMasterOptions& opt = {});

// The same with free shifts: the log shift of every isotherm but Tref's is fitted with the series
// (BOBYQA over the shifts, NNLS inside), starting from `start`. The law returned is of kind free.
struct PronyMasterFit {
  PronySeries series;
  ShiftLaw law;
};
PronyMasterFit fit_prony_master_free_shifts(const SweepData& data, const ShiftLaw& start, double Tref_C,
                                            const PronyMasterOptions& opt = {});

// Targets beyond the data: a CAM curve fitted to the isotherms (free shifts from `law`), sampled at
// two points a decade over [f_min, f_max] reduced where the shifted data do not reach; so that the
// series relaxes like a binder (viscous at low frequency, glassy at high) outside the measurements.
std::vector<ModulusPoint> master_curve_tail(const SweepData& data, const ShiftLaw& law, double Tref_C,
                                            const PronyMasterOptions& opt);

// The series at T: every time multiplied by a(T)/a(Tref).
PronySeries shifted(const PronySeries& s, const ShiftLaw& law, double Tref_C, double T_C);

}  // namespace asbal::rheology
