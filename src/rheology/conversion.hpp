// Two-parallel-Maxwell (2PM) ⇄ Burgers (docs/model.md §3, Appendix H). Both elements obey
// σ + p1 σ̇ + p2 σ̈ = q1 ε̇ + q2 ε̈, so the conversion is exact both ways and the two have the same
// complex modulus at every frequency. Units: moduli Pa, viscosities Pa·s (any consistent units work).
#pragma once

#include <complex>

#include "rheology/elements.hpp"
#include "rheology/prony.hpp"

namespace asbal::rheology {

// Maxwell units (Ei, Vi) and (Eii, Vii) in parallel; Table 4.2's names.
struct TwoParallelMaxwell {
  double Ei, Vi, Eii, Vii;

  [[nodiscard]] double p1() const { return Vi / Ei + Vii / Eii; }
  [[nodiscard]] double p2() const { return (Vi / Ei) * (Vii / Eii); }
  [[nodiscard]] double q1() const { return Vi + Vii; }
  [[nodiscard]] double q2() const { return (Ei + Eii) * p2(); }
  [[nodiscard]] std::complex<double> complex_modulus(double omega_rad_s) const;
};

// E1 = Ei + Eii, η1 = Vi + Vii, τ2 = p2 E1/η1, E2 = η1/(p1 − η1/E1 − τ2), η2 = τ2 E2.
// Throws std::invalid_argument unless every parameter is positive and finite.
Burgers to_burgers(const TwoParallelMaxwell& m);

// The inverse: times τi ≥ τii are the roots of τ² − p1 τ + p2 (real for any positive Burgers
// element), Ei + Eii = q2/p2 = E1 and Ei τi + Eii τii = q1 = η1.
TwoParallelMaxwell to_two_parallel_maxwell(const Burgers& b);

// A two-term Prony series as 2PM constants in a convention: E = factor × strength, V = E × time
// (factor 2 for Convention::pace, Appendix G's E column; 1 for Convention::strength).
TwoParallelMaxwell to_two_parallel_maxwell(const PronySeries& s, Convention c);
PronySeries to_prony(const TwoParallelMaxwell& m, Convention c);

}  // namespace asbal::rheology
