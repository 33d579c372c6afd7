// The binder, the binder cohesion and the radii at a temperature (docs/model.md §10): the computation
// behind the deck's BMODEL, ISOTHERMS, COHLAW, EXPANSION and TEMPERATURE commands (docs/deck.md),
// shared with the Python module. It knows the rheology toolkit and the engine's value types only.
#pragma once

#include <optional>
#include <string>

#include "dem/law/prony_element.hpp"
#include "rheology/binder_model.hpp"
#include "rheology/elements.hpp"
#include "rheology/sweep_data.hpp"

namespace asbal::deck {

// Temperatures a deck may give (°C), as the rheology commands take them.
inline constexpr double kMinTemperatureC = -100, kMaxTemperatureC = 250;
// A binder model or sweep file is read whole: at most this many bytes.
inline constexpr long kMaxBinderFileBytes = 1 << 20;

// Throws std::invalid_argument naming `what` unless T is finite and within the bounds above.
void check_temperature(double T_C, const char* what);

// x as a deck that printed it would give it back: to n significant digits (round_digits) or to n
// decimal places (round_decimals), correctly rounded both ways; n = 0 (digits) or −1 (decimals): x.
// For decks that must reproduce runs whose constants were printed into them.
inline constexpr int kMaxDigits = 17, kMaxDecimals = 12;
double round_digits(double x, int n);
double round_decimals(double x, int n);

// The dissertation's route (Chapter 4, Appendix H): the isotherm at T fitted by two parallel Maxwell
// units exact at its first two frequencies (PACE's fit: 10 and 5 Hz of AAB-1), in PACE's convention
// (E = 2 × mode strength, as Table 4.2), converted to the Burgers element: E1, λ1, E2, λ2 (Pa, Pa·s).
// Throws (std::invalid_argument) naming the isotherms when the sweep has none at T.
rheology::Burgers dissertation_burgers(const rheology::SweepData& sweep, double T_C);

// A Prony series as the engine's element takes it: every strength × factor (the deck's conversion to
// contact constants, or 1 where the engine converts), no equilibrium spring. Throws
// std::invalid_argument beyond dem::kMaxBinderTerms terms.
dem::PronyBinder prony_binder(const rheology::PronySeries& s, double factor);

// A binder that follows temperature: a binder model file (Prony terms or a Burgers element at its
// reference temperature, times shifted by a(T)), or measured isotherms (the dissertation's route).
struct TemperatureBinder {
  enum class Kind { model, isotherms } kind = Kind::model;
  std::string file;               // as resolved, for messages
  rheology::BinderModel model;    // kind model
  rheology::SweepData sweep;      // kind isotherms
  double mastic = 1;              // stiffening of the binder by the fines: every modulus × mastic
  int digits = 0;                 // > 0: the material constants at T rounded to so many digits
  // CONSTANTS AS-GIVEN: contact constant = material modulus × length (normal, shear; the deck's
  // length unit). Unset: the deck must use CONSTANTS FILM, where the engine takes A_pap/Lmin.
  std::optional<double> length_n, length_s;

  bool prony() const { return kind == Kind::model && model.kind == rheology::BinderModel::Kind::prony; }
  // The Burgers element at T in material units (Pa, Pa·s), mastic factor applied (not prony()).
  rheology::Burgers burgers_at(double T_C) const;
  // The Prony series at T: every time × a(T)/a(Tref), strengths × mastic (prony() only).
  rheology::PronySeries prony_at(double T_C) const;
  // log10 a(T)/a(Tref) of a model; 0 for isotherms (each is measured at its own temperature).
  double log_shift(double T_C) const;
  // The material moduli's contact constants in one direction: × length (AS-GIVEN) or as they are (FILM).
  double contact_factor(bool shear, bool film) const;
};

// Reads a binder model (JSON, rheology/binder_model.hpp) or a frequency sweep (CSV,
// rheology/sweep_data.hpp); errors name the file (and its line where the reader knows it).
TemperatureBinder load_binder_model(const std::string& path);
TemperatureBinder load_isotherms(const std::string& path);

// acoh(T) = acoh_ref · 10^(−(T − Tref)/degrees_per_decade): the dissertation's binder cohesion,
// one decade per 10 °C about 1E5 Pa at 25 °C.
struct CohesionLaw {
  double acoh_ref = 0;            // stress (Pa)
  double Tref_C = 25;
  double degrees_per_decade = 10;
  double at(double T_C) const;
  void validate() const;          // throws std::invalid_argument naming the bad argument
};

// r(T) = r_ref · (1 + α (T − Tref)): the aggregate's linear thermal expansion.
struct ExpansionLaw {
  double alpha_per_C = 0;
  double Tref_C = 25;
  int decimals = -1;                // >= 0: the radii rounded to so many decimal places
  double factor(double T_C) const;  // 1 + α (T − Tref): at least 0.65 within the bounds of validate()
  double radius(double r_ref, double T_C) const { return round_decimals(r_ref * factor(T_C), decimals); }
  void validate() const;
};

}  // namespace asbal::deck
