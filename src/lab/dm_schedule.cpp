#include "lab/dm_schedule.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::lab {

int t342_cycles(double f) {
  for (std::size_t i = 0; i < kT342Hz.size(); ++i)
    if (std::abs(f - kT342Hz[i]) < 1e-12) return kT342Cycles[i];
  return 10;
}

ScheduleResult run_schedule(const dem::Engine& specimen, const deck::TemperatureBinder* binder, const ScheduleOptions& o,
                            const ScheduleProgress& progress) {
  if (o.frequencies_Hz.empty()) throw std::invalid_argument("--frequency: expected at least one frequency");
  for (double f : o.frequencies_Hz)
    if (!(f > 0 && std::isfinite(f)) || f > 1e4)
      throw std::invalid_argument(fmt::format("--frequency {:g} Hz: expected a frequency in (0, 10000] Hz", f));
  if (binder && o.temperatures_C.empty()) throw std::invalid_argument("--temperature: expected at least one temperature");
  if (!(o.inertia_tolerance > 0) || o.max_doublings < 0 || o.max_doublings > 4)
    throw std::invalid_argument(fmt::format("inertia tolerance {:g}, doublings {}: expected > 0 and 0 to 4",
                                            o.inertia_tolerance, o.max_doublings));
  if (o.inertia_check_cycles < 0 || o.inertia_check_cycles > 1000)
    throw std::invalid_argument(fmt::format("--inertia-check-cycles {}: expected 0 to 1000", o.inertia_check_cycles));
  const auto t0 = std::chrono::steady_clock::now();
  ScheduleResult res;
  const std::vector<double> temps = binder ? o.temperatures_C : std::vector<double>{std::numeric_limits<double>::quiet_NaN()};
  for (double T : temps) {
    dem::Engine e = specimen;
    if (binder) (void)set_binder_at(e, *binder, T);
    const double log_a = binder ? binder->log_shift(T) : 0.0;
    int steps_per_period = o.test.steps_per_period;
    for (int doubling = 0; o.inertia_check_cycles > 0; ++doubling, steps_per_period *= 2) {
      DynamicModulusOptions c = o.test;
      c.frequency_Hz = o.frequencies_Hz.front();
      c.steps_per_period = steps_per_period;
      c.cycles = o.inertia_check_cycles;
      c.fit_cycles = std::max(1, o.inertia_check_cycles / 2);
      const dem::EngineState saved = e.capture();
      const auto r1 = dynamic_modulus(e, c);
      e.restore(saved);
      c.density_factor *= 2;
      const auto r2 = dynamic_modulus(e, c);
      e.restore(saved);
      res.steps += r1.steps + r2.steps;
      res.checks.push_back({T, c.frequency_Hz, steps_per_period, r1.E_star_Pa, r2.E_star_Pa, r1.phase_deg, r2.phase_deg});
      if (progress) progress(nullptr, &res.checks.back());
      if (std::abs(res.checks.back().change()) <= o.inertia_tolerance || doubling >= o.max_doublings) break;
    }
    for (double f : o.frequencies_Hz) {
      DynamicModulusOptions c = o.test;
      c.steps_per_period = steps_per_period;
      c.frequency_Hz = f;
      c.cycles = o.cycles ? o.cycles : t342_cycles(f);
      c.fit_cycles = std::min(c.fit_cycles, c.cycles);
      SchedulePoint p{T, f, c.cycles, log_a, dynamic_modulus(e, c)};
      res.steps += p.r.steps;
      p.r.trace.clear();
      p.r.trace.shrink_to_fit();
      res.points.push_back(std::move(p));
      if (progress) progress(&res.points.back(), nullptr);
    }
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace asbal::lab
