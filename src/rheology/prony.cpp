#include "rheology/prony.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/core.h>
#include <nlopt.hpp>

namespace asbal::rheology {

std::string_view to_string(Convention c) { return c == Convention::pace ? "pace" : "strength"; }

Convention parse_convention(std::string_view s) {
  if (s == "strength") return Convention::strength;
  if (s == "pace") return Convention::pace;
  throw std::invalid_argument(fmt::format("unknown convention '{}' (expected strength or pace)", s));
}

double convention_factor(Convention c) { return c == Convention::pace ? 2.0 : 1.0; }

std::complex<double> PronySeries::complex_modulus(double omega) const {
  std::complex<double> e{0.0, 0.0};
  for (const auto& t : terms) {
    const std::complex<double> iwt{0.0, omega * t.time_s};
    e += t.strength_Pa * iwt / (1.0 + iwt);
  }
  return e;
}

std::vector<PronyResidual> residuals(const PronySeries& s, const std::vector<ModulusPoint>& pts) {
  std::vector<PronyResidual> out;
  for (const auto& p : pts) {
    const auto e = s.complex_modulus(p.omega_rad_s);
    out.push_back({p.omega_rad_s, e.real(), e.imag(), e.real() / p.storage_Pa - 1.0, e.imag() / p.loss_Pa - 1.0});
  }
  return out;
}

double rms_relative_residual(const PronySeries& s, const std::vector<ModulusPoint>& pts) {
  double sum = 0.0;
  for (const auto& r : residuals(s, pts)) sum += r.storage_rel * r.storage_rel + r.loss_rel * r.loss_rel;
  return std::sqrt(sum / (2.0 * static_cast<double>(pts.size())));
}

PronySeries fit_prony_exact2(const std::vector<ModulusPoint>& pts) {
  if (pts.size() < 2) throw std::invalid_argument("exact two-frequency fit needs at least two frequencies");
  // Unknowns scaled to order one: p1 = P1/w0, p2 = P2/w0², q1 = Q1 e0/w0, q2 = Q2 e0/w0².
  const double w0 = pts[0].omega_rad_s;
  const double e0 = std::hypot(pts[0].storage_Pa, pts[0].loss_Pa);
  Eigen::Matrix4d A;
  Eigen::Vector4d b;
  for (int j = 0; j < 2; ++j) {
    const auto& p = pts[static_cast<std::size_t>(j)];
    const double w = p.omega_rad_s / w0, Es = p.storage_Pa / e0, El = p.loss_Pa / e0;
    // Re: E'(1 − p2ω²) − E'' p1 ω = −q2 ω²;  Im: E''(1 − p2ω²) + E' p1 ω = q1 ω.
    A.row(2 * j) << -El * w, -Es * w * w, 0.0, w * w;
    b(2 * j) = -Es;
    A.row(2 * j + 1) << Es * w, -El * w * w, -w, 0.0;
    b(2 * j + 1) = -El;
  }
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
  if (!lu.isInvertible())
    throw std::runtime_error("exact two-frequency fit: the two points give a singular system (equal frequencies, or the moduli of a "
        "single Maxwell element)");
  const Eigen::Vector4d x = lu.solve(b);
  const double p1 = x(0) / w0, p2 = x(1) / (w0 * w0), q1 = x(2) * e0 / w0, q2 = x(3) * e0 / (w0 * w0);
  const double disc = p1 * p1 - 4.0 * p2;
  if (!(p1 > 0.0 && p2 > 0.0 && disc >= 0.0))
    throw std::runtime_error(fmt::format(
        "exact two-frequency fit: no two-Maxwell element with real positive times fits these two points "
        "(τ1 + τ2 = {:.6g}, τ1 τ2 = {:.6g})", p1, p2));
  const double ta = 0.5 * (p1 + std::sqrt(disc));
  const double tb = p2 / ta;
  const double G = q2 / p2;  // g1 + g2
  const double ga = ta == tb ? 0.5 * G : (q1 - G * tb) / (ta - tb);
  const double gb = G - ga;
  if (!(ga > 0.0 && gb > 0.0))
    throw std::runtime_error(fmt::format(
        "exact two-frequency fit: the two points need a negative mode strength (g1 = {:.6g}, g2 = {:.6g})", ga, gb));
  return PronySeries{{{ga, ta}, {gb, tb}}};
}

namespace {

struct LsqProblem {
  const std::vector<ModulusPoint>* pts;
  int evaluations = 0;

  // x = (ln g_1, ln τ_1, ln g_2, ln τ_2, ...)
  double operator()(const double* x, double* grad, std::size_t n) {
    ++evaluations;
    if (grad) std::fill(grad, grad + n, 0.0);
    double f = 0.0;
    for (const auto& p : *pts) {
      double s = 0.0, l = 0.0;
      for (std::size_t k = 0; k < n; k += 2) {
        const double wt = p.omega_rad_s * std::exp(x[k + 1]), d = 1.0 + wt * wt;
        s += std::exp(x[k]) * wt * wt / d;
        l += std::exp(x[k]) * wt / d;
      }
      const double rs = s / p.storage_Pa - 1.0, rl = l / p.loss_Pa - 1.0;
      f += rs * rs + rl * rl;
      if (!grad) continue;
      for (std::size_t k = 0; k < n; k += 2) {
        const double g = std::exp(x[k]);
        const double wt = p.omega_rad_s * std::exp(x[k + 1]), d = 1.0 + wt * wt;
        const double ds_dlg = g * wt * wt / d, dl_dlg = g * wt / d;
        const double ds_dlt = g * 2.0 * wt * wt / (d * d), dl_dlt = g * wt * (1.0 - wt * wt) / (d * d);
        grad[k] += 2.0 * (rs * ds_dlg / p.storage_Pa + rl * dl_dlg / p.loss_Pa);
        grad[k + 1] += 2.0 * (rs * ds_dlt / p.storage_Pa + rl * dl_dlt / p.loss_Pa);
      }
    }
    return f;
  }
};

PronySeries to_series(const std::vector<double>& x) {
  PronySeries s;
  for (std::size_t k = 0; k < x.size(); k += 2) s.terms.push_back({std::exp(x[k]), std::exp(x[k + 1])});
  std::sort(s.terms.begin(), s.terms.end(), [](const auto& a, const auto& b) { return a.time_s > b.time_s; });
  return s;
}

// Log-spaced times across the sweep, strengths by linear least squares (clamped positive).
std::vector<double> log_spaced_start(const std::vector<ModulusPoint>& pts, int n) {
  double wmin = pts[0].omega_rad_s, wmax = wmin;
  for (const auto& p : pts) wmin = std::min(wmin, p.omega_rad_s), wmax = std::max(wmax, p.omega_rad_s);
  std::vector<double> tau(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double u = n == 1 ? 0.5 : static_cast<double>(k) / (n - 1);
    tau[static_cast<std::size_t>(k)] = std::exp(-std::log(wmin) + u * (std::log(wmin) - std::log(wmax)));
  }
  const auto m = static_cast<Eigen::Index>(pts.size());
  Eigen::MatrixXd A(2 * m, n);
  Eigen::VectorXd b(2 * m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const auto& p = pts[static_cast<std::size_t>(j)];
    for (Eigen::Index k = 0; k < n; ++k) {
      const double wt = p.omega_rad_s * tau[static_cast<std::size_t>(k)], d = 1.0 + wt * wt;
      A(2 * j, k) = wt * wt / d / p.storage_Pa;
      A(2 * j + 1, k) = wt / d / p.loss_Pa;
    }
    b(2 * j) = 1.0;
    b(2 * j + 1) = 1.0;
  }
  const Eigen::VectorXd g = A.colPivHouseholderQr().solve(b);
  double gpos = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) gpos = std::max(gpos, g(k));
  std::vector<double> x;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double gk = g(k) > 0.0 ? g(k) : (gpos > 0.0 ? 1e-3 * gpos : pts[0].storage_Pa / n);
    x.push_back(std::log(gk));
    x.push_back(std::log(tau[static_cast<std::size_t>(k)]));
  }
  return x;
}

}  // namespace

PronyFit fit_prony_lsq(const std::vector<ModulusPoint>& pts, int n_terms) {
  if (n_terms < 1 || static_cast<std::size_t>(n_terms) > pts.size())
    throw std::invalid_argument(fmt::format(
        "least-squares Prony fit: the number of terms must be between 1 and the number of frequencies ({}), got {}",
        pts.size(), n_terms));
  std::vector<std::vector<double>> starts{log_spaced_start(pts, n_terms)};
  if (n_terms == 2) {
    try {
      const auto e = fit_prony_exact2(pts);
      starts.push_back({std::log(e.terms[0].strength_Pa), std::log(e.terms[0].time_s), std::log(e.terms[1].strength_Pa),
                        std::log(e.terms[1].time_s)});
    } catch (const std::runtime_error&) {
    }
  }
  LsqProblem prob{&pts};
  std::vector<double> best;
  double fbest = std::numeric_limits<double>::infinity();
  for (auto x : starts) {
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(x.size()));
    opt.set_min_objective(
        [](unsigned n, const double* xx, double* g, void* d) { return (*static_cast<LsqProblem*>(d))(xx, g, n); },
        &prob);
    opt.set_ftol_rel(1e-15);
    opt.set_xtol_rel(1e-12);
    opt.set_maxeval(20000);
    opt.set_lower_bounds(std::vector<double>(x.size(), -200.0));
    opt.set_upper_bounds(std::vector<double>(x.size(), 200.0));
    double f0 = prob(x.data(), nullptr, x.size());
    std::vector<double> x0 = x;
    double f = f0;
    try {
      opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      f = prob(x.data(), nullptr, x.size());
    }
    if (!(f <= f0)) x = x0, f = f0;  // never worse than the start
    if (f < fbest) fbest = f, best = x;
  }
  auto series = to_series(best);
  return {series, rms_relative_residual(series, pts), prob.evaluations};
}

}  // namespace asbal::rheology
