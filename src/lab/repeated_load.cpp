#include "lab/repeated_load.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

#include "lab/dynamic_modulus.hpp"

namespace asbal::lab {

namespace {
void check_stress(double v, const char* option) {
  if (!(std::isfinite(v) && v >= 0 && v < 1e12))
    throw std::invalid_argument(fmt::format("{} {}: expected a finite stress >= 0 (Pa)", option, v));
}
}  // namespace

double haversine(double t, double load_s, double deviator) {
  if (t < 0 || t >= load_s) return 0;
  const double s = std::sin(std::numbers::pi * t / load_s);
  return deviator * s * s;
}

PulseSteps apply_schedule(dem::Engine& e, const PulseSchedule& s) {
  if (!(s.load_s > 0 && s.load_s <= 100))
    throw std::invalid_argument(fmt::format("--load {} s: expected a pulse duration in (0, 100] s", s.load_s));
  if (!(s.rest_s >= 0 && s.rest_s <= 100))
    throw std::invalid_argument(fmt::format("--rest {} s: expected a rest in [0, 100] s", s.rest_s));
  if (s.steps_per_load < 10 || s.steps_per_load > 100000)
    throw std::invalid_argument(fmt::format("--steps-per-pulse {}: expected 10 to 100000", s.steps_per_load));
  // The quasi-static rule of the dynamic-modulus test (lab/dynamic_modulus.hpp) at the pulse's frequency
  // 1/t_load: Δt = t_load/N exactly, the densities at the lightest the step allows, × density_factor.
  PulseSteps p;
  p.density_factor = apply_quasi_static_rule(e, 1 / s.load_s, s.steps_per_load, s.step_fraction, s.density_factor);
  const long load = s.steps_per_load;
  p.dt = e.time_step();
  p.load = load;
  p.rest = std::lround(s.rest_s / p.dt);
  if (static_cast<double>(load + p.rest) > 1e8)
    throw std::invalid_argument(fmt::format("--load {} s, --rest {} s at a time step of {:.3g} s: {} steps a cycle, "
                                            "more than 1e8", s.load_s, s.rest_s, p.dt, load + p.rest));
  return p;
}

double lowest_frequency(const dem::Engine& e, double stiffness) {
  const auto& p = e.particles();
  double mass = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.size()); ++i)  // the size types' densities: set but not yet cycled
    mass += e.size_type(p.size_type[i]).density * 4.0 / 3 * std::numbers::pi * std::pow(p.radius[i], 3);
  const auto L = e.cell();
  const double rho = mass / (L.x() * L.y() * L.z());
  return std::sqrt(std::max(stiffness, 0.0) / rho) / (2 * L.maxCoeff());
}

std::vector<double> permanent_strain_rate(const std::vector<PulseCycle>& c) {
  const std::size_t n = c.size();
  std::vector<double> r(n, 0.0);
  if (n < 2) return r;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    r[i] = (c[b].permanent_strain - c[a].permanent_strain) / static_cast<double>(c[b].cycle - c[a].cycle);
  }
  return r;
}

RepeatedLoadResult repeated_load(dem::Engine& e, const RepeatedLoadOptions& o, const PulseProgress& progress) {
  check_stress(o.deviator_Pa, "--deviator");
  check_stress(o.confinement_Pa, "--confinement");
  check_stress(o.contact_Pa, "--contact-stress");
  if (!(o.deviator_Pa > 0)) throw std::invalid_argument("--deviator 0: expected a positive stress (Pa)");
  if (o.max_cycles < 1 || o.max_cycles > kMaxPulseCycles)
    throw std::invalid_argument(fmt::format("--cycles {}: expected 1 to {}", o.max_cycles, kMaxPulseCycles));
  if (!(o.max_strain > 0 && o.max_strain <= 0.5))
    throw std::invalid_argument(fmt::format("--max-strain {}: expected a strain in (0, 0.5]", o.max_strain));
  if (o.seating_steps < 0 || o.seating_steps > 10000000)
    throw std::invalid_argument(fmt::format("--seating-steps {}: expected 0 to 1e7", o.seating_steps));

  const PulseSteps ps = apply_schedule(e, o.schedule);
  RepeatedLoadResult r;
  r.dt = ps.dt;
  r.density_factor = ps.density_factor;
  r.steps_per_cycle = ps.load + ps.rest;
  StressPath path(e, {o.schedule.control, o.confinement_Pa, o.lateral_control});
  r.stiffness_Pa = path.axial_stiffness();
  r.lowest_frequency_Hz = lowest_frequency(e, r.stiffness_Pa);
  for (int k = 0; k < o.seating_steps; ++k) path.step(e, o.contact_Pa);
  e.zero_strains();
  const double sc = o.confinement_Pa, load_s = static_cast<double>(ps.load) * ps.dt;
  double t = 0;
  for (int n = 1; n <= o.max_cycles; ++n) {
    PulseCycle c{n, 0, 0, 0, 0, 0, 0, 0, 0};
    for (long k = 0; k < ps.load + ps.rest; ++k) {
      const double tc = static_cast<double>(k + 1) * ps.dt;  // the end of this step, within the cycle
      const auto& m = path.step(e, o.contact_Pa + haversine(tc, load_s, o.deviator_Pa));
      c.peak_strain = std::max(c.peak_strain, -m.e33);
      c.peak_stress_Pa = std::max(c.peak_stress_Pa, -m.s33 - sc);
      c.stress_error_Pa = std::max(c.stress_error_Pa, path.axial_error());
      c.lateral_error_Pa = std::max(c.lateral_error_Pa, path.lateral_error());
    }
    t += static_cast<double>(ps.load + ps.rest) * ps.dt;
    const auto& m = path.last();
    c.time_s = t;
    c.permanent_strain = -m.e33;
    c.resilient_strain = c.peak_strain - c.permanent_strain;
    c.coordination = m.coord;
    r.cycles.push_back(c);
    if (c.permanent_strain >= o.max_strain) r.stop_reason = "strain";
    else if (n == o.max_cycles) r.stop_reason = "cycles";
    if (progress) progress(r);
    if (!r.stop_reason.empty()) break;
  }
  e.set_grid(0, 0, 0, 0, 0, 0);
  if (r.cycles.size() >= 6 && r.cycles.back().permanent_strain > 0) {
    std::vector<double> N, ep;
    for (const auto& c : r.cycles) N.push_back(c.cycle), ep.push_back(c.permanent_strain);
    r.flow = flow_number(N, ep);
  }
  return r;
}

}  // namespace asbal::lab
