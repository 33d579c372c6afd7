// The linear viscoelastic elements of Chapter 2 (docs/model.md §2): Maxwell, Kelvin–Voigt and Burgers.
// Unit-agnostic: "stress" and "strain" may as well be force and displacement (the DEM binder element
// uses Burgers with contact constants). Every parameter must be positive and finite (validate()).
//
// Each element has closed forms (stress under a constant strain rate from a given start, creep
// compliance J(t), relaxation modulus E(t), complex modulus E*(ω)) and a state that `advance`
// carries exactly over a step of constant strain rate (any dt; no allocation).
#pragma once

#include <complex>
#include <string>
#include <variant>

namespace asbal::rheology {

// Spring E and dashpot eta in series: ε̇ = σ̇/E + σ/η.
struct Maxwell {
  double E, eta;

  double relaxation_time() const { return eta / E; }
  // σ(t) under constant rate from σ(0) = sigma0 (docs/model.md §2.1).
  double stress_at(double t, double sigma0, double rate) const;
  double creep_compliance(double t) const;    // 1/E + t/η
  double relaxation_modulus(double t) const;  // E e^(−t/T)
  std::complex<double> complex_modulus(double omega) const;
  void validate() const;
};

// Spring E parallel to dashpot eta: σ = E ε + η ε̇. A rate jump Δε̇ jumps the stress by η Δε̇.
struct Kelvin {
  double E, eta;

  double relaxation_time() const { return eta / E; }
  // σ(t) under constant rate from strain ε(0) = strain0: E (ε0 + rate t) + η rate.
  double stress_at(double t, double strain0, double rate) const;
  double creep_compliance(double t) const;    // (1 − e^(−t/T))/E
  double relaxation_modulus(double t) const;  // E for t > 0 (plus η δ(t) at t = 0)
  std::complex<double> complex_modulus(double omega) const;
  void validate() const;
};

// Maxwell (E1, eta1) in series with Kelvin (E2, eta2): σ + p1 σ̇ + p2 σ̈ = q1 ε̇ + q2 ε̈.
struct Burgers {
  double E1, eta1, E2, eta2;

  double p1() const { return eta1 / E1 + eta1 / E2 + eta2 / E2; }
  double p2() const { return eta1 * eta2 / (E1 * E2); }
  double q1() const { return eta1; }
  double q2() const { return eta1 * eta2 / E2; }
  // Decay rates of the homogeneous solution, r1 ≥ r2 > 0 (r1 + r2 = p1/p2, r1 r2 = 1/p2), computed
  // without cancellation. r1 = r2 only in the limit E1/η2 → 0; everything below stays exact there.
  double r1() const;
  double r2() const;

  // σ(t) under constant rate from σ(0) = sigma0, with σ̇(0+) = E1·rate: docs/model.md §2.1 as printed
  // (the dissertation's α + β e^(−r1 t) + γ e^(−r2 t)), evaluated in a form stable at equal roots.
  double stress_at(double t, double sigma0, double rate) const;
  // The general solution: σ(0) = sigma0 and σ̇(0+) = stress_rate0 (for a state: stress_rate(s, rate)).
  double stress_at(double t, double sigma0, double rate, double stress_rate0) const;
  double stress_rate_at(double t, double sigma0, double rate, double stress_rate0) const;

  double creep_compliance(double t) const;    // 1/E1 + t/η1 + (1 − e^(−E2 t/η2))/E2
  double relaxation_modulus(double t) const;  // E(0+) = E1, E(∞) = 0
  std::complex<double> complex_modulus(double omega) const;
  void validate() const;
};

// The state of a Burgers element: its stress and the strain of its Kelvin part.
struct BurgersState {
  double stress = 0;
  double kelvin_strain = 0;
};

// σ̇ of the element in state s under strain rate `rate`: E1 (rate − σ/η1 − (σ − E2 εk)/η2).
double stress_rate(const Burgers& b, const BurgersState& s, double rate);

// Exact advance of a Burgers element over dt at constant strain rate `rate` (2×2 linear ODE solved in
// closed form / matrix exponential; unconditionally stable; any dt).
void advance(const Burgers& b, BurgersState& s, double rate, double dt);

// The exact step's coefficients over one dt: (σ, εk) ← rate·(σ∞, εk∞) + e^(A dt)·((σ, εk) − rate·(σ∞, εk∞)).
// The one Burgers step: BurgersPropagator applies it, and so does code that steps many elements at once
// (the DEM's vector pair loop). Default: the step of an element that keeps its state (identity).
struct BurgersStep {
  double phi[4] = {1, 0, 0, 1};  // e^(A dt), row-major
  double s_ss = 0, k_ss = 0;     // steady state per unit rate: σ = η1, εk = η1/E2
  void apply(double rate, double& stress, double& kelvin) const {
    const double ds = stress - rate * s_ss, dk = kelvin - rate * k_ss;
    stress = rate * s_ss + phi[0] * ds + phi[1] * dk;
    kelvin = rate * k_ss + phi[2] * ds + phi[3] * dk;
  }
};

// The same step with the matrix exponential computed once, for many elements sharing (b, dt).
class BurgersPropagator {
 public:
  BurgersPropagator(const Burgers& b, double dt);
  void advance(BurgersState& s, double rate) const { step_.apply(rate, s.stress, s.kelvin_strain); }
  const BurgersStep& step() const { return step_; }
  const double* phi() const { return step_.phi; }
  double steady_stress() const { return step_.s_ss; }
  double steady_kelvin() const { return step_.k_ss; }

 private:
  BurgersStep step_;
};

// The zero-state increment of the 1995 ASFORD code (docs/model.md §4.2 item 2): α + β e^(−r1 dt) + γ e^(−r2 dt)
// with σ(0) = 0 and ε̇0 = rate, i.e. the stress reached from rest after dt at constant rate. Stateless:
// an element integrated this way cannot relax; it exists to reproduce the dissertation's numbers.
double asbal1995_increment(const Burgers& b, double rate, double dt);

// Maxwell and Kelvin states and their exact steps, so the three elements can be driven alike.
struct MaxwellState {
  double stress = 0;
};
struct KelvinState {
  double strain = 0;
};
void advance(const Maxwell& m, MaxwellState& s, double rate, double dt);
void advance(const Kelvin& k, KelvinState& s, double rate, double dt);

using Element = std::variant<Maxwell, Kelvin, Burgers>;

std::string element_kind(const Element& e);                       // "maxwell", "kelvin", "burgers"
std::complex<double> complex_modulus(const Element& e, double omega);

// E*(ω) split as the dissertation tabulates it: storage E' = Re E*, loss E'' = Im E*, |E*|, and the
// phase angle δ = atan2(E'', E') in degrees.
struct DynamicModulus {
  double storage, loss, magnitude, phase_deg;
};
DynamicModulus dynamic_modulus(std::complex<double> e_star);
inline DynamicModulus dynamic_modulus(const Element& e, double omega) { return dynamic_modulus(complex_modulus(e, omega)); }
void validate(const Element& e);

}  // namespace asbal::rheology
