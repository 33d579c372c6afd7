#include "rheology/master_curve.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

#include "rheology/minimize.hpp"

namespace asbal::rheology {

namespace {
const double kLog2 = std::log10(2.0);
}

std::string_view to_string(MasterCurveKind k) { return k == MasterCurveKind::cam ? "CAM" : "CA"; }

MasterCurve MasterCurve::christensen_anderson(double Gg_Pa, double omega_c_rad_s, double R) {
  if (!(Gg_Pa > 0.0 && omega_c_rad_s > 0.0 && R > 0.0))
    throw std::invalid_argument(fmt::format(
        "Christensen–Anderson parameters must be positive (Gg {}, ωc {}, R {})", Gg_Pa, omega_c_rad_s, R));
  return {Gg_Pa, omega_c_rad_s, kLog2 / R, 1.0};
}

MasterCurve MasterCurve::cam(double Gg_Pa, double omega_c_rad_s, double v, double w) {
  if (!(Gg_Pa > 0.0 && omega_c_rad_s > 0.0 && v > 0.0 && w > 0.0))
    throw std::invalid_argument(
        fmt::format("CAM parameters must be positive (Gg {}, ωc {}, v {}, w {})", Gg_Pa, omega_c_rad_s, v, w));
  return {Gg_Pa, omega_c_rad_s, v, w};
}

double MasterCurve::R() const { return w * kLog2 / v; }

double MasterCurve::G_star(double omega) const {
  return Gg_Pa * std::pow(1.0 + std::pow(omega_c_rad_s / omega, v), -w / v);
}

double MasterCurve::phase_deg(double omega) const { return 90.0 * w / (1.0 + std::pow(omega / omega_c_rad_s, v)); }

MasterCurveMisfit misfit(const MasterCurve& c, const std::vector<MasterPoint>& pts) {
  double sg = 0.0, sd = 0.0;
  for (const auto& p : pts) {
    const double dg = std::log10(c.G_star(p.reduced_omega_rad_s) / p.G_star_Pa);
    const double dd = c.phase_deg(p.reduced_omega_rad_s) - p.phase_deg;
    sg += dg * dg;
    sd += dd * dd;
  }
  const double n = static_cast<double>(pts.size());
  return {std::sqrt(sg / n), std::sqrt(sd / n)};
}

namespace {

struct FitProblem {
  const SweepData* data;
  std::size_t ref_index;  // isotherm whose shift stays 0 when free (npos: none)
  bool cam;
  bool free_shifts;
  std::vector<double> law_shifts;
  int evaluations = 0;

  std::size_t n_model() const { return cam ? 4 : 3; }

  MasterCurve curve(const std::vector<double>& x) const {
    return cam ? MasterCurve{std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), std::exp(x[3])}
               : MasterCurve{std::exp(x[0]), std::exp(x[1]), kLog2 / std::exp(x[2]), 1.0};
  }

  std::vector<double> shifts(const std::vector<double>& x) const {
    if (!free_shifts) return law_shifts;
    std::vector<double> s(law_shifts.size());
    std::size_t k = n_model();
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = i == ref_index ? 0.0 : x[k++];
    return s;
  }

  double objective(const std::vector<double>& x) {
    ++evaluations;
    const auto c = curve(x);
    const auto s = shifts(x);
    double sum = 0.0;
    for (std::size_t i = 0; i < data->isotherms.size(); ++i) {
      const double a = std::pow(10.0, s[i]);
      for (const auto& p : data->isotherms[i].points) {
        const double om = 2.0 * std::numbers::pi * p.frequency_Hz * a;
        const double dg = std::log(c.G_star(om) / p.G_star_Pa);
        const double dd = std::log(c.phase_deg(om) / p.phase_deg);
        sum += dg * dg + dd * dd;
      }
    }
    return std::isfinite(sum) ? sum : 1e300;
  }
};

}  // namespace

MasterCurveFit fit_master_curve(const SweepData& data, const ShiftLaw& law, double Tref_C, MasterCurveKind kind,
                                bool free_shifts) {
  if (data.isotherms.empty()) throw std::invalid_argument("master-curve fit: no data");
  FitProblem prob{&data, std::size_t(-1), kind == MasterCurveKind::cam, free_shifts, {}};
  for (std::size_t i = 0; i < data.isotherms.size(); ++i) {
    prob.law_shifts.push_back(law.log_shift(data.isotherms[i].temperature_C, Tref_C));
    if (std::abs(data.isotherms[i].temperature_C - Tref_C) < 1e-9) prob.ref_index = i;
  }
  if (free_shifts && prob.ref_index == std::size_t(-1))
    throw std::invalid_argument(
        fmt::format("{}: free shifts need an isotherm at the reference temperature {:g} °C", data.source, Tref_C));

  // Start: ωc where the shifted data pass nearest 45°, Gg 1 GPa, R 1.76 (AAB-1's printed value).
  const auto pts = build_master_curve(data, law, Tref_C);
  double wc0 = 1.0, best = 1e300;
  for (const auto& p : pts)
    if (std::abs(p.phase_deg - 45.0) < best) best = std::abs(p.phase_deg - 45.0), wc0 = p.reduced_omega_rad_s;
  std::vector<double> x = {std::log(1e9), std::log(wc0), prob.cam ? std::log(kLog2 / 1.76) : std::log(1.76)};
  if (prob.cam) x.push_back(0.0);
  if (free_shifts)
    for (std::size_t i = 0; i < prob.law_shifts.size(); ++i)
      if (i != prob.ref_index) x.push_back(prob.law_shifts[i]);

  minimize_bobyqa(x, [&](const double* xx) { return prob.objective(std::vector<double>(xx, xx + x.size())); },
                  {0.3, 1e-12, 0, 1e-15, 20000});

  MasterCurveFit fit{kind, prob.curve(x), Tref_C, {}, prob.shifts(x), 0.0, 0.0, prob.evaluations};
  for (const auto& iso : data.isotherms) fit.temperatures_C.push_back(iso.temperature_C);
  std::vector<MasterPoint> shifted;
  for (std::size_t i = 0; i < data.isotherms.size(); ++i) {
    const double a = std::pow(10.0, fit.log_shifts[i]);
    for (const auto& p : data.isotherms[i].points)
      shifted.push_back({data.isotherms[i].temperature_C, p.frequency_Hz, 2.0 * std::numbers::pi * p.frequency_Hz * a,
                         p.G_star_Pa, p.phase_deg});
  }
  const auto m = misfit(fit.curve, shifted);
  fit.rms_log10_G = m.rms_log10_G;
  fit.rms_phase_deg = m.rms_phase_deg;
  return fit;
}

std::vector<ModulusPoint> sample_extensional(const MasterCurve& c, const ShiftLaw& law, double Tref_C, double T_C,
                                             const std::vector<double>& frequencies_Hz) {
  const double a = std::pow(10.0, law.log_shift(T_C, Tref_C));
  std::vector<ModulusPoint> out;
  for (const double f : frequencies_Hz) {
    const double w = 2.0 * std::numbers::pi * f;
    const double E = 3.0 * c.G_star(w * a), d = c.phase_deg(w * a) * std::numbers::pi / 180.0;
    out.push_back({w, E * std::cos(d), E * std::sin(d)});
  }
  return out;
}

}  // namespace asbal::rheology
