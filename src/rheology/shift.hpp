// Time–temperature shift factors (docs/model.md §3, Chapter 4, Appendix F).
//
// log a(T) relative to the temperature Td: by default (AAB-1's pair) WLF at and above the defining
// temperature Td, Arrhenius below it; or WLF alone, Arrhenius alone, or free tabulated shifts.
// Temperatures in °C (the Arrhenius law converts to kelvin itself). A reduced frequency relative to
// a reference temperature is ω·a(T)/a(Tref), i.e. log ωr = log ω + log_shift(T, Tref).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rheology/sweep_data.hpp"

namespace asbal::rheology {

// The laws a binder's shift factors may follow. Td_C is the temperature at which log a = 0 for the
// closed-form laws: the defining temperature of the WLF/Arrhenius pair, the reference of a plain WLF
// or Arrhenius law. `free`: log a tabulated at the isotherms' temperatures (fitted or given),
// piecewise linear in T between them and undefined outside them.
enum class ShiftKind { wlf_arrhenius, wlf, arrhenius, free };
std::string_view to_string(ShiftKind k);
ShiftKind parse_shift_kind(std::string_view s);  // "wlf-arrhenius" | "wlf" | "arrhenius" | "free"

struct FreeShift {
  double T_C;
  double log_a;  // log10 a(T)/a(Td_C)
};

struct ShiftLaw {
  double Td_C = -11.6;            // temperature of log a = 0 (°C)
  double C1 = 19.0;               // WLF constants (C2 in °C)
  double C2 = 92.0;
  double Ea_J_per_mol = 261.0e3;  // Arrhenius activation energy (below Td for the pair)
  double R_J_per_molK = 8.314;    // gas constant
  ShiftKind kind = ShiftKind::wlf_arrhenius;
  std::vector<FreeShift> table;   // kind free: ascending temperatures, at least two

  // log10 a(T)/a(Td). Throws std::invalid_argument naming T and the law's range outside it.
  [[nodiscard]] double log_shift_from_Td(double T_C) const;
  // log10 a(T)/a(Tref) = log_shift_from_Td(T) − log_shift_from_Td(Tref).
  [[nodiscard]] double log_shift(double T_C, double Tref_C) const;
  // "WLF", "Arrhenius" or "free": the law used for T.
  [[nodiscard]] std::string_view law_at(double T_C) const;
  // The temperatures (°C) where the law is defined: [lo, hi], open at lo for WLF (T > Td − C2).
  [[nodiscard]] std::pair<double, double> range() const;
  // One line naming the law and its constants, for outputs.
  [[nodiscard]] std::string describe() const;
  // Throws std::invalid_argument when a constant is not finite or out of its domain (C1 ≥ 0, C2 > 0,
  // Ea > 0, a free table of ascending finite points).
  void validate() const;
};

// WLF constants relative to Tref fitted to log a(T)/a(Tref) at the given temperatures (least squares;
// C2 by a bracketed one-dimensional search, C1 then in closed form). Needs three temperatures or more.
ShiftLaw fit_wlf(const std::vector<double>& temperatures_C, const std::vector<double>& log_shifts, double Tref_C);

double wlf_log_shift(double T_C, double Td_C, double C1, double C2);
double arrhenius_log_shift(double T_C, double Td_C, double Ea_J_per_mol, double R_J_per_molK);

// One measured point moved onto the master curve at Tref.
struct MasterPoint {
  double temperature_C;        // temperature it was measured at
  double frequency_Hz;         // measured frequency
  double reduced_omega_rad_s;  // 2π f · a(T)/a(Tref)
  double G_star_Pa;            // |G*| (shear, Pa), unchanged by the horizontal shift
  double phase_deg;
};

// Shifts every isotherm horizontally to Tref with the law's shift factors.
std::vector<MasterPoint> build_master_curve(const SweepData& data, const ShiftLaw& law, double Tref_C);

}  // namespace asbal::rheology
