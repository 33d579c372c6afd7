#include "rheology/schedule.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::rheology {

Schedule dissertation_schedule() {
  const double pct = 0.01;  // %/s → 1/s
  return {{{0, 60, 0.1 * pct},
           {60, 90, 0},
           {90, 150, -0.1 * pct},
           {150, 180, 0},
           {180, 200, 0.2 * pct},
           {200, 220, -0.2 * pct},
           {220, 250, 0},
           {250, 300, -0.1 * pct}}};
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

bool parse_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc() && p == end && std::isfinite(v);
}

}  // namespace

Schedule parse_schedule(std::istream& in, const std::string& source) {
  Schedule s;
  std::string raw;
  int line_no = 0;
  double rate_scale = 0;  // 0 until the header is read
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split(line);
    const auto where = fmt::format("{}:{}", source, line_no);
    if (rate_scale == 0) {
      if (fields.size() == 3 && fields[0] == "t_start_s" && fields[1] == "t_end_s" &&
          (fields[2] == "rate_per_s" || fields[2] == "rate_percent_per_s")) {
        rate_scale = fields[2] == "rate_per_s" ? 1.0 : 0.01;
        continue;
      }
      throw std::runtime_error(fmt::format(
          "{}: expected the header 't_start_s,t_end_s,rate_per_s' or 't_start_s,t_end_s,rate_percent_per_s', got '{}'",
          where, line));
    }
    Stage st{};
    if (fields.size() != 3 || !parse_number(fields[0], st.t_start) || !parse_number(fields[1], st.t_end) ||
        !parse_number(fields[2], st.rate))
      throw std::runtime_error(
          fmt::format("{}: expected three numbers t_start_s,t_end_s,rate, got '{}'", where, line));
    st.rate *= rate_scale;
    if (!(st.t_end > st.t_start))
      throw std::runtime_error(fmt::format("{}: t_end_s ({}) must exceed t_start_s ({})", where, st.t_end, st.t_start));
    if (!s.stages.empty() && st.t_start != s.stages.back().t_end)
      throw std::runtime_error(fmt::format("{}: stage starts at t = {} s but the previous one ended at t = {} s",
                                           where, st.t_start, s.stages.back().t_end));
    s.stages.push_back(st);
  }
  if (rate_scale == 0) throw std::runtime_error(fmt::format("{}: empty schedule (no header line)", source));
  if (s.stages.empty()) throw std::runtime_error(fmt::format("{}: the schedule has no stages", source));
  return s;
}

Schedule read_schedule(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the schedule file", path));
  return parse_schedule(in, path);
}

namespace {

// Each element's state during a schedule; `closed` evaluates the stage's closed form τ after its
// start, `step` advances exactly, `begin` applies a rate jump at a stage boundary.
struct MaxwellRun {
  Maxwell m;
  double sigma;
  double stress(double /*rate*/) const { return sigma; }
  void begin(double /*old_rate*/, double /*rate*/) {}
  MaxwellRun closed(double tau, double rate) const { return {m, m.stress_at(tau, sigma, rate)}; }
  void step(double rate, double dt) {
    MaxwellState s{sigma};
    advance(m, s, rate, dt);
    sigma = s.stress;
  }
};
struct KelvinRun {
  Kelvin k;
  double strain;
  double stress(double rate) const { return k.stress_at(0, strain, rate); }
  void begin(double /*old_rate*/, double /*rate*/) {}
  KelvinRun closed(double tau, double rate) const { return {k, strain + rate * tau}; }
  void step(double rate, double dt) {
    KelvinState s{strain};
    advance(k, s, rate, dt);
    strain = s.strain;
  }
};
struct BurgersRun {
  Burgers b;
  BurgersState s;      // used by step
  double sigma_dot;    // σ̇ just after the last begin()/closed(), used by closed
  double stress(double /*rate*/) const { return s.stress; }
  bool dissertation = false;
  void begin(double old_rate, double rate) {
    if (dissertation) sigma_dot = b.E1 * rate;
    else sigma_dot += b.E1 * (rate - old_rate);  // the Maxwell spring takes the rate change
  }
  BurgersRun closed(double tau, double rate) const {
    BurgersRun r = *this;
    r.s.stress = b.stress_at(tau, s.stress, rate, sigma_dot);
    r.sigma_dot = b.stress_rate_at(tau, s.stress, rate, sigma_dot);
    return r;
  }
  void step(double rate, double dt) { advance(b, s, rate, dt); }
};

template <class Run>
std::vector<Sample> run(Run state, const Schedule& sch, double dt, Evaluation how) {
  std::vector<Sample> out;
  const double t0 = sch.t_begin();
  double strain = 0, old_rate = 0;
  out.push_back({t0, 0, 0, state.stress(0)});  // at rest before the first stage
  for (const Stage& st : sch.stages) {
    state.begin(old_rate, st.rate);
    old_rate = st.rate;
    const Run start = state;
    const double strain_start = strain;
    out.push_back({st.t_start, strain, st.rate, state.stress(st.rate)});
    double t_prev = st.t_start;
    auto k = static_cast<long long>(std::floor((st.t_start - t0) / dt)) + 1;
    for (;; ++k) {
      double t = t0 + static_cast<double>(k) * dt;
      if (t <= st.t_start + 1e-9 * dt) continue;  // the grid point is the boundary itself
      const bool last = t >= st.t_end - 1e-9 * dt;
      if (last) t = st.t_end;
      if (how != Evaluation::Stepping) {
        state = start.closed(t - st.t_start, st.rate);
      } else {
        state.step(st.rate, t - t_prev);
      }
      strain = strain_start + st.rate * (t - st.t_start);
      out.push_back({t, strain, st.rate, state.stress(st.rate)});
      t_prev = t;
      if (last) break;
    }
  }
  return out;
}

}  // namespace

std::vector<Sample> respond(const Element& element, const Schedule& schedule, double dt, Evaluation how,
                            double sigma0) {
  validate(element);
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument(fmt::format("sample interval dt must be positive, got {}", dt));
  if (schedule.stages.empty()) throw std::invalid_argument("empty strain-rate schedule");
  // The samples are kept in memory (32 bytes each): their number is bounded before any is made.
  const double span = schedule.stages.back().t_end - schedule.t_begin();
  const double samples = span / dt + 2.0 * static_cast<double>(schedule.stages.size()) + 1;
  if (!(samples <= static_cast<double>(kMaxSamples)))
    throw std::invalid_argument(fmt::format("the schedule's {:g} s at a sample interval of {:g} s make {:.3g} samples "
                                            "(expected at most {}, about {} MB): a longer --dt or a shorter schedule",
                                            span, dt, samples, kMaxSamples, kMaxSamples * sizeof(Sample) / 1000000));
  if (const auto* m = std::get_if<Maxwell>(&element)) return run(MaxwellRun{*m, sigma0}, schedule, dt, how);
  if (const auto* k = std::get_if<Kelvin>(&element)) return run(KelvinRun{*k, sigma0 / k->E}, schedule, dt, how);
  const auto& b = std::get<Burgers>(element);
  const BurgersState s{sigma0, sigma0 / b.E2};
  return run(BurgersRun{b, s, stress_rate(b, s, 0), how == Evaluation::Dissertation}, schedule, dt, how);
}

}  // namespace asbal::rheology
