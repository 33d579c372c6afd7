#include "lab/dynamic_modulus.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/core.h>

namespace asbal::lab {

Sinusoid fit_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  if (n < 4) throw std::invalid_argument("fit_sinusoid: needs four samples or more");
  const double t0 = t.front();
  Eigen::MatrixXd A(n, 4);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    A(i, 0) = 1, A(i, 1) = ti - t0, A(i, 2) = std::sin(omega * ti), A(i, 3) = std::cos(omega * ti);
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
  return {x(2), x(3), x(0), x(1)};
}

QuasiStaticStep quasi_static_step(const dem::Engine& e, double frequency_Hz, int steps_per_period, double step_fraction) {
  if (!(frequency_Hz > 0 && std::isfinite(frequency_Hz)))
    throw std::invalid_argument(fmt::format("--frequency {:g} Hz: expected a positive frequency", frequency_Hz));
  if (!(step_fraction > 0 && step_fraction <= 0.3))
    throw std::invalid_argument(fmt::format("--step-fraction {:g}: expected (0, 0.3] of the critical step", step_fraction));
  const double dt = 1 / (frequency_Hz * steps_per_period);
  const double dt_e = e.time_step() * step_fraction / e.settings().fraction;  // at step_fraction, the densities as they are
  if (!(dt_e > 0 && std::isfinite(dt_e)))
    throw std::invalid_argument("the specimen has no time step (no stiffness): cannot choose the density");
  return {dt, (dt / dt_e) * (dt / dt_e)};
}

double apply_quasi_static_rule(dem::Engine& e, double frequency_Hz, int steps, double step_fraction, double density_factor) {
  if (!(density_factor > 0 && density_factor <= 1e6))
    throw std::invalid_argument(fmt::format("--density-factor {}: expected a value in (0, 1e6]", density_factor));
  const QuasiStaticStep q = quasi_static_step(e, frequency_Hz, steps, step_fraction);
  const double factor = q.density_factor * density_factor;
  for (int t = 1; t <= dem::kTypes; ++t)
    if (const double d = e.size_type(t).density; d > 0) e.set_density(t, d * factor);
  e.set_fraction(e.settings().fraction * q.dt / e.time_step());
  return factor;
}

namespace {
// Densities, FRACTION and damping as they were, put back when the test ends (or throws).
struct Restore {
  dem::Engine& e;
  dem::Settings s;
  explicit Restore(dem::Engine& eng) : e(eng), s(eng.settings()) {}
  ~Restore() {
    for (int t = 1; t <= dem::kTypes; ++t)
      if (s.sizes[static_cast<std::size_t>(t - 1)].radius > 0) e.set_density(t, s.sizes[static_cast<std::size_t>(t - 1)].density);
    e.set_fraction(s.fraction);
    e.set_damping(s.damp_frac, s.damp_freq, s.damp_mass, s.damp_stiff);
    e.set_grid(0, 0, 0, 0, 0, 0);
  }
};
}  // namespace

DynamicModulusResult dynamic_modulus(dem::Engine& e, const DynamicModulusOptions& o) {
  if (!(o.frequency_Hz > 0 && std::isfinite(o.frequency_Hz)))
    throw std::invalid_argument(fmt::format("--frequency {:g} Hz: expected a positive frequency", o.frequency_Hz));
  if (!(o.strain_amplitude > 0 && o.strain_amplitude < 0.01))
    throw std::invalid_argument(fmt::format("--amplitude {:g}: expected a strain amplitude in (0, 0.01)", o.strain_amplitude));
  if (o.cycles < 1 || o.cycles > 10000 || o.fit_cycles < 1 || o.fit_cycles > o.cycles)
    throw std::invalid_argument(fmt::format("--cycles {} (--fit-cycles {}): expected 1 <= fitted <= cycles <= 10000",
                                            o.cycles, o.fit_cycles));
  if (o.steps_per_period < 20 || o.steps_per_period > 100000)
    throw std::invalid_argument(fmt::format("--steps-per-period {}: expected 20 to 100000", o.steps_per_period));

  const double omega = 2 * std::numbers::pi * o.frequency_Hz;
  const Restore restore(e);
  DynamicModulusResult r;
  r.density_factor = apply_quasi_static_rule(e, o.frequency_Hz, o.steps_per_period, o.step_fraction, o.density_factor);
  if (o.damping >= 0) e.set_damping(o.damping, o.frequency_Hz, true, false);
  r.dt = e.time_step();
  e.zero_strains();
  const long steps_per_period = o.steps_per_period;
  LateralServo servo({-o.confinement_Pa, o.servo_kp, o.servo_ki},
                     o.lateral_servo ? lateral_stiffness(e, 0.1 * o.strain_amplitude) : 1.0);
  r.lateral_stiffness_Pa = o.lateral_servo ? servo.stiffness() : 0;
  const long n = steps_per_period * o.cycles;
  r.steps = n;
  r.trace.reserve(static_cast<std::size_t>(n));
  double lateral_sq = 0;
  long lateral_n = 0;
  auto before = e.measure();
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * r.dt;
    const double eps_next = o.strain_amplitude * std::sin(omega * (t + r.dt));
    const auto lat = o.lateral_servo ? servo.rates(before, r.dt) : std::pair<double, double>{0, 0};
    e.set_grid(lat.first, lat.second, (eps_next - before.e33) / r.dt, 0, 0, 0);
    e.cycle(1);
    const auto m = e.measure();
    r.trace.push_back({t, before.e33, m.s33, m.s11, m.s22});
    if (k >= n - steps_per_period * o.fit_cycles) {
      lateral_sq += (m.s11 + o.confinement_Pa) * (m.s11 + o.confinement_Pa) + (m.s22 + o.confinement_Pa) * (m.s22 + o.confinement_Pa);
      lateral_n += 2;
    }
    before = m;
  }
  std::vector<double> ts, es, ss;
  for (std::size_t i = r.trace.size() - static_cast<std::size_t>(steps_per_period * o.fit_cycles); i < r.trace.size(); ++i)
    ts.push_back(r.trace[i].t), es.push_back(r.trace[i].e33), ss.push_back(r.trace[i].s33);
  const auto fe = fit_sinusoid(ts, es, omega), fs = fit_sinusoid(ts, ss, omega);
  const std::complex<double> eh(fe.sin_c, fe.cos_c), sh(fs.sin_c, fs.cos_c);
  const auto E = sh / eh;
  r.E_star_Pa = std::abs(E);
  r.phase_deg = std::arg(E) * 180 / std::numbers::pi;
  r.strain_amplitude = std::abs(eh);
  r.stress_amplitude_Pa = std::abs(sh);
  r.lateral_rms_Pa = lateral_n ? std::sqrt(lateral_sq / static_cast<double>(lateral_n)) : 0;
  return r;
}

}  // namespace asbal::lab
