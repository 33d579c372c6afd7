// Derivative-free least squares through NLopt's BOBYQA, as the fits of this project use it: the objective
// as a callable, the stopping tolerances given, a stop limited by round-off keeping the best point.
#pragma once

#include <functional>
#include <vector>

#include <nlopt.hpp>

namespace asbal::rheology {

struct BobyqaOptions {
  double step = 0.3;                   // initial step of every parameter
  double xtol_rel = 0, xtol_abs = 0, ftol_rel = 0;
  int maxeval = 10000;
};

// Minimises f from x (updated in place); returns the objective at the point reached.
inline double minimize_bobyqa(std::vector<double>& x, const std::function<double(const double*)>& f,
                              const BobyqaOptions& o) {
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(x.size()));
  opt.set_min_objective(
      [](unsigned, const double* p, double*, void* d) { return (*static_cast<const std::function<double(const double*)>*>(d))(p); },
      const_cast<std::function<double(const double*)>*>(&f));
  if (o.xtol_rel > 0) opt.set_xtol_rel(o.xtol_rel);
  if (o.xtol_abs > 0) opt.set_xtol_abs(o.xtol_abs);
  if (o.ftol_rel > 0) opt.set_ftol_rel(o.ftol_rel);
  opt.set_maxeval(o.maxeval);
  opt.set_initial_step(std::vector<double>(x.size(), o.step));
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
  }
  return value;
}

}  // namespace asbal::rheology
