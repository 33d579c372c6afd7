#include "validation/temperature_inputs.hpp"

#include "rheology/prony.hpp"

namespace asbal::validation {

TemperatureInputs temperature_inputs(const rheology::SweepData& sweep, double T_C) {
  TemperatureInputs t;
  t.T_C = T_C;
  const auto pts = sweep.at(T_C).extensional();
  const rheology::PronySeries s = rheology::fit_prony_exact2(pts);
  t.rms_misfit = rheology::rms_relative_residual(s, pts);
  t.two_maxwell = rheology::to_two_parallel_maxwell(s, rheology::Convention::pace);
  t.burgers = rheology::to_burgers(t.two_maxwell);
  t.cohesion_Pa = kCohesionLaw.at(T_C);
  const double f = kExpansionLaw.factor(T_C);
  t.r1_mm = 10 * f;
  t.r2_mm = 15 * f;
  return t;
}

}  // namespace asbal::validation
