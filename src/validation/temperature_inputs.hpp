// The binder and particle inputs of the temperature series (docs/model.md §10, Chapter 4): at each
// temperature the isotherm of a frequency sweep is fitted exactly at its first two frequencies
// (PACE's fit, 10 and 5 Hz), reported in PACE's convention (E = 2 × mode strength, Appendix G's E
// column, which is what Table 4.2 converted) and converted to the Burgers element (Appendix H). The
// decks get the same numbers from their ISOTHERMS, COHLAW, EXPANSION and TEMPERATURE commands.
#pragma once

#include <string>

#include "deck/temperature.hpp"
#include "rheology/conversion.hpp"
#include "rheology/sweep_data.hpp"

namespace asbal::validation {

// Thermal expansion of the aggregate: the seed's stated 14.4e-6 /°C (quartzite pebble), about 25 °C.
inline constexpr double kExpansionPerC = 14.4e-6;
inline constexpr double kRadiusReferenceC = 25.0;
// The binder cohesion: 1E5 Pa at 25 °C, one decade per 10 °C (section 4.4).
inline constexpr deck::CohesionLaw kCohesionLaw{1e5, 25.0, 10.0};
inline constexpr deck::ExpansionLaw kExpansionLaw{kExpansionPerC, kRadiusReferenceC};

struct TemperatureInputs {
  double T_C = 25;
  rheology::TwoParallelMaxwell two_maxwell{};  // Ei, Vi, Eii, Vii (Pa, Pa·s), PACE's convention
  rheology::Burgers burgers{};                 // E1, λ1, E2, λ2 (Pa, Pa·s): the deck's NORMAL/SHEAR binder
  double rms_misfit = 0;                       // of the fit over every frequency of the isotherm
  double cohesion_Pa = 0;                      // 1e5 Pa at 25 °C, one decade per 10 °C
  double r1_mm = 10, r2_mm = 15;               // size 1 and 2 radii
};

// Throws (from the rheology toolkit) when the sweep has no isotherm at T or the fit fails.
TemperatureInputs temperature_inputs(const rheology::SweepData& sweep, double T_C);

}  // namespace asbal::validation
