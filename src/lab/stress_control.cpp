#include "lab/stress_control.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::lab {

namespace {
double normal(const dem::Measurement& m, int i) { return i == 0 ? m.s11 : i == 1 ? m.s22 : m.s33; }
}  // namespace

NormalStressControl::NormalStressControl(int i, const StressControlOptions& o, double M, const dem::Measurement& m)
    : i_(i), o_(o), M_(M), s_prev_(normal(m, i)), T_prev_(s_prev_), T_prev2_(s_prev_) {
  if (!(o.kappa > 0 && o.kappa <= 1)) throw std::invalid_argument(fmt::format("--kappa {}: expected (0, 1]", o.kappa));
  if (!(o.beta >= 0 && o.beta <= 1)) throw std::invalid_argument(fmt::format("--beta {}: expected [0, 1]", o.beta));
  if (!(std::isfinite(M) && M > 0))
    throw std::runtime_error(fmt::format("stress control: the specimen's stiffness dσ{0}{0}/dε{0}{0} is {1:g} Pa (no "
                                         "contacts carrying load?)", i + 1, M));
}

double NormalStressControl::rate(const dem::Measurement& m, double T, double dt, double max_rate) {
  // s = s_{k−2}; the last increment v_prev = M Δε_{k−1} is not yet seen.
  const double s = normal(m, i_);
  if (started_) drift_ += o_.beta * ((s - s_prev_ - v_prev2_) - drift_);
  const double predicted = s + v_prev_ + drift_;
  const double limit = max_rate * M_ * dt;
  const double v = std::clamp((T - T_prev_) - drift_ + o_.kappa * (T_prev_ - predicted), -limit, limit);
  started_ = true;
  s_prev_ = s;
  v_prev2_ = v_prev_, v_prev_ = v;
  T_prev2_ = T_prev_, T_prev_ = T;
  return v / (M_ * dt);
}

StressPath::StressPath(dem::Engine& e, const StressPathOptions& o)
    : o_(o), m_((e.set_grid(0, 0, 0, 0, 0, 0), e.measure())) {
  for (int i = o.lateral_control ? 0 : 2; i < 3; ++i) c_[i].emplace(i, o.control, normal_stiffness(e, i), m_);
}

const dem::Measurement& StressPath::step(dem::Engine& e, double axial) {
  const double dt = e.time_step();
  const double limit = 0.5 * dem::kMaxStrainPerCycle / dt;
  double r[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i)
    if (c_[i]) r[i] = c_[i]->rate(m_, -(o_.confinement_Pa + (i == 2 ? axial : 0)), dt, limit);
  e.set_grid(r[0], r[1], r[2], 0, 0, 0);
  e.cycle(1);
  m_ = e.measure();
  return m_;
}

double StressPath::lateral_error() const {
  if (!c_[0]) return 0;
  return std::max(std::abs(m_.s11 + o_.confinement_Pa), std::abs(m_.s22 + o_.confinement_Pa));
}

double normal_stiffness(dem::Engine& e, int component, double strain) {
  const dem::EngineState saved = e.capture();
  const double dt = e.time_step();
  auto after = [&](double de) {
    e.restore(saved);
    double r[3] = {0, 0, 0};
    r[component] = de / dt;
    e.set_grid(r[0], r[1], r[2], 0, 0, 0);
    e.cycle(1);
    e.set_grid(0, 0, 0, 0, 0, 0);
    e.cycle(1);
    return normal(e.measure(), component);
  };
  const double a = after(strain), b = after(0);
  e.restore(saved);
  return (a - b) / strain;
}

}  // namespace asbal::lab
