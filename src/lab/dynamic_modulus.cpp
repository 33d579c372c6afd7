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

DynamicModulusResult dynamic_modulus(dem::Engine& e, const DynamicModulusOptions& o) {
  if (!(o.frequency_Hz > 0 && std::isfinite(o.frequency_Hz)))
    throw std::invalid_argument(fmt::format("frequency {} Hz: expected a positive frequency", o.frequency_Hz));
  if (!(o.strain_amplitude > 0 && o.strain_amplitude < 0.01))
    throw std::invalid_argument(fmt::format("strain amplitude {}: expected a value in (0, 0.01)", o.strain_amplitude));
  if (o.cycles < 1 || o.cycles > 10000 || o.fit_cycles < 1 || o.fit_cycles > o.cycles)
    throw std::invalid_argument(fmt::format("cycles {} (fitting the last {}): expected 1 <= fitted <= cycles <= 10000",
                                            o.cycles, o.fit_cycles));
  if (o.steps_per_period < 20 || o.steps_per_period > 100000)
    throw std::invalid_argument(fmt::format("steps per period {}: expected 20 to 100000", o.steps_per_period));

  const double omega = 2 * std::numbers::pi * o.frequency_Hz;
  const double period = 1 / o.frequency_Hz;
  // The time step: the engine's, lowered (by its FRACTION) to fit steps_per_period in a period, and then
  // exactly a period's divisor so that the fitted cycles are whole.
  const double dt0 = e.time_step();
  const long steps_per_period = std::max<long>(o.steps_per_period, static_cast<long>(std::ceil(period / dt0)));
  const double fraction = e.settings().fraction;
  e.set_fraction(fraction * (period / static_cast<double>(steps_per_period)) / dt0);
  DynamicModulusResult r;
  r.dt = e.time_step();
  e.zero_strains();
  if (o.servo_gain > 0) {
    e.set_servo_mode(dem::ServoMode::Direct);
    e.set_gain(o.servo_gain, 10 * o.strain_amplitude * omega);
  }
  dem::ServoTargets lateral;
  if (o.lateral_servo) lateral.s11 = -o.confinement_Pa, lateral.s22 = -o.confinement_Pa;
  const long n = steps_per_period * o.cycles;
  r.steps = n;
  double t = 0;
  double lateral_sq = 0;
  long lateral_n = 0;
  for (long k = 0; k < n; ++k) {
    const auto before = e.measure();
    const double dt = r.dt;
    const double eps_next = o.strain_amplitude * std::sin(omega * (t + dt));
    e.set_grid(before.ed11, before.ed22, (eps_next - before.e33) / dt, 0, 0, 0);
    e.cycle(1, lateral);
    const auto m = e.measure();
    r.trace.push_back({t, before.e33, m.s33, m.s11, m.s22});
    if (k >= n - steps_per_period * o.fit_cycles) {
      lateral_sq += (m.s11 + o.confinement_Pa) * (m.s11 + o.confinement_Pa) + (m.s22 + o.confinement_Pa) * (m.s22 + o.confinement_Pa);
      lateral_n += 2;
    }
    t += dt;
  }
  e.set_grid(0, 0, 0, 0, 0, 0);
  e.set_fraction(fraction);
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
