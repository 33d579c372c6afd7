// A binder model file (JSON), written by `asbal rheology prony --master` and read by the engine's
// users: the binder given once at a reference temperature — a Prony series or a Burgers element —
// with its shift law; at a temperature T every relaxation time (every dashpot, for Burgers) is
// multiplied by a(T)/a(Tref).
//
//   {"format": "asbal-binder", "version": 1, "kind": "prony" | "burgers", "reference_C": 25,
//    "modulus": "extensional",
//    "prony": [{"E_Pa": ..., "tau_s": ...}, ...]            (kind prony, at most kMaxPronyTerms terms)
//    "burgers": {"E1_Pa":, "eta1_Pa_s":, "E2_Pa":, "eta2_Pa_s":}   (kind burgers)
//    "shift": {"law": "wlf-arrhenius"|"wlf"|"arrhenius"|"free", "Td_C":, "C1":, "C2_C":, "Ea_J_per_mol":,
//              "R_J_per_molK":, "free": [{"T_C":, "log_a":}, ...]},
//    "source": "what it was fitted from"}
#pragma once

#include <complex>
#include <string>

#include "rheology/elements.hpp"
#include "rheology/prony.hpp"
#include "rheology/prony_master.hpp"
#include "rheology/shift.hpp"

namespace asbal::rheology {

struct BinderModel {
  enum class Kind { prony, burgers } kind = Kind::prony;
  double reference_C = 25.0;
  PronySeries prony;  // extensional strengths (Pa) and times (s) at reference_C
  Burgers burgers{};  // E1, λ1, E2, λ2 (Pa, Pa·s) at reference_C
  ShiftLaw shift;
  std::string source;

  // log10 a(T)/a(Tref); throws std::invalid_argument outside the shift law's range.
  [[nodiscard]] double log_shift(double T_C) const { return shift.log_shift(T_C, reference_C); }
  [[nodiscard]] PronySeries prony_at(double T_C) const;
  [[nodiscard]] Burgers burgers_at(double T_C) const;
  [[nodiscard]] std::complex<double> complex_modulus(double omega_rad_s, double T_C) const;
};

// Throws std::runtime_error "path:line: what was expected" for a malformed or out-of-range file
// (a term that is not positive, too many terms, an unknown law, a missing key).
BinderModel read_binder_model(const std::string& path);
BinderModel parse_binder_model(const std::string& text, const std::string& source);
std::string binder_model_json(const BinderModel& m);
void write_binder_model(const BinderModel& m, const std::string& path);  // temporary file, then rename

}  // namespace asbal::rheology
