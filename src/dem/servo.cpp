// Servo control of the cell's strain rates (docs/model.md §8).
#include <algorithm>
#include <cmath>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::servo(const ServoTargets& t) {
  if (!t.any()) {
    servo_clip = {};
    return;
  }
  const Settings& st = s.set;
  const Eigen::Matrix3d& sg = s.stress;
  const char* clipped = nullptr;
  double clipped_error = 0;
  // mode 0: ė ← ė + g·error; mode 1: ė = g·error; then |ė| ≤ edmax
  auto servo_rate = [&](const char* name, double rate, double error) {
    const double e = st.servo_mode == ServoMode::Direct ? st.gain * error : rate + st.gain * error;
    if (!(st.edmax > 0) || std::abs(e) <= st.edmax) return e;
    if (!clipped) {
      clipped = name;
      clipped_error = error;
    }
    return std::clamp(e, -st.edmax, st.edmax);
  };
  if (t.s0) {  // the mean rate is controlled; the deviatoric rates stay as they are
    const double mean = (s.rate[0] + s.rate[1] + s.rate[2]) / 3.0;
    const double shift = servo_rate("S0", mean, *t.s0 - sg.trace() / 3.0) - mean;
    for (int k = 0; k < 3; ++k) s.rate[k] += shift;
  }
  if (t.s1ms2) {  // the mean lateral rate is controlled; ed11 − ed22 is kept
    const double mean = 0.5 * (s.rate[0] + s.rate[1]);
    const double shift = servo_rate("S1MS2", mean, *t.s1ms2 - 0.5 * (sg(0, 0) + sg(1, 1))) - mean;
    s.rate[0] += shift;
    s.rate[1] += shift;
  }
  if (t.s11) s.rate[0] = servo_rate("S11", s.rate[0], *t.s11 - sg(0, 0));
  if (t.s22) s.rate[1] = servo_rate("S22", s.rate[1], *t.s22 - sg(1, 1));
  if (t.s33) s.rate[2] = servo_rate("S33", s.rate[2], *t.s33 - sg(2, 2));
  if (!clipped) {
    servo_clip = {};
    return;
  }
  servo_clip = {servo_clip.cycles + 1, clipped, clipped_error};
}

}  // namespace asbal::dem
