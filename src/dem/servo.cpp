// Servo control of the cell's strain rates (model.md §8).
#include <cmath>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::servo(const ServoTargets& t) {
  if (!t.any()) return;
  const Settings& st = s.set;
  const Eigen::Matrix3d& sg = s.stress;
  auto clip = [&](double e) { return st.edmax > 0 ? std::clamp(e, -st.edmax, st.edmax) : e; };
  // mode 0: ė ← ė + g·error; mode 1: ė = base + g·error (base: the GRID rates' deviatoric part for S0, else 0)
  auto control = [&](int k, double error, double base) {
    const double u = st.gain * error;
    s.rate[k] = clip(st.servo_mode == 1 ? base + u : s.rate[k] + u);
  };
  const double grid_mean = (s.grid_rate[0] + s.grid_rate[1] + s.grid_rate[2]) / 3.0;
  if (t.s0) {
    const double e = *t.s0 - sg.trace() / 3.0;
    for (int k = 0; k < 3; ++k) control(k, e, s.grid_rate[k] - grid_mean);
  }
  if (t.s1ms2) {
    const double e = *t.s1ms2 - 0.5 * (sg(0, 0) + sg(1, 1));
    control(0, e, 0);
    control(1, e, 0);
  }
  if (t.s11) control(0, *t.s11 - sg(0, 0), 0);
  if (t.s22) control(1, *t.s22 - sg(1, 1), 0);
  if (t.s33) control(2, *t.s33 - sg(2, 2), 0);
}

}  // namespace asbal::dem
