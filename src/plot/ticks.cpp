#include <algorithm>
#include <cmath>

#include "plot/figure.hpp"

namespace asbal::plot {

namespace {
double nice_step(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}
}  // namespace

std::vector<double> linear_ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  const double step = nice_step(hi - lo, target);
  const double eps = 1e-9 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; ++k) {
    const double v = k * step;
    out.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return out;
}

std::vector<double> log_ticks(double lo, double hi, int max_labels) {
  std::vector<double> out;
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return out;
  const auto k0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
  const auto k1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  const int every = std::max(1, (k1 - k0 + max_labels) / std::max(max_labels, 1));
  for (int k = k0; k <= k1; ++k)
    if ((k - k0) % every == 0) out.push_back(std::pow(10.0, k));
  return out;
}

std::pair<double, double> nice_range(double lo, double hi, Scale scale, int target) {
  if (scale == Scale::Log) {
    if (!(lo > 0) || !std::isfinite(lo) || !std::isfinite(hi)) return {1, 10};
    if (!(hi > lo)) hi = lo;
    double a = std::pow(10.0, std::floor(std::log10(lo) + 1e-9)), b = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    if (!(b > a)) b = a * 10;
    return {a, b};
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0, 1};
  if (!(hi > lo)) {
    const double pad = lo == 0 ? 1 : 0.1 * std::abs(lo);
    lo -= pad, hi += pad;
  }
  const double step = nice_step(hi - lo, target);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

}  // namespace asbal::plot
