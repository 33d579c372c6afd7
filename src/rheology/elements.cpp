#include "rheology/elements.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::rheology {
namespace {

void require_positive(double v, const char* element, const char* name) {
  if (!(v > 0) || !std::isfinite(v))
    throw std::invalid_argument(fmt::format("{} element: {} must be positive and finite, got {}", element, name, v));
}

// (1 − e^(−u))/u, exact at u = 0.
double phi(double u) { return u == 0 ? 1.0 : -std::expm1(-u) / u; }

// Decay rates of a Burgers element. With x = E1/η1, y = E1/η2, z = E2/η2: r1 + r2 = x + y + z,
// r1 r2 = x z, and (r1 − r2)² = (x − z)² + y (y + 2x + 2z), a sum of non-negative terms.
struct Roots {
  double r1, r2, d;  // d = r1 − r2
};
Roots roots(const Burgers& b) {
  const double x = b.E1 / b.eta1, y = b.E1 / b.eta2, z = b.E2 / b.eta2;
  const double d = std::sqrt((x - z) * (x - z) + y * (y + 2 * x + 2 * z));
  const double r1 = 0.5 * (x + y + z + d);
  return {r1, x * z / r1, d};
}

// e^(−r2 t) and the divided difference D(t) = (e^(−r2 t) − e^(−r1 t))/(r1 − r2) (→ t e^(−r t) at r1 = r2).
struct Decay {
  double e2, D;
};
Decay decay(const Roots& r, double t) {
  const double e2 = std::exp(-r.r2 * t);
  return {e2, e2 * t * phi(r.d * t)};
}

}  // namespace

// ---- Maxwell ----
double Maxwell::stress_at(double t, double sigma0, double rate) const {
  const double u = t / relaxation_time();
  return eta * rate * -std::expm1(-u) + sigma0 * std::exp(-u);
}
double Maxwell::creep_compliance(double t) const { return 1 / E + t / eta; }
double Maxwell::relaxation_modulus(double t) const { return E * std::exp(-t / relaxation_time()); }
std::complex<double> Maxwell::complex_modulus(double omega) const {
  const std::complex<double> iwl{0, omega * eta};
  return iwl * E / (E + iwl);
}
void Maxwell::validate() const {
  require_positive(E, "Maxwell", "E");
  require_positive(eta, "Maxwell", "eta");
}

// ---- Kelvin ----
double Kelvin::stress_at(double t, double strain0, double rate) const { return E * (strain0 + rate * t) + eta * rate; }
double Kelvin::creep_compliance(double t) const { return -std::expm1(-t / relaxation_time()) / E; }
double Kelvin::relaxation_modulus(double /*t*/) const { return E; }
std::complex<double> Kelvin::complex_modulus(double omega) const { return {E, omega * eta}; }
void Kelvin::validate() const {
  require_positive(E, "Kelvin", "E");
  require_positive(eta, "Kelvin", "eta");
}

// ---- Burgers ----
double Burgers::r1() const { return roots(*this).r1; }
double Burgers::r2() const { return roots(*this).r2; }

// σ(t) = α + (σ0 − α) e^(−r2 t) + (σ̇0 + r2 (σ0 − α)) D(t), α = q1 ε̇0: the solution of the ODE with
// σ(0) = σ0, σ̇(0+) = σ̇0, written with D so it stays exact as r1 → r2.
double Burgers::stress_at(double t, double sigma0, double rate, double stress_rate0) const {
  const Roots r = roots(*this);
  const Decay k = decay(r, t);
  const double alpha = q1() * rate, u = sigma0 - alpha;
  return alpha + u * k.e2 + (stress_rate0 + r.r2 * u) * k.D;
}
double Burgers::stress_rate_at(double t, double sigma0, double rate, double stress_rate0) const {
  const Roots r = roots(*this);
  const Decay k = decay(r, t);
  const double u = sigma0 - q1() * rate;
  // D'(t) = (r1 e^(−r1 t) − r2 e^(−r2 t))/(r1 − r2) = e^(−r2 t) − r1 D(t); the first form where the roots are apart.
  const double dD = r.d * t > 1 ? (r.r1 * std::exp(-r.r1 * t) - r.r2 * k.e2) / r.d : k.e2 - r.r1 * k.D;
  return -r.r2 * u * k.e2 + (stress_rate0 + r.r2 * u) * dD;
}
double Burgers::stress_at(double t, double sigma0, double rate) const { return stress_at(t, sigma0, rate, E1 * rate); }

double Burgers::creep_compliance(double t) const {
  return 1 / E1 + t / eta1 - std::expm1(-E2 * t / eta2) / E2;
}
double Burgers::relaxation_modulus(double t) const {
  // Response to a unit strain step: σ(0+) = E1 with the dashpots still, σ̇(0+) = −E1² (1/η1 + 1/η2).
  return stress_at(t, E1, 0, -E1 * E1 * (1 / eta1 + 1 / eta2));
}
std::complex<double> Burgers::complex_modulus(double omega) const {
  const std::complex<double> num{-q2() * omega * omega, q1() * omega};
  const std::complex<double> den{1 - p2() * omega * omega, p1() * omega};
  return num / den;
}
void Burgers::validate() const {
  require_positive(E1, "Burgers", "E1");
  require_positive(eta1, "Burgers", "eta1");
  require_positive(E2, "Burgers", "E2");
  require_positive(eta2, "Burgers", "eta2");
}

double stress_rate(const Burgers& b, const BurgersState& s, double rate) {
  return b.E1 * (rate - s.stress / b.eta1 - (s.stress - b.E2 * s.kelvin_strain) / b.eta2);
}

// State x = (σ, εk) obeys ẋ = A x + (E1 ε̇, 0) with A = [[−(x+y), y E2], [1/η2, −z]]; its steady state
// is σ = η1 ε̇, εk = η1 ε̇/E2, and e^(A t) = e^(−r2 t) I + D(t) (A + r2 I) (Sylvester, exact at r1 = r2).
BurgersPropagator::BurgersPropagator(const Burgers& b, double dt) {
  const Roots r = roots(b);
  const Decay k = decay(r, dt);
  const double x = b.E1 / b.eta1, y = b.E1 / b.eta2, z = b.E2 / b.eta2;
  step_.phi[0] = k.e2 + k.D * (r.r2 - x - y);
  step_.phi[1] = k.D * y * b.E2;
  step_.phi[2] = k.D / b.eta2;
  step_.phi[3] = k.e2 + k.D * (r.r2 - z);
  step_.s_ss = b.eta1;
  step_.k_ss = b.eta1 / b.E2;
}

void advance(const Burgers& b, BurgersState& s, double rate, double dt) { BurgersPropagator(b, dt).advance(s, rate); }

double asbal1995_increment(const Burgers& b, double rate, double dt) { return b.stress_at(dt, 0, rate); }

void advance(const Maxwell& m, MaxwellState& s, double rate, double dt) { s.stress = m.stress_at(dt, s.stress, rate); }
void advance(const Kelvin& /*k*/, KelvinState& s, double rate, double dt) { s.strain += rate * dt; }

namespace {
template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;  // for compilers without aggregate deduction (clang 14, the fuzz build)
}  // namespace

std::string element_kind(const Element& e) {
  return std::visit(overloaded{[](const Maxwell&) { return std::string("maxwell"); },
                               [](const Kelvin&) { return std::string("kelvin"); },
                               [](const Burgers&) { return std::string("burgers"); }},
                    e);
}
std::complex<double> complex_modulus(const Element& e, double omega) {
  return std::visit([omega](const auto& el) { return el.complex_modulus(omega); }, e);
}
DynamicModulus dynamic_modulus(std::complex<double> e) {
  return {e.real(), e.imag(), std::abs(e), std::atan2(e.imag(), e.real()) * 180 / std::numbers::pi};
}
void validate(const Element& e) {
  std::visit([](const auto& el) { el.validate(); }, e);
}

}  // namespace asbal::rheology
