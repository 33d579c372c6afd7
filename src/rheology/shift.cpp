#include "rheology/shift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

std::string_view to_string(ShiftKind k) {
  switch (k) {
    case ShiftKind::wlf_arrhenius: return "wlf-arrhenius";
    case ShiftKind::wlf: return "wlf";
    case ShiftKind::arrhenius: return "arrhenius";
    case ShiftKind::free: return "free";
  }
  return "?";
}

ShiftKind parse_shift_kind(std::string_view s) {
  for (auto k : {ShiftKind::wlf_arrhenius, ShiftKind::wlf, ShiftKind::arrhenius, ShiftKind::free})
    if (s == to_string(k)) return k;
  throw std::invalid_argument(
      fmt::format("unknown shift law '{}': expected wlf-arrhenius, wlf, arrhenius or free", s));
}

std::pair<double, double> ShiftLaw::range() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  switch (kind) {
    case ShiftKind::wlf: return {Td_C - C2, inf};
    case ShiftKind::arrhenius:
    case ShiftKind::wlf_arrhenius: return {-kKelvin, inf};
    case ShiftKind::free: return table.empty() ? std::pair{0.0, -1.0} : std::pair{table.front().T_C, table.back().T_C};
  }
  return {0.0, -1.0};
}

void ShiftLaw::validate() const {
  auto need = [](bool ok, std::string_view what, double v) {
    if (!ok) throw std::invalid_argument(fmt::format("shift law: {} = {} is out of range", what, v));
  };
  need(std::isfinite(Td_C) && Td_C > -kKelvin, "Td (°C, above absolute zero)", Td_C);
  if (kind == ShiftKind::wlf || kind == ShiftKind::wlf_arrhenius) {
    need(std::isfinite(C1) && C1 >= 0, "C1 (finite, >= 0)", C1);
    need(std::isfinite(C2) && C2 > 0, "C2 (°C, finite, > 0)", C2);
  }
  if (kind == ShiftKind::arrhenius || kind == ShiftKind::wlf_arrhenius) {
    need(std::isfinite(Ea_J_per_mol) && Ea_J_per_mol > 0, "Ea (J/mol, > 0)", Ea_J_per_mol);
    need(std::isfinite(R_J_per_molK) && R_J_per_molK > 0, "R (J/(mol K), > 0)", R_J_per_molK);
  }
  if (kind == ShiftKind::free) {
    if (table.size() < 2) throw std::invalid_argument("shift law 'free': needs log a at two temperatures or more");
    for (std::size_t i = 0; i < table.size(); ++i) {
      need(std::isfinite(table[i].T_C) && std::isfinite(table[i].log_a), "a free shift's temperature", table[i].T_C);
      if (i && !(table[i].T_C > table[i - 1].T_C))
        throw std::invalid_argument(fmt::format("shift law 'free': temperatures must ascend ({} after {})",
                                                table[i].T_C, table[i - 1].T_C));
    }
  }
}

double ShiftLaw::log_shift_from_Td(double T_C) const {
  const auto [lo, hi] = range();
  const bool inside = kind == ShiftKind::free ? (T_C >= lo && T_C <= hi) : (T_C > lo && T_C <= hi);
  if (!std::isfinite(T_C) || !inside)
    throw std::invalid_argument(fmt::format("temperature {} °C is outside the {} shift law's range ({} to {} °C)", T_C,
                                        to_string(kind), lo, hi));
  switch (kind) {
    case ShiftKind::wlf: return wlf_log_shift(T_C, Td_C, C1, C2);
    case ShiftKind::arrhenius: return arrhenius_log_shift(T_C, Td_C, Ea_J_per_mol, R_J_per_molK);
    case ShiftKind::wlf_arrhenius:
      return T_C >= Td_C ? wlf_log_shift(T_C, Td_C, C1, C2) : arrhenius_log_shift(T_C, Td_C, Ea_J_per_mol, R_J_per_molK);
    case ShiftKind::free: {
      std::size_t i = 1;
      while (i + 1 < table.size() && table[i].T_C < T_C) ++i;
      const auto& a = table[i - 1];
      const auto& b = table[i];
      return a.log_a + (b.log_a - a.log_a) * (T_C - a.T_C) / (b.T_C - a.T_C);
    }
  }
  return 0.0;
}

double ShiftLaw::log_shift(double T_C, double Tref_C) const {
  return log_shift_from_Td(T_C) - log_shift_from_Td(Tref_C);
}

std::string_view ShiftLaw::law_at(double T_C) const {
  switch (kind) {
    case ShiftKind::wlf: return "WLF";
    case ShiftKind::arrhenius: return "Arrhenius";
    case ShiftKind::free: return "free";
    case ShiftKind::wlf_arrhenius: break;
  }
  return T_C >= Td_C ? "WLF" : "Arrhenius";
}

std::string ShiftLaw::describe() const {
  switch (kind) {
    case ShiftKind::wlf: return fmt::format("WLF about {:g} C: C1 {:.6g}, C2 {:.6g} C", Td_C, C1, C2);
    case ShiftKind::arrhenius:
      return fmt::format("Arrhenius about {:g} C: Ea {:.6g} kJ/mol", Td_C, Ea_J_per_mol / 1e3);
    case ShiftKind::wlf_arrhenius:
      return fmt::format("WLF above / Arrhenius below Td {:g} C: C1 {:.6g}, C2 {:.6g} C, Ea {:.6g} kJ/mol", Td_C, C1,
                         C2, Ea_J_per_mol / 1e3);
    case ShiftKind::free: {
      std::string s = "free shifts (log a):";
      for (const auto& p : table) s += fmt::format(" {:g} C {:.4f};", p.T_C, p.log_a);
      s.pop_back();
      return s;
    }
  }
  return "?";
}

ShiftLaw fit_wlf(const std::vector<double>& temperatures_C, const std::vector<double>& log_shifts, double Tref_C) {
  if (temperatures_C.size() != log_shifts.size() || temperatures_C.size() < 3)
    throw std::invalid_argument("fit_wlf: needs log a at three temperatures or more");
  double lowest = std::numeric_limits<double>::infinity();
  for (double T : temperatures_C) lowest = std::min(lowest, T - Tref_C);
  // With x = (T − Tref)/(C2 + T − Tref), log a = −C1 x: for a given C2, C1 is a linear fit through 0.
  auto solve = [&](double C2, double& C1) {
    double xx = 0, xy = 0;
    for (std::size_t i = 0; i < log_shifts.size(); ++i) {
      const double x = (temperatures_C[i] - Tref_C) / (C2 + temperatures_C[i] - Tref_C);
      xx += x * x, xy += x * log_shifts[i];
    }
    C1 = xx > 0 ? -xy / xx : 0.0;
    double sse = 0;
    for (std::size_t i = 0; i < log_shifts.size(); ++i) {
      const double x = (temperatures_C[i] - Tref_C) / (C2 + temperatures_C[i] - Tref_C);
      sse += (log_shifts[i] + C1 * x) * (log_shifts[i] + C1 * x);
    }
    return sse;
  };
  // Golden-section search on log(C2 − C2min) over a wide bracket, after a coarse scan for the basin.
  const double c2min = std::max(0.0, -lowest);
  auto f = [&](double u) { double C1; return solve(c2min + std::exp(u), C1); };
  double best_u = 0, best = std::numeric_limits<double>::infinity();
  for (double u = std::log(1e-2); u <= std::log(1e4); u += 0.05)
    if (const double v = f(u); v < best) best = v, best_u = u;
  double a = best_u - 0.05, b = best_u + 0.05;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200 && b - a > 1e-13; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (f(c) < f(d)) b = d; else a = c;
  }
  ShiftLaw law;
  law.kind = ShiftKind::wlf;
  law.Td_C = Tref_C;
  law.C2 = c2min + std::exp((a + b) / 2);
  solve(law.C2, law.C1);
  return law;
}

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
