// SHRP core binder AAB-1 (tank), the binder of Chapter 4: its printed constants, the 1994 PACE
// two-Maxwell fits of Appendix G, and Tables 4.1 and 4.2 recomputed from them.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "rheology/conversion.hpp"
#include "rheology/master_curve.hpp"
#include "rheology/shift.hpp"
#include "rheology/sweep_data.hpp"

namespace asbal::rheology::aab1 {

// §4.3.2 (Anderson et al., 1994).
inline constexpr double Td_C = -11.6;            // defining temperature
inline constexpr double Tg_C = -13.9;            // glass temperature
inline constexpr double Gg_Pa = 8.91e8;          // glassy shear modulus
inline constexpr double omega_c_rad_s = 0.010715;  // crossover frequency
inline constexpr double R = 1.76;                // rheological index
inline constexpr double C1 = 19.0, C2 = 92.0;    // WLF (SHRP binders)
inline constexpr double Ea_J_per_mol = 261.0e3;  // Arrhenius, below Td
inline constexpr double Rgas_J_per_molK = 8.314;
inline constexpr double reference_C = 25.0;      // the temperature Table 4.1 refers to

ShiftLaw shift_law();
// The printed CA parameters as a curve; ωc is read as holding at 25 °C (the text: "the dynamic
// modulus at the reference temperature of 25 °C"). It does not reproduce Appendix G's data.
MasterCurve printed_master_curve();

// One temperature of Appendix G, as printed. Units as PACE printed them: MPa, MPa·s, s.
struct AppendixG {
  double T_C;
  std::array<double, 2> E_MPa, V_MPa_s;          // "E - V parameters" (E = 2 × strength)
  std::array<double, 2> strength_MPa, time_s;    // "relaxation spectrum"
  std::array<double, 2> storage_MPa, loss_MPa;   // derived extensional E', E'' at 10 and 5 Hz
  std::array<double, 2> phase_deg;               // derived phase angle at 10 and 5 Hz
};
const std::array<AppendixG, 4>& appendix_g();
const AppendixG& appendix_g_at(double T_C);  // throws for a temperature not in Appendix G

// Appendix G's units as a 2PM in Pa, Pa·s: Convention::pace uses the E, V columns (as Table 4.2
// does); Convention::strength uses strength and strength × time (reproduces the measured moduli).
TwoParallelMaxwell appendix_g_two_maxwell(const AppendixG& g, Convention c);

// The observed shear data printed in Appendix G (the same numbers as data/aab1_frequency_sweep.csv).
SweepData appendix_g_sweep();

// Table 4.1 as printed: log a(T) relative to 25 °C.
struct PrintedShift {
  double T_C, log_a;
};
const std::array<PrintedShift, 4>& printed_table_4_1();

struct Table41Row {
  double T_C;
  std::string_view law;  // "WLF" or "Arrhenius"
  double log_a_Td;       // relative to Td
  double log_a_ref;      // relative to Tref
};
std::vector<Table41Row> table_4_1(const ShiftLaw& law, double Tref_C, const std::vector<double>& temperatures_C);

// Table 4.2 as printed (Pa, Pa·s).
struct Table42Row {
  double T_C;
  TwoParallelMaxwell two_maxwell;
  Burgers burgers;
};
const std::array<Table42Row, 4>& printed_table_4_2();
// Appendix G's E, V (in the given convention) converted to Burgers, at 5, 15, 25, 35 °C.
std::vector<Table42Row> table_4_2_from_appendix_g(Convention c);

// The printed 5 °C row follows from Eii = 66.65 MPa (printed as 6.7e7), a decimal slip for Appendix
// G's 666.5 MPa; with Eii = 6.7e7 exactly E2 comes out 9.4e10 instead of the printed 9.5e10.
inline constexpr double printed_Eii_5C_Pa = 6.665e7;
TwoParallelMaxwell table_4_2_5C_as_printed();  // Appendix G's 5 °C E, V with Eii = 66.65 MPa

}  // namespace asbal::rheology::aab1
