#include "validation/report_util.hpp"

#include <cmath>

#include <fmt/core.h>

namespace asbal::validation::report {

Curve mean_of(const Validation& v, const std::function<bool(const RunSpec&)>& pred) {
  std::vector<const Curve*> c;
  for (const Run* r : v.select(pred)) c.push_back(&r->test);
  return mean_curve(c);
}

bool is_example1(const RunSpec& s, bool exact) { return s.group == Group::Example1 && s.exact == exact; }

bool is_constant_p_150(const RunSpec& s, double lmin, bool extension) {
  return (s.group == Group::Example1 || s.group == Group::Thickness || s.group == Group::Extension) && !s.exact &&
         std::abs(s.lmin_mm - lmin) < 1e-9 && s.extension == extension;
}

bool is_lee_dass(const RunSpec& s, bool binder) { return s.group == Group::LeeDass && s.with_binder == binder; }

bool is_temperature(const RunSpec& s, double T, bool unconfined, bool exact) {
  return s.group == Group::Temperature && s.T_C == T && s.unconfined == unconfined && s.exact == exact;
}

std::string fmt_num(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  return fmt::format("{:.{}f}", v, digits);
}

std::string fmt_stat(const Stat& s, int digits) {
  if (s.n == 0) return "–";
  if (s.n == 1) return fmt_num(s.mean, digits);
  return fmt::format("{} ({}–{})", fmt_num(s.mean, digits), fmt_num(s.min, digits), fmt_num(s.max, digits));
}

std::string fmt_rel(double asbal, double published) {
  if (!std::isfinite(asbal) || !std::isfinite(published) || published == 0) return "–";
  return fmt::format("{:+.0f} %", 100 * (asbal - published) / published);
}

}  // namespace asbal::validation::report
