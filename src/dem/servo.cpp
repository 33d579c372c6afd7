// Servo control of the cell's strain rates (docs/model.md §8).
#include <cmath>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::servo(const ServoTargets& t) {
  if (!t.any()) return;
  const Settings& st = s.set;
  const Eigen::Matrix3d& sg = s.stress;
  auto clip = [&](double e) { return st.edmax > 0 ? std::clamp(e, -st.edmax, st.edmax) : e; };
  // mode 0: ė ← ė + g·error; mode 1: ė = g·error; then |ė| ≤ edmax
  auto servo_rate = [&](double rate, double error) {
    return clip(st.servo_mode == ServoMode::Direct ? st.gain * error : rate + st.gain * error);
  };
  if (t.s0) {  // the mean rate is controlled; the deviatoric rates stay as they are
    const double mean = (s.rate[0] + s.rate[1] + s.rate[2]) / 3.0;
    const double shift = servo_rate(mean, *t.s0 - sg.trace() / 3.0) - mean;
    for (int k = 0; k < 3; ++k) s.rate[k] += shift;
  }
  if (t.s1ms2) {  // the mean lateral rate is controlled; ed11 − ed22 is kept
    const double mean = 0.5 * (s.rate[0] + s.rate[1]);
    const double shift = servo_rate(mean, *t.s1ms2 - 0.5 * (sg(0, 0) + sg(1, 1))) - mean;
    s.rate[0] += shift;
    s.rate[1] += shift;
  }
  if (t.s11) s.rate[0] = servo_rate(s.rate[0], *t.s11 - sg(0, 0));
  if (t.s22) s.rate[1] = servo_rate(s.rate[1], *t.s22 - sg(1, 1));
  if (t.s33) s.rate[2] = servo_rate(s.rate[2], *t.s33 - sg(2, 2));
}

}  // namespace asbal::dem
