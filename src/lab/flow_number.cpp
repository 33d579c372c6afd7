#include "lab/flow_number.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <nlopt.hpp>

namespace asbal::lab {

double Francken::strain(double N) const { return A * std::pow(N, B) + C * (std::exp(D * N) - 1); }
double Francken::rate(double N) const { return A * B * std::pow(N, B - 1) + C * D * std::exp(D * N); }
double Francken::curvature(double N) const { return A * B * (B - 1) * std::pow(N, B - 2) + C * D * D * std::exp(D * N); }

FlowNumber flow_number(const std::vector<double>& N, const std::vector<double>& e) {
  if (N.size() != e.size() || N.size() < 6)
    throw std::invalid_argument(fmt::format("flow number: {} cycles and {} strains, needs six points or more", N.size(), e.size()));
  const double Nmax = *std::max_element(N.begin(), N.end());
  const double emax = *std::max_element(e.begin(), e.end());
  if (!(emax > 0)) throw std::invalid_argument("flow number: the permanent strain never grows");
  struct Ctx {
    const std::vector<double>* N;
    const std::vector<double>* e;
    double scale, Nmax;
  } ctx{&N, &e, emax, Nmax};
  // Parameters scaled to order one: A = a·emax, B = b, C = c·emax, D = d/Nmax.
  std::vector<double> best;
  double best_f = 1e300;
  for (double d0 : {0.5, 2.0, 5.0}) {
    std::vector<double> x = {0.5, 0.3, 0.01, d0};
    nlopt::opt o(nlopt::LN_BOBYQA, 4);
    o.set_lower_bounds({0, 0, 0, 0});
    o.set_upper_bounds({10, 1, 10, 50});
    o.set_min_objective(
        [](unsigned, const double* p, double*, void* d) {
          const auto* c = static_cast<const Ctx*>(d);
          const Francken f{p[0] * c->scale, p[1], p[2] * c->scale, p[3] / c->Nmax};
          double s = 0;
          for (std::size_t i = 0; i < c->N->size(); ++i) {
            const double r = (f.strain((*c->N)[i]) - (*c->e)[i]) / c->scale;
            s += r * r;
          }
          return s;
        },
        &ctx);
    o.set_xtol_rel(1e-12);
    o.set_maxeval(20000);
    double f = 0;
    try {
      o.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
    }
    if (f < best_f) best_f = f, best = x;
  }
  FlowNumber out;
  out.fit = {best[0] * emax, best[1], best[2] * emax, best[3] / Nmax};
  out.rms = emax * std::sqrt(best_f / static_cast<double>(N.size()));
  // The rate's minimum: the curvature changes sign from negative (primary) to positive (tertiary).
  const auto& f = out.fit;
  double lo = 1, hi = Nmax;
  if (f.C > 0 && f.D > 0 && f.curvature(lo) < 0 && f.curvature(hi) > 0) {
    for (int it = 0; it < 200; ++it) {
      const double mid = std::sqrt(lo * hi);
      (f.curvature(mid) < 0 ? lo : hi) = mid;
    }
    out.flow_number = std::sqrt(lo * hi);
  }
  return out;
}

}  // namespace asbal::lab
