// Time–temperature shift factors (model.md §3, Chapter 4, Appendix F).
//
// log a(T) relative to the defining temperature Td: WLF at and above Td, Arrhenius below Td.
// Temperatures in °C (the Arrhenius law converts to kelvin itself). A reduced frequency relative to
// a reference temperature is ω·a(T)/a(Tref), i.e. log ωr = log ω + log_shift(T, Tref).
#pragma once

#include <string_view>
#include <vector>

#include "rheology/sweep_data.hpp"

namespace asbal::rheology {

struct ShiftLaw {
  double Td_C = -11.6;            // defining temperature (°C)
  double C1 = 19.0;               // WLF constants (C2 in °C)
  double C2 = 92.0;
  double Ea_J_per_mol = 261.0e3;  // Arrhenius activation energy for flow below Td
  double R_J_per_molK = 8.314;    // gas constant

  // log10 a(T)/a(Td).
  [[nodiscard]] double log_shift_from_Td(double T_C) const;
  // log10 a(T)/a(Tref) = log_shift_from_Td(T) − log_shift_from_Td(Tref).
  [[nodiscard]] double log_shift(double T_C, double Tref_C) const;
  // "WLF" or "Arrhenius": the law used for T.
  [[nodiscard]] std::string_view law_at(double T_C) const;
};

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
