#include "lab/creep.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "lab/dynamic_modulus.hpp"
#include "lab/repeated_load.hpp"

namespace asbal::lab {

CreepResult creep(dem::Engine& e, const CreepOptions& o) {
  if (!(std::isfinite(o.stress_Pa) && o.stress_Pa > 0 && o.stress_Pa < 1e12))
    throw std::invalid_argument(fmt::format("--stress {}: expected a positive stress (Pa)", o.stress_Pa));
  if (!(std::isfinite(o.confinement_Pa) && o.confinement_Pa >= 0 && o.confinement_Pa < 1e12))
    throw std::invalid_argument(fmt::format("--confinement {}: expected a finite stress >= 0 (Pa)", o.confinement_Pa));
  if (!(o.duration_s > 0 && o.duration_s <= 1e5))
    throw std::invalid_argument(fmt::format("--duration {} s: expected (0, 1e5] s", o.duration_s));
  if (!(o.dt_s > 0 && o.dt_s <= o.duration_s))
    throw std::invalid_argument(fmt::format("--dt {} s: expected a time step in (0, --duration]", o.dt_s));
  if (o.samples_per_decade < 1 || o.samples_per_decade > 1000)
    throw std::invalid_argument(fmt::format("--samples-per-decade {}: expected 1 to 1000", o.samples_per_decade));
  CreepResult r;
  r.density_factor = apply_quasi_static_rule(e, 1 / o.dt_s, 1, o.step_fraction, o.density_factor);
  r.dt = e.time_step();
  r.steps = std::lround(std::ceil(o.duration_s / r.dt));
  if (r.steps > 100000000)
    throw std::invalid_argument(fmt::format("--duration {} s at a time step of {:.3g} s: {} steps, more than 1e8",
                                            o.duration_s, r.dt, r.steps));
  StressPath path(e, {o.control, o.confinement_Pa, o.lateral_control});
  r.stiffness_Pa = path.axial_stiffness();
  r.lowest_frequency_Hz = lowest_frequency(e, r.stiffness_Pa);
  e.zero_strains();
  const double sc = o.confinement_Pa;
  // Samples at t_j = dt · 10^(j / samples_per_decade), each step index taken once.
  long next = 1;
  int j = 0;
  for (long k = 1; k <= r.steps; ++k) {
    const auto& m = path.step(e, o.stress_Pa);
    if (k != next && k != r.steps) continue;
    const double t = static_cast<double>(k) * r.dt;
    r.samples.push_back({t, -m.e33, -0.5 * (m.e11 + m.e22), -m.s33 - sc, -m.e33 / o.stress_Pa});
    while (next <= k) next = std::lround(std::pow(10.0, static_cast<double>(++j) / o.samples_per_decade));
  }
  e.set_grid(0, 0, 0, 0, 0, 0);
  return r;
}

}  // namespace asbal::lab
