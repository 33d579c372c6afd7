#include "rheology/aab1.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::rheology::aab1 {

ShiftLaw shift_law() { return {Td_C, C1, C2, Ea_J_per_mol, Rgas_J_per_molK, ShiftKind::wlf_arrhenius, {}}; }

MasterCurve printed_master_curve() { return MasterCurve::christensen_anderson(Gg_Pa, omega_c_rad_s, R); }

const std::array<AppendixG, 4>& appendix_g() {
  static const std::array<AppendixG, 4> g{{
      {5, {1840., 666.5}, {1404., 12.57}, {919.9, 333.3}, {0.76338, 0.01885}, {1114.05, 1004.81}, {183.43, 184.42},
       {9.350, 10.400}},
      {15, {931.0, 602.1}, {402.5, 9.99}, {465.5, 301.1}, {0.43227, 0.01660}, {621.71, 527.35}, {167.52, 157.51},
       {15.080, 16.630}},
      {25, {428.2, 443.7}, {120.6, 6.420}, {214.1, 221.8}, {0.28170, 0.01447}, {313.81, 249.40}, {122.48, 107.46},
       {21.320, 23.310}},
      {35, {168.2, 273.0}, {33.11, 3.379}, {84.12, 136.5}, {0.19681, 0.01238}, {135.01, 99.90}, {72.91, 59.36},
       {28.370, 30.720}},
  }};
  return g;
}

const AppendixG& appendix_g_at(double T_C) {
  for (const auto& g : appendix_g())
    if (std::abs(g.T_C - T_C) < 1e-9) return g;
  throw std::invalid_argument(fmt::format("Appendix G has no fit at {:g} °C (it has 5, 15, 25, 35 °C)", T_C));
}

TwoParallelMaxwell appendix_g_two_maxwell(const AppendixG& g, Convention c) {
  constexpr double MPa = 1e6;
  if (c == Convention::pace) return {g.E_MPa[0] * MPa, g.V_MPa_s[0] * MPa, g.E_MPa[1] * MPa, g.V_MPa_s[1] * MPa};
  return {g.strength_MPa[0] * MPa, g.strength_MPa[0] * g.time_s[0] * MPa, g.strength_MPa[1] * MPa,
          g.strength_MPa[1] * g.time_s[1] * MPa};
}

SweepData appendix_g_sweep() {
  static constexpr const char* kCsv =
      "temperature_C,frequency_Hz,G_star_psi,phase_deg\n"
      "5,10.0,54585,9.3\n5,5.0,49390,10.4\n5,2.0,42571,11.9\n5,1.0,37534,13.2\n5,0.5,32676,14.6\n"
      "5,0.2,26638,16.6\n5,0.1,22437,18.3\n"
      "15,10.0,31129,15.1\n15,5.0,26608,16.6\n15,2.0,21134,18.9\n15,1.0,17428,20.7\n15,0.5,14131,22.6\n"
      "15,0.2,10421,25.4\n15,0.1,8100,27.6\n"
      "25,10.0,16286,21.3\n25,5.0,13129,23.3\n25,2.0,9604,26.1\n25,1.0,7418,28.4\n25,0.5,5618,30.7\n"
      "25,0.2,3774,34.0\n25,0.1,2728,36.5\n"
      "35,10.0,7418,28.4\n35,5.0,5618,30.7\n35,2.0,3774,34.0\n35,1.0,2728,36.5\n35,0.5,1932,39.1\n"
      "35,0.2,1186,42.6\n35,0.1,801,45.3\n";
  std::istringstream in(kCsv);
  return read_sweep(in, "(built-in copy of Appendix G's observed shear data)");
}

const std::array<PrintedShift, 4>& printed_table_4_1() {
  static const std::array<PrintedShift, 4> t{{{5, 2.5}, {15, 1.1}, {25, 0.0}, {35, -1.0}}};
  return t;
}

std::vector<Table41Row> table_4_1(const ShiftLaw& law, double Tref_C, const std::vector<double>& temperatures_C) {
  std::vector<Table41Row> rows;
  for (const double T : temperatures_C)
    rows.push_back({T, law.law_at(T), law.log_shift_from_Td(T), law.log_shift(T, Tref_C)});
  return rows;
}

const std::array<Table42Row, 4>& printed_table_4_2() {
  static const std::array<Table42Row, 4> t{{
      {5, {1.8e9, 1.4e9, 6.7e7, 1.3e7}, {1.9e9, 1.4e9, 9.5e10, 1.8e10}},
      {15, {9.3e8, 4.0e8, 6.0e8, 9.9e6}, {1.5e9, 4.1e8, 2.7e9, 7.2e7}},
      {25, {4.3e8, 1.2e8, 4.4e8, 6.4e6}, {8.7e8, 1.3e8, 1.0e9, 2.9e7}},
      {35, {1.7e8, 3.3e7, 2.7e8, 3.4e6}, {4.4e8, 3.6e7, 3.8e8, 1.1e7}},
  }};
  return t;
}

std::vector<Table42Row> table_4_2_from_appendix_g(Convention c) {
  std::vector<Table42Row> rows;
  for (const auto& g : appendix_g()) {
    const auto m = appendix_g_two_maxwell(g, c);
    rows.push_back({g.T_C, m, to_burgers(m)});
  }
  return rows;
}

TwoParallelMaxwell table_4_2_5C_as_printed() {
  auto m = appendix_g_two_maxwell(appendix_g_at(5.0), Convention::pace);
  m.Eii = printed_Eii_5C_Pa;
  return m;
}

}  // namespace asbal::rheology::aab1
