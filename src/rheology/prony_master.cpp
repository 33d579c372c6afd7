#include "rheology/prony_master.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/core.h>

#include "rheology/minimize.hpp"

namespace asbal::rheology {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDeg = 180.0 / std::numbers::pi;
}  // namespace

std::vector<IsothermMisfit> isotherm_misfits(const SweepData& data, const ComplexModulusAt& model) {
  std::vector<IsothermMisfit> out;
  for (const auto& iso : data.isotherms) {
    IsothermMisfit m{iso.temperature_C, static_cast<int>(iso.points.size()), 0, 0};
    for (const auto& p : iso.points) {
      const auto e = model(kTwoPi * p.frequency_Hz, iso.temperature_C);
      const double rel = std::abs(e) / (3.0 * p.G_star_Pa) - 1.0;
      const double dphase = std::atan2(e.imag(), e.real()) * kDeg - p.phase_deg;
      m.rms_rel_E += rel * rel, m.rms_phase_deg += dphase * dphase;
    }
    if (m.points) m.rms_rel_E = std::sqrt(m.rms_rel_E / m.points), m.rms_phase_deg = std::sqrt(m.rms_phase_deg / m.points);
    out.push_back(m);
  }
  return out;
}

std::vector<double> nnls(const std::vector<std::vector<double>>& rows, const std::vector<double>& rhs) {
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index n = m ? static_cast<Eigen::Index>(rows[0].size()) : 0;
  Eigen::MatrixXd A(m, n);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < n; ++j) A(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), m);
  // Columns scaled to unit norm: the same problem for x ≥ 0, better conditioned.
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < n; ++j) scale(j) = scale(j) > 0 ? scale(j) : 1.0;
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();

  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  const double tol = 1e-12 * std::max(1.0, b.norm());
  auto solve_passive = [&] {
    std::vector<Eigen::Index> idx;
    for (Eigen::Index j = 0; j < n; ++j)
      if (passive[static_cast<std::size_t>(j)]) idx.push_back(j);
    Eigen::MatrixXd Ap(m, static_cast<Eigen::Index>(idx.size()));
    for (std::size_t k = 0; k < idx.size(); ++k) Ap.col(static_cast<Eigen::Index>(k)) = As.col(idx[k]);
    const Eigen::VectorXd zp = Ap.colPivHouseholderQr().solve(b);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < idx.size(); ++k) z(idx[k]) = zp(static_cast<Eigen::Index>(k));
    return z;
  };
  for (int outer = 0; outer < 3 * static_cast<int>(n) + 10; ++outer) {
    const Eigen::VectorXd w = As.transpose() * (b - As * x);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w(j) > tol && (best < 0 || w(j) > w(best))) best = j;
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner <= n; ++inner) {
      const Eigen::VectorXd z = solve_passive();
      double alpha = 1.0;
      bool feasible = true;
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && z(j) <= 0) {
          feasible = false;
          alpha = std::min(alpha, x(j) / (x(j) - z(j)));
        }
      if (feasible) {
        x = z;
        break;
      }
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && x(j) <= 0) passive[static_cast<std::size_t>(j)] = false, x(j) = 0;
    }
  }
  std::vector<double> out(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) out[static_cast<std::size_t>(j)] = std::max(0.0, x(j)) / scale(j);
  return out;
}

namespace {
std::vector<double> log_spaced_times(const PronyMasterOptions& opt) {
  if (!(opt.f_min_Hz > 0 && opt.f_max_Hz > opt.f_min_Hz && std::isfinite(opt.f_max_Hz)))
    throw std::invalid_argument(fmt::format("Prony master fit: the frequency span must satisfy 0 < f_min < f_max, got {} to {} Hz",
                                            opt.f_min_Hz, opt.f_max_Hz));
  if (!(opt.terms_per_decade > 0 && std::isfinite(opt.terms_per_decade)))
    throw std::invalid_argument(fmt::format("Prony master fit: terms per decade must be positive, got {}", opt.terms_per_decade));
  const double decades = std::log10(opt.f_max_Hz / opt.f_min_Hz);
  const int n = static_cast<int>(std::floor(decades * opt.terms_per_decade + 1e-9)) + 1;
  if (n > kMaxPronyTerms)
    throw std::invalid_argument(fmt::format("Prony master fit: {} terms over {:g} decades exceed the limit of {}", n, decades,
                                            kMaxPronyTerms));
  std::vector<double> tau(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    tau[static_cast<std::size_t>(k)] = 1.0 / (kTwoPi * opt.f_min_Hz * std::pow(10.0, k / opt.terms_per_decade));
  return tau;
}

// NNLS over fixed times against the isotherms shifted by log_shifts (one per isotherm); returns the
// series and the sum of squared relative misfits.
std::pair<PronySeries, double> fit_fixed_times(const SweepData& data, const std::vector<double>& log_shifts,
                                               const std::vector<double>& tau, const PronyMasterOptions& opt) {
  std::vector<ModulusPoint> targets = opt.tail;
  for (std::size_t i = 0; i < data.isotherms.size(); ++i) {
    const double a = std::pow(10.0, log_shifts[i]);
    for (auto p : data.isotherms[i].extensional()) {
      p.omega_rad_s *= a;
      targets.push_back(p);
    }
  }
  std::vector<std::vector<double>> rows;
  std::vector<double> rhs;
  for (const auto& p : targets) {
    // The misfit (E*model − E*data)/|E*data| split along E*data (≈ the relative error of |E*|) and
    // across it (≈ the phase error in radians, weighted by phase_weight).
    const std::complex<double> u = std::conj(std::complex<double>(p.storage_Pa, p.loss_Pa)) / std::norm(std::complex<double>(p.storage_Pa, p.loss_Pa));
    std::vector<double> along(tau.size()), across(tau.size());
    for (std::size_t k = 0; k < tau.size(); ++k) {
      const std::complex<double> iwt{0.0, p.omega_rad_s * tau[k]};
      const std::complex<double> m = u * iwt / (1.0 + iwt);
      along[k] = m.real(), across[k] = opt.phase_weight * m.imag();
    }
    rows.push_back(std::move(along)), rhs.push_back(1.0);
    rows.push_back(std::move(across)), rhs.push_back(0.0);
  }
  const auto g = nnls(rows, rhs);
  double sse = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    double r = -rhs[i];
    for (std::size_t k = 0; k < tau.size(); ++k) r += rows[i][k] * g[k];
    sse += r * r;
  }
  PronySeries s;
  for (std::size_t k = 0; k < tau.size(); ++k)
    if (g[k] > 0) s.terms.push_back({g[k], tau[k]});
  std::sort(s.terms.begin(), s.terms.end(), [](const PronyTerm& a, const PronyTerm& b) { return a.time_s > b.time_s; });
  if (s.terms.empty()) throw std::runtime_error(fmt::format("{}: the Prony master fit found no positive term", data.source));
  return {s, sse};
}

std::vector<double> law_shifts(const SweepData& data, const ShiftLaw& law, double Tref_C) {
  std::vector<double> out;
  for (const auto& iso : data.isotherms) out.push_back(law.log_shift(iso.temperature_C, Tref_C));
  return out;
}
}  // namespace

PronySeries fit_prony_master(const SweepData& data, const ShiftLaw& law, double Tref_C, const PronyMasterOptions& opt) {
  return fit_fixed_times(data, law_shifts(data, law, Tref_C), log_spaced_times(opt), opt).first;
}

PronyMasterFit fit_prony_master_free_shifts(const SweepData& data, const ShiftLaw& start, double Tref_C,
                                            const PronyMasterOptions& opt) {
  std::size_t ref = data.isotherms.size();
  for (std::size_t i = 0; i < data.isotherms.size(); ++i)
    if (std::abs(data.isotherms[i].temperature_C - Tref_C) < 1e-9) ref = i;
  if (ref == data.isotherms.size())
    throw std::invalid_argument(
        fmt::format("{}: free shifts need an isotherm at the reference temperature {:g} °C", data.source, Tref_C));
  const auto tau = log_spaced_times(opt);
  std::vector<double> shifts = law_shifts(data, start, Tref_C);
  auto expand = [&](const double* x) {
    std::vector<double> s(shifts.size(), 0.0);
    for (std::size_t i = 0, k = 0; i < s.size(); ++i) s[i] = i == ref ? 0.0 : x[k++];
    return s;
  };
  std::vector<double> x;
  for (std::size_t i = 0; i < shifts.size(); ++i)
    if (i != ref) x.push_back(shifts[i]);
  if (!x.empty())
    minimize_bobyqa(x, [&](const double* xx) { return fit_fixed_times(data, expand(xx), tau, opt).second; },
                    {0.2, 0, 1e-6, 0, 4000});
  shifts = expand(x.data());
  PronyMasterFit out{fit_fixed_times(data, shifts, tau, opt).first, {}};
  out.law.kind = ShiftKind::free;
  out.law.Td_C = Tref_C;
  for (std::size_t i = 0; i < shifts.size(); ++i) out.law.table.push_back({data.isotherms[i].temperature_C, shifts[i]});
  std::sort(out.law.table.begin(), out.law.table.end(), [](const FreeShift& a, const FreeShift& b) { return a.T_C < b.T_C; });
  return out;
}

std::vector<ModulusPoint> master_curve_tail(const SweepData& data, const ShiftLaw& law, double Tref_C,
                                            const PronyMasterOptions& opt) {
  const auto mc = fit_master_curve(data, law, Tref_C, MasterCurveKind::cam, true);
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (std::size_t i = 0; i < data.isotherms.size(); ++i)
    for (const auto& p : data.isotherms[i].points) {
      const double f = p.frequency_Hz * std::pow(10.0, mc.log_shifts[i]);
      lo = std::min(lo, f), hi = std::max(hi, f);
    }
  std::vector<ModulusPoint> out;
  for (double lf = std::log10(opt.f_min_Hz); lf <= std::log10(opt.f_max_Hz) + 1e-9; lf += 0.5) {
    const double f = std::pow(10.0, lf);
    if (f >= lo / 3 && f <= hi * 3) continue;
    const double w = kTwoPi * f, G = mc.curve.G_star(w), d = mc.curve.phase_deg(w) / kDeg;
    out.push_back({w, 3 * G * std::cos(d), 3 * G * std::sin(d)});
  }
  return out;
}

PronySeries shifted(const PronySeries& s, const ShiftLaw& law, double Tref_C, double T_C) {
  const double a = std::pow(10.0, law.log_shift(T_C, Tref_C));
  PronySeries out = s;
  for (auto& t : out.terms) t.time_s *= a;
  return out;
}

}  // namespace asbal::rheology
