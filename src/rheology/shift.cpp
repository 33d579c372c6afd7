#include "rheology/shift.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::rheology {

namespace {
constexpr double kKelvin = 273.15;
}

double wlf_log_shift(double T_C, double Td_C, double C1, double C2) {
  const double d = T_C - Td_C;
  if (C2 + d <= 0.0)
    throw std::invalid_argument(fmt::format("WLF shift undefined at T = {} °C (C2 + T − Td = {} ≤ 0)", T_C, C2 + d));
  return 0.0 - C1 * d / (C2 + d);  // +0 at Td, not −0
}

double arrhenius_log_shift(double T_C, double Td_C, double Ea_J_per_mol, double R_J_per_molK) {
  const double T = T_C + kKelvin;
  const double Td = Td_C + kKelvin;
  if (T <= 0.0) throw std::invalid_argument(fmt::format("temperature {} °C is below absolute zero", T_C));
  return Ea_J_per_mol / (std::numbers::ln10 * R_J_per_molK) * (1.0 / T - 1.0 / Td);
}

double ShiftLaw::log_shift_from_Td(double T_C) const {
  return T_C >= Td_C ? wlf_log_shift(T_C, Td_C, C1, C2) : arrhenius_log_shift(T_C, Td_C, Ea_J_per_mol, R_J_per_molK);
}

double ShiftLaw::log_shift(double T_C, double Tref_C) const {
  return log_shift_from_Td(T_C) - log_shift_from_Td(Tref_C);
}

std::string_view ShiftLaw::law_at(double T_C) const { return T_C >= Td_C ? "WLF" : "Arrhenius"; }

std::vector<MasterPoint> build_master_curve(const SweepData& data, const ShiftLaw& law, double Tref_C) {
  std::vector<MasterPoint> out;
  for (const auto& iso : data.isotherms) {
    const double a = std::pow(10.0, law.log_shift(iso.temperature_C, Tref_C));
    for (const auto& p : iso.points)
      out.push_back({iso.temperature_C, p.frequency_Hz, 2.0 * std::numbers::pi * p.frequency_Hz * a, p.G_star_Pa,
                     p.phase_deg});
  }
  return out;
}

}  // namespace asbal::rheology
