#include "rheology/conversion.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::rheology {

namespace {
bool positive(double x) { return std::isfinite(x) && x > 0.0; }
}  // namespace

std::complex<double> TwoParallelMaxwell::complex_modulus(double omega) const {
  const std::complex<double> a{0.0, omega * Vi / Ei}, b{0.0, omega * Vii / Eii};
  return Ei * a / (1.0 + a) + Eii * b / (1.0 + b);
}

Burgers to_burgers(const TwoParallelMaxwell& m) {
  if (!(positive(m.Ei) && positive(m.Vi) && positive(m.Eii) && positive(m.Vii)))
    throw std::invalid_argument(fmt::format(
        "two-Maxwell parameters must be positive and finite (Ei {}, Vi {}, Eii {}, Vii {})", m.Ei, m.Vi, m.Eii, m.Vii));
  const double E1 = m.Ei + m.Eii;
  const double eta1 = m.Vi + m.Vii;
  const double tau2 = m.p2() * E1 / eta1;
  // p1 − η1/E1 − τ2 = (Ei Eii (τi − τii)²) / (E1 η1) > 0: written so, it has no cancellation.
  const double ti = m.Vi / m.Ei, tii = m.Vii / m.Eii;
  const double denom = m.Ei * m.Eii * (ti - tii) * (ti - tii) / (E1 * eta1);
  if (!(denom > 0.0))
    throw std::invalid_argument(fmt::format(
        "two-Maxwell units with equal relaxation times ({} s) are a single Maxwell element; no Burgers element",
        ti));
  const double E2 = eta1 / denom;
  return Burgers{E1, eta1, E2, tau2 * E2};
}

TwoParallelMaxwell to_two_parallel_maxwell(const Burgers& b) {
  if (!(positive(b.E1) && positive(b.eta1) && positive(b.E2) && positive(b.eta2)))
    throw std::invalid_argument(fmt::format("Burgers parameters must be positive and finite (E1 {}, η1 {}, E2 {}, η2 {})",
                                            b.E1, b.eta1, b.E2, b.eta2));
  const double p1 = b.p1(), p2 = b.p2();
  const double ti = 0.5 * (p1 + std::sqrt(std::max(0.0, p1 * p1 - 4.0 * p2)));
  const double tii = p2 / ti;
  const double E = b.q2() / p2;  // = E1
  const double Ei = (b.q1() - E * tii) / (ti - tii);
  const double Eii = E - Ei;
  return {Ei, Ei * ti, Eii, Eii * tii};
}

TwoParallelMaxwell to_two_parallel_maxwell(const PronySeries& s, Convention c) {
  if (s.terms.size() != 2)
    throw std::invalid_argument(fmt::format("a two-Maxwell element needs a 2-term Prony series, got {}", s.terms.size()));
  const double f = convention_factor(c);
  const auto& a = s.terms[0];
  const auto& d = s.terms[1];
  return {f * a.strength_Pa, f * a.viscosity_Pa_s(), f * d.strength_Pa, f * d.viscosity_Pa_s()};
}

PronySeries to_prony(const TwoParallelMaxwell& m, Convention c) {
  const double f = convention_factor(c);
  PronySeries s{{{m.Ei / f, m.Vi / m.Ei}, {m.Eii / f, m.Vii / m.Eii}}};
  if (s.terms[0].time_s < s.terms[1].time_s) std::swap(s.terms[0], s.terms[1]);
  return s;
}

}  // namespace asbal::rheology
