// asbal rheology mastercurve | shift | prony | burgers (binder characterisation, docs/model.md §3).
// `tables` lives in rheology_tables_cmd.cpp.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/validators.hpp"
#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "cli/rheology_shift_options.hpp"
#include "rheology/aab1.hpp"
#include "rheology/conversion.hpp"
#include "rheology/master_curve.hpp"
#include "rheology/prony.hpp"
#include "rheology/shift.hpp"

namespace asbal::cli {

namespace rh = asbal::rheology;
using json = nlohmann::ordered_json;

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

const char* kConventionHelp =
    "how mode constants are reported: 'strength' (default) E = mode strength, the physically "
    "consistent reading that reproduces the measured moduli; 'pace' E = 2 x strength, the 'E' column "
    "of the 1994 PACE output (Appendix G) that Table 4.2 converted (gives E1 8.7e8 Pa at 25 C)";
const char* kMethodHelp =
    "exact2: PACE's fit, 2 terms matched exactly to E' and E'' at the isotherm's first two frequencies "
    "(10 and 5 Hz); lsq: least squares on the relative misfit of E' and E'' at every frequency";
const char* kDataHelp =
    "frequency-sweep CSV (columns temperature_C, frequency_Hz, G_star_psi, phase_deg; '#' comments); "
    "if left at its default and absent, the built-in copy of Appendix G's data is used";

void add_data_option(CLI::App* sub, std::string& path, CLI::Option*& opt) {
  opt = sub->add_option("--data", path, kDataHelp)->capture_default_str();
}

json curve_json(const rh::MasterCurve& c) {
  return {{"Gg_Pa", c.Gg_Pa}, {"omega_c_rad_s", c.omega_c_rad_s}, {"R", c.R()}, {"v", c.v}, {"w", c.w}};
}

// ---------------------------------------------------------------------------------------------
struct MasterOpts {
  std::string model = "ca";
  double Gg = rh::aab1::Gg_Pa, wc = rh::aab1::omega_c_rad_s, R = rh::aab1::R, v = 0.0, w = 1.0;
  double T = 25.0, Tref = 25.0;
  std::vector<double> freqs{10, 5, 2, 1, 0.5, 0.2, 0.1};
  bool fit = false, free_shifts = false, fit_wlf = false, json = false;
  std::string data = kDefaultSweep;
  ShiftLawOptions shift;
  CLI::Option *data_opt = nullptr, *v_opt = nullptr, *w_opt = nullptr, *f_opt = nullptr;
};

void run_mastercurve(const MasterOpts& o) {
  const bool cam = o.model == "cam";
  if (!cam && (o.v_opt->count() || o.w_opt->count()))
    throw std::invalid_argument("--v and --w belong to --model cam (CA has w = 1, v = log 2 / R)");
  const auto given = cam ? rh::MasterCurve::cam(o.Gg, o.wc, o.v_opt->count() ? o.v : std::log10(2.0) / o.R, o.w)
                         : rh::MasterCurve::christensen_anderson(o.Gg, o.wc, o.R);
  if (o.fit_wlf && !(o.fit && o.free_shifts)) throw std::invalid_argument("--fit-wlf needs --fit --free-shifts");
  const auto law = o.shift.resolve();
  const double log_a = law.log_shift(o.T, o.Tref);
  const double a = std::pow(10.0, log_a);
  if (!std::isfinite(a) || a == 0)
    throw std::invalid_argument(fmt::format("-T {:g}: the shift factor relative to {:g} C is out of range", o.T, o.Tref));
  {
    std::string where;
    const auto sweep = load_sweep(o.data, o.data_opt->count() > 0, where);
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& i : sweep.isotherms) lo = std::min(lo, i.temperature_C), hi = std::max(hi, i.temperature_C);
    if (o.T < lo || o.T > hi)
      fmt::print(stderr, "asbal: warning: -T {:g} C is outside the temperatures of the data ({:g}..{:g} C, {}): the "
                 "shift law and master curve are extrapolated\n", o.T, lo, hi, where);
  }

  if (!o.fit) {
    json pts = json::array();
    for (double f : o.freqs) {
      const double wr = kTwoPi * f * a;
      pts.push_back({{"frequency_Hz", f}, {"reduced_omega_rad_s", wr}, {"G_star_Pa", given.G_star(wr)},
                     {"phase_deg", given.phase_deg(wr)}, {"E_star_Pa", 3.0 * given.G_star(wr)}});
    }
    if (o.json) {
      fmt::print("{}\n", json{{"model", cam ? "CAM" : "CA"}, {"curve", curve_json(given)}, {"reference_C", o.Tref},
                              {"temperature_C", o.T}, {"log_shift", log_a}, {"points", pts}}
                             .dump(2));
      return;
    }
    fmt::print("{} master curve: Gg {} Pa, wc {} rad/s, R {:.4g}{} (at {:g} C)\n", cam ? "CAM" : "CA",
               sci(given.Gg_Pa, 4), sci(given.omega_c_rad_s, 5), given.R(),
               cam ? fmt::format(", v {:.4g}, w {:.4g}", given.v, given.w) : std::string{}, o.Tref);
    fmt::print("at {:g} C: log a = {:.4f} relative to {:g} C ({})\n", o.T, log_a, o.Tref, law.law_at(o.T));
    fmt::print("{:>10} {:>14} {:>12} {:>9} {:>12}\n", "f (Hz)", "wr (rad/s)", "|G*| (Pa)", "delta", "|E*|=3|G*|");
    for (const auto& p : pts)
      fmt::print("{:>10g} {:>14} {:>12} {:>9.3f} {:>12}\n", p["frequency_Hz"].get<double>(),
                 sci(p["reduced_omega_rad_s"].get<double>(), 5), sci(p["G_star_Pa"].get<double>(), 4),
                 p["phase_deg"].get<double>(), sci(p["E_star_Pa"].get<double>(), 4));
    return;
  }

  std::string note;
  const auto data = load_sweep(o.data, o.data_opt->count() > 0, note);
  if (!is_aab1(data) && !o.shift.given() && !o.free_shifts)
    throw std::invalid_argument(fmt::format(
        "{}: give the binder's shift law (--shift-law and its constants) or --free-shifts; AAB-1's law is the default "
        "only for AAB-1's data", o.data));
  const auto kind = cam ? rh::MasterCurveKind::cam : rh::MasterCurveKind::christensen_anderson;
  const auto fit = rh::fit_master_curve(data, law, o.Tref, kind, o.free_shifts);
  const auto shifted = rh::build_master_curve(data, law, o.Tref);
  const auto given_misfit = rh::misfit(given, shifted);

  // Comparison points: the isotherm at T if the data have one, else the requested frequencies.
  json pts = json::array();
  const rh::Isotherm* iso = nullptr;
  for (const auto& i : data.isotherms)
    if (std::abs(i.temperature_C - o.T) < 1e-9) iso = &i;
  double a_fit = a;
  for (std::size_t i = 0; i < fit.temperatures_C.size(); ++i)
    if (std::abs(fit.temperatures_C[i] - o.T) < 1e-9) a_fit = std::pow(10.0, fit.log_shifts[i]);
  auto add_point = [&](double f, const rh::SweepPoint* p) {
    json j{{"frequency_Hz", f},
           {"given_G_star_Pa", given.G_star(kTwoPi * f * a)},
           {"given_phase_deg", given.phase_deg(kTwoPi * f * a)},
           {"fitted_G_star_Pa", fit.curve.G_star(kTwoPi * f * a_fit)},
           {"fitted_phase_deg", fit.curve.phase_deg(kTwoPi * f * a_fit)}};
    if (p) j["data_G_star_Pa"] = p->G_star_Pa, j["data_phase_deg"] = p->phase_deg;
    pts.push_back(j);
  };
  if (iso)
    for (const auto& p : iso->points) add_point(p.frequency_Hz, &p);
  else
    for (double f : o.freqs) add_point(f, nullptr);

  json shifts = json::array();
  for (std::size_t i = 0; i < fit.temperatures_C.size(); ++i)
    shifts.push_back({{"temperature_C", fit.temperatures_C[i]},
                      {"law_log_shift", law.log_shift(fit.temperatures_C[i], o.Tref)},
                      {"fit_log_shift", fit.log_shifts[i]}});
  std::optional<rh::ShiftLaw> wlf;
  if (o.fit_wlf) wlf = rh::fit_wlf(fit.temperatures_C, fit.log_shifts, o.Tref);
  if (o.json) {
    json j{{"model", to_string(kind)},
                            {"data", note},
                            {"reference_C", o.Tref},
                            {"free_shifts", o.free_shifts},
                            {"shift_law", law.describe()},
                            {"given", curve_json(given)},
                            {"given_misfit", {{"rms_log10_G", given_misfit.rms_log10_G},
                                              {"rms_phase_deg", given_misfit.rms_phase_deg}}},
                            {"fitted", curve_json(fit.curve)},
                            {"fitted_misfit", {{"rms_log10_G", fit.rms_log10_G}, {"rms_phase_deg", fit.rms_phase_deg}}},
                            {"shifts", shifts},
                            {"temperature_C", o.T},
                            {"points", pts}};
    if (wlf) j["fitted_wlf"] = {{"reference_C", o.Tref}, {"C1", wlf->C1}, {"C2_C", wlf->C2}};
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("{} fit to {} ({} isotherms shifted to {:g} C by {}{})\n", to_string(kind), note, data.isotherms.size(),
             o.Tref, law.describe(), o.free_shifts ? "; shifts then fitted freely" : "");
  if (wlf) {
    const auto& w = *wlf;
    fmt::print("WLF fitted to the free shifts, about {:g} C: C1 {:.6g}, C2 {:.6g} C\n", o.Tref, w.C1, w.C2);
  }
  fmt::print("{:<22} {:>14} {:>14}\n", "", "given", "fitted");
  fmt::print("{:<22} {:>14} {:>14}\n", "Gg (Pa)", sci(given.Gg_Pa, 4), sci(fit.curve.Gg_Pa, 4));
  fmt::print("{:<22} {:>14} {:>14}\n", "wc (rad/s)", sci(given.omega_c_rad_s, 5), sci(fit.curve.omega_c_rad_s, 4));
  fmt::print("{:<22} {:>14.4g} {:>14.4g}\n", "R", given.R(), fit.curve.R());
  if (cam) {
    fmt::print("{:<22} {:>14.4g} {:>14.4g}\n", "v", given.v, fit.curve.v);
    fmt::print("{:<22} {:>14.4g} {:>14.4g}\n", "w", given.w, fit.curve.w);
  }
  fmt::print("{:<22} {:>14.4f} {:>14.4f}\n", "rms misfit log10|G*|", given_misfit.rms_log10_G, fit.rms_log10_G);
  fmt::print("{:<22} {:>14.2f} {:>14.2f}\n", "rms misfit delta (deg)", given_misfit.rms_phase_deg, fit.rms_phase_deg);
  if (o.free_shifts)
    for (const auto& s : shifts)
      fmt::print("  log a({:g} C) fitted {:.3f} (law {:.3f})\n", s["temperature_C"].get<double>(),
                 s["fit_log_shift"].get<double>(), s["law_log_shift"].get<double>());
  if (!cam && o.Gg == rh::aab1::Gg_Pa && o.wc == rh::aab1::omega_c_rad_s && o.R == rh::aab1::R)
    fmt::print("note: the given column is AAB-1's printed CA curve (wc read as at 25 C); it does not reproduce "
               "Appendix G's data (25 C, 10 Hz: 270 MPa, 16.6 deg against measured 112 MPa, 21.3 deg).\n");
  fmt::print("at {:g} C:\n{:>8} {:>11} {:>7} {:>11} {:>7} {:>11} {:>7}\n", o.T, "f (Hz)", "data |G*|", "delta",
             "given", "delta", "fitted", "delta");
  for (const auto& p : pts)
    fmt::print("{:>8g} {:>11} {:>7} {:>11} {:>7.2f} {:>11} {:>7.2f}\n", p["frequency_Hz"].get<double>(),
               p.contains("data_G_star_Pa") ? sci(p["data_G_star_Pa"].get<double>(), 4) : "-",
               p.contains("data_phase_deg") ? fmt::format("{:.2f}", p["data_phase_deg"].get<double>()) : "-",
               sci(p["given_G_star_Pa"].get<double>(), 4), p["given_phase_deg"].get<double>(),
               sci(p["fitted_G_star_Pa"].get<double>(), 4), p["fitted_phase_deg"].get<double>());
}

void add_mastercurve(CLI::App& rheology) {
  auto o = std::make_shared<MasterOpts>();
  auto* sub = rheology.add_subcommand(
      "mastercurve",
      "Evaluate the Christensen-Anderson (CA) or CAM binder master curve |G*| (Pa, shear) and phase angle delta "
      "(degrees) at a temperature, or fit it (--fit) to a frequency sweep shifted to a reference temperature");
  sub->add_option("--model", o->model, "ca: Christensen-Anderson; cam: modified CA (Marasteanu-Anderson)")
      ->check(CLI::IsMember({"ca", "cam"}))
      ->capture_default_str();
  sub->add_option("--Gg", o->Gg, "glassy shear modulus Gg (Pa); default AAB-1's")
      ->check(positive_number())
      ->capture_default_str();
  sub->add_option("--wc", o->wc, "crossover frequency wc (rad/s) at the reference temperature; default AAB-1's")
      ->check(positive_number())
      ->capture_default_str();
  sub->add_option("--R", o->R, "rheological index R = log(Gg/|G*(wc)|); default AAB-1's")
      ->check(positive_number())
      ->capture_default_str();
  o->v_opt = sub->add_option("--v", o->v, "CAM only: exponent v (default log 2 / R)")->check(positive_number());
  o->w_opt = sub->add_option("--w", o->w, "CAM only: exponent w (default 1, which is CA)")->check(positive_number());
  sub->add_option("-T,--temperature", o->T, "temperature (C) at which to evaluate")
      ->check(temperature_C())
      ->capture_default_str();
  sub->add_option("--reference", o->Tref,
                  "reference temperature (C) of the curve: wc holds there; --fit shifts every isotherm to it")
      ->capture_default_str();
  o->f_opt = sub->add_option("-f,--frequency", o->freqs, "frequencies (Hz) to evaluate at")
                 ->check(positive_number())
                 ->capture_default_str();
  sub->add_flag("--fit", o->fit, "fit the model to --data and print it beside the given (default: AAB-1 printed) one");
  sub->add_flag("--free-shifts", o->free_shifts,
                "with --fit: also fit log a(T) of each isotherm (the reference isotherm's stays 0)");
  sub->add_flag("--fit-wlf", o->fit_wlf, "with --fit --free-shifts: fit WLF constants about --reference to the shifts");
  add_shift_law_options(sub, o->shift);
  add_data_option(sub, o->data, o->data_opt);
  sub->add_flag("--json", o->json, "print a JSON object instead of the text report");
  sub->footer(
      "Model: |G*| = Gg [1 + (wc/om)^v]^(-w/v), delta = 90 w / [1 + (om/wc)^v], om the reduced frequency; CA: w = 1, "
      "v = log2/R.\n"
      "The reduced frequency is 2 pi f a(T)/a(Tref) with AAB-1's shifts (WLF above Td = -11.6 C, Arrhenius "
      "below).\nAAB-1's printed parameters (Gg 8.91e8 Pa, wc 0.010715 rad/s, R 1.76) do not reproduce its own "
      "sweep; --fit shows by how much.");
  sub->callback([o] { run_mastercurve(*o); });
}

// ---------------------------------------------------------------------------------------------
struct ShiftOpts {
  std::vector<double> T{5, 15, 25, 35};
  double Tref = rh::aab1::reference_C;
  rh::ShiftLaw law = rh::aab1::shift_law();
  bool json = false;
};

void run_shift(const ShiftOpts& o) {
  json rows = json::array();
  for (const double T : o.T)
    if (!std::isfinite(o.law.log_shift(T, o.Tref)))
      throw std::invalid_argument(fmt::format("the shift at T = {:g} C relative to {:g} C is not finite (the WLF pole "
                                              "C2 + T - Td = 0, or an overflow): expected --C2 > Td - T",
                                              T, o.Tref));
  for (const double T : o.T)
    rows.push_back({{"temperature_C", T}, {"law", std::string(o.law.law_at(T))},
                    {"log_shift_from_Td", o.law.log_shift_from_Td(T)}, {"log_shift", o.law.log_shift(T, o.Tref)}});
  if (o.json) {
    fmt::print("{}\n", json{{"reference_C", o.Tref}, {"Td_C", o.law.Td_C}, {"C1", o.law.C1}, {"C2", o.law.C2},
                            {"Ea_J_per_mol", o.law.Ea_J_per_mol}, {"R_J_per_molK", o.law.R_J_per_molK},
                            {"shifts", rows}}
                           .dump(2));
    return;
  }
  fmt::print("log a(T): WLF at and above Td = {:g} C (C1 {:g}, C2 {:g}), Arrhenius below (Ea {:g} J/mol, R {:g} "
             "J/(mol K))\n",
             o.law.Td_C, o.law.C1, o.law.C2, o.law.Ea_J_per_mol, o.law.R_J_per_molK);
  fmt::print("{:>8} {:>10} {:>12} {:>14} {:>12}\n", "T (C)", "law", "rel. Td", fmt::format("rel. {:g} C", o.Tref),
             "a(T)/a(ref)");
  for (const auto& r : rows)
    fmt::print("{:>8g} {:>10} {:>12.4f} {:>14.4f} {:>12}\n", r["temperature_C"].get<double>(),
               r["law"].get<std::string>(), r["log_shift_from_Td"].get<double>(), r["log_shift"].get<double>(),
               sci(std::pow(10.0, r["log_shift"].get<double>()), 4));
}

void add_shift(CLI::App& rheology) {
  auto o = std::make_shared<ShiftOpts>();
  auto* sub = rheology.add_subcommand(
      "shift", "Time-temperature shift factors log a(T) (WLF above the defining temperature Td, Arrhenius below), "
               "relative to Td and to a reference temperature; defaults are AAB-1's (Table 4.1)");
  sub->add_option("-T,--temperature", o->T, "temperatures (C)")->check(temperature_C())->capture_default_str();
  sub->add_option("--reference", o->Tref, "reference temperature (C)")->check(temperature_C())->capture_default_str();
  sub->add_option("--Td", o->law.Td_C, "defining temperature Td (C)")->check(temperature_C())->capture_default_str();
  sub->add_option("--C1", o->law.C1, "WLF constant C1")->capture_default_str();
  sub->add_option("--C2", o->law.C2, "WLF constant C2 (C)")->check(positive_number())->capture_default_str();
  sub->add_option("--Ea", o->law.Ea_J_per_mol, "Arrhenius activation energy below Td (J/mol)")
      ->check(positive_number())
      ->capture_default_str();
  sub->add_option("--Rgas", o->law.R_J_per_molK, "gas constant (J/(mol K))")
      ->check(positive_number())
      ->capture_default_str();
  sub->add_flag("--json", o->json, "print a JSON object instead of the table");
  sub->footer("WLF: log a = -C1 (T - Td)/(C2 + T - Td); Arrhenius: log a = Ea/(ln10 R) (1/T - 1/Td), T in K.\n"
              "A frequency f at T acts at the reduced frequency f a(T)/a(ref) at the reference temperature.");
  sub->callback([o] { run_shift(*o); });
}

// ---------------------------------------------------------------------------------------------
struct FitOpts {
  std::string data = kDefaultSweep, method = "exact2", convention = "strength", master;
  double T = 25.0;
  int terms = 2;
  bool json = false;
  std::vector<double> two_maxwell;
  CLI::Option *data_opt = nullptr, *two_opt = nullptr, *method_opt = nullptr, *T_opt = nullptr;
};

struct IsothermFit {
  std::string note;
  std::vector<rh::ModulusPoint> pts;
  rh::PronySeries series;
};

IsothermFit fit_isotherm(const FitOpts& o, int terms) {
  IsothermFit r;
  const auto data = load_sweep(o.data, o.data_opt->count() > 0, r.note);
  if (o.master.empty()) {
    r.pts = data.at(o.T).extensional();
  } else {
    const auto kind = o.master == "cam" ? rh::MasterCurveKind::cam : rh::MasterCurveKind::christensen_anderson;
    const auto law = rh::aab1::shift_law();
    const auto mc = rh::fit_master_curve(data, law, rh::aab1::reference_C, kind);
    std::vector<double> freqs;
    for (const auto& p : data.isotherms.front().points) freqs.push_back(p.frequency_Hz);
    r.pts = rh::sample_extensional(mc.curve, law, rh::aab1::reference_C, o.T, freqs);
    r.note = fmt::format("the {} master curve fitted to {} (rms {:.3f} decades, {:.1f} deg)", to_string(kind), r.note,
                         mc.rms_log10_G, mc.rms_phase_deg);
  }
  if (o.method == "exact2") {
    if (terms != 2)
      throw std::invalid_argument(fmt::format(
          "--method exact2 fits exactly 2 terms (4 unknowns to E' and E'' at 2 frequencies); got --terms {}, use "
          "--method lsq",
          terms));
    r.series = rh::fit_prony_exact2(r.pts);
  } else {
    r.series = rh::fit_prony_lsq(r.pts, terms).series;
  }
  return r;
}

void run_prony(const FitOpts& o) {
  const auto conv = rh::parse_convention(o.convention);
  const double k = rh::convention_factor(conv);
  const auto fit = fit_isotherm(o, o.terms);
  const auto res = rh::residuals(fit.series, fit.pts);
  const double rms = rh::rms_relative_residual(fit.series, fit.pts);
  json terms = json::array(), points = json::array();
  for (const auto& t : fit.series.terms)
    terms.push_back({{"strength_Pa", t.strength_Pa}, {"time_s", t.time_s}, {"E_Pa", k * t.strength_Pa},
                     {"V_Pa_s", k * t.viscosity_Pa_s()}});
  for (std::size_t j = 0; j < res.size(); ++j)
    points.push_back({{"frequency_Hz", fit.pts[j].omega_rad_s / kTwoPi}, {"storage_Pa", fit.pts[j].storage_Pa},
                      {"storage_fit_Pa", res[j].storage_fit_Pa}, {"storage_rel", res[j].storage_rel},
                      {"loss_Pa", fit.pts[j].loss_Pa}, {"loss_fit_Pa", res[j].loss_fit_Pa},
                      {"loss_rel", res[j].loss_rel}});
  if (o.json) {
    fmt::print("{}\n", json{{"temperature_C", o.T}, {"method", o.method}, {"convention", o.convention},
                            {"data", fit.note}, {"terms", terms}, {"rms_relative_residual", rms}, {"points", points}}
                           .dump(2));
    return;
  }
  fmt::print("{}-term Prony series (generalised Maxwell, zero equilibrium modulus) at {:g} C, method {}\n",
             fit.series.terms.size(), o.T, o.method);
  fmt::print("data: {} (extensional E* = 3 G*)\n", fit.note);
  fmt::print("{:>5} {:>14} {:>12} {:>14} {:>14}\n", "unit", "strength (Pa)", "time (s)",
             conv == rh::Convention::pace ? "E=2g (Pa)" : "E=g (Pa)", "V=E t (Pa s)");
  for (std::size_t i = 0; i < terms.size(); ++i)
    fmt::print("{:>5} {:>14} {:>12} {:>14} {:>14}\n", i + 1, sci(terms[i]["strength_Pa"].get<double>(), 5),
               sci(terms[i]["time_s"].get<double>(), 5), sci(terms[i]["E_Pa"].get<double>(), 5),
               sci(terms[i]["V_Pa_s"].get<double>(), 5));
  fmt::print("{:>8} {:>11} {:>11} {:>8} {:>11} {:>11} {:>8}\n", "f (Hz)", "E' data", "E' fit", "rel", "E'' data",
             "E'' fit", "rel");
  for (const auto& p : points)
    fmt::print("{:>8g} {:>11} {:>11} {:>+8.4f} {:>11} {:>11} {:>+8.4f}\n", p["frequency_Hz"].get<double>(),
               sci(p["storage_Pa"].get<double>(), 5), sci(p["storage_fit_Pa"].get<double>(), 5),
               p["storage_rel"].get<double>(), sci(p["loss_Pa"].get<double>(), 5),
               sci(p["loss_fit_Pa"].get<double>(), 5), p["loss_rel"].get<double>());
  fmt::print("rms relative misfit over all points: {:.4f}\n", rms);
}

void run_burgers(const FitOpts& o) {
  const auto conv = rh::parse_convention(o.convention);
  rh::TwoParallelMaxwell m{};
  std::string source;
  double rms = std::nan("");
  if (o.two_opt->count()) {
    if (o.method_opt->count() || o.data_opt->count() || o.T_opt->count() || !o.master.empty())
      throw std::invalid_argument(
          "--two-maxwell converts given constants; it takes no --data, --temperature, --method or --master-curve");
    m = {o.two_maxwell[0], o.two_maxwell[1], o.two_maxwell[2], o.two_maxwell[3]};
    source = "--two-maxwell";
  } else {
    const auto fit = fit_isotherm(o, 2);
    m = rh::to_two_parallel_maxwell(fit.series, conv);
    source = fit.note;
    rms = rh::rms_relative_residual(fit.series, fit.pts);
  }
  const auto b = rh::to_burgers(m);
  if (o.json) {
    json j{{"E1", b.E1}, {"eta1", b.eta1}, {"E2", b.E2}, {"eta2", b.eta2}};
    j["units"] = {{"E1", "Pa"}, {"eta1", "Pa s"}, {"E2", "Pa"}, {"eta2", "Pa s"}};
    j["two_maxwell"] = {{"Ei", m.Ei}, {"Vi", m.Vi}, {"Eii", m.Eii}, {"Vii", m.Vii}};
    j["source"] = source;
    if (!o.two_opt->count()) {
      j["temperature_C"] = o.T;
      j["method"] = o.method;
      j["convention"] = o.convention;
      j["rms_relative_residual"] = rms;
    }
    fmt::print("{}\n", j.dump(2));
    return;
  }
  if (o.two_opt->count())
    fmt::print("two-parallel-Maxwell (given): Ei {} Pa, Vi {} Pa s, Eii {} Pa, Vii {} Pa s\n", sci(m.Ei, 5),
               sci(m.Vi, 5), sci(m.Eii, 5), sci(m.Vii, 5));
  else
    fmt::print("two-parallel-Maxwell fit ({}) of {} at {:g} C, convention {}{}:\n  Ei {} Pa, Vi {} Pa s, Eii {} Pa, "
               "Vii {} Pa s (rms relative misfit over the sweep {:.4f})\n",
               o.method, source, o.T, o.convention,
               conv == rh::Convention::pace ? " (E = 2 x strength, as Table 4.2)" : " (reproduces the measured moduli)",
               sci(m.Ei, 5), sci(m.Vi, 5), sci(m.Eii, 5), sci(m.Vii, 5), rms);
  fmt::print("Burgers element: E1 {} Pa, eta1 {} Pa s, E2 {} Pa, eta2 {} Pa s\n", sci(b.E1, 5), sci(b.eta1, 5),
             sci(b.E2, 5), sci(b.eta2, 5));
}

void add_fit_options(CLI::App* sub, FitOpts& o) {
  add_data_option(sub, o.data, o.data_opt);
  o.T_opt = sub->add_option("-T,--temperature", o.T, "temperature (C) of the isotherm to fit")
                ->check(temperature_C())
                ->capture_default_str();
  o.method_opt =
      sub->add_option("--method", o.method, kMethodHelp)->check(CLI::IsMember({"exact2", "lsq"}))->capture_default_str();
  sub->add_option("--convention", o.convention, kConventionHelp)
      ->check(CLI::IsMember({"strength", "pace"}))
      ->capture_default_str();
  sub->add_option("--master-curve", o.master,
                  "ca|cam: instead of the measured isotherm at --temperature, fit this master-curve model to every "
                  "isotherm of --data (shifted to 25 C) and fit the Prony series to the curve shifted to "
                  "--temperature, at the data's frequencies (for temperatures without measurements)")
      ->check(CLI::IsMember({"ca", "cam"}));
  sub->add_flag("--json", o.json, "print a JSON object instead of the text report");
}

void add_prony(CLI::App& rheology) {
  auto o = std::make_shared<FitOpts>();
  auto* sub = rheology.add_subcommand(
      "prony", "Fit an N-term Prony series (generalised Maxwell, zero equilibrium modulus) to one isotherm of a "
               "frequency sweep (extensional E* = 3 G*) and print its terms and the misfit at every frequency");
  add_fit_options(sub, *o);
  sub->add_option("-n,--terms", o->terms, "number of terms N (exact2 needs 2)")
      ->check(CLI::Range(1, 50))
      ->capture_default_str();
  sub->footer("E*(w) = sum_k g_k i w t_k / (1 + i w t_k): strengths g_k (Pa), times t_k (s), viscosities g_k t_k.");
  sub->callback([o] { run_prony(*o); });
}

void add_burgers(CLI::App& rheology) {
  auto o = std::make_shared<FitOpts>();
  auto* sub = rheology.add_subcommand(
      "burgers", "Burgers element (E1, eta1, E2, eta2; Pa, Pa s) equivalent to the two-parallel-Maxwell fit of an "
                 "isotherm (Appendix H), or to given two-Maxwell constants");
  add_fit_options(sub, *o);
  o->two_opt = sub->add_option("--two-maxwell", o->two_maxwell,
                               "convert these two-Maxwell constants instead of fitting: Ei Vi Eii Vii (Pa, Pa s)")
                   ->expected(4)
                   ->check(positive_number());
  sub->footer("The 2PM and its Burgers element have the same complex modulus at every frequency. JSON keys E1, "
              "eta1, E2, eta2 (Pa, Pa s).\nWith --convention strength (default) they reproduce the measured moduli; "
              "--convention pace reproduces the dissertation's Table 4.2 (twice those values).");
  sub->callback([o] { run_burgers(*o); });
}

}  // namespace

rh::SweepData load_sweep(const std::string& path, bool given, std::string& note) {
  if (!given && !std::filesystem::exists(path)) {
    note = fmt::format("built-in copy of Appendix G's observed shear data ({} not found)", path);
    return rh::aab1::appendix_g_sweep();
  }
  note = path;
  return rh::read_sweep_file(path);
}

bool is_aab1(const rh::SweepData& d) {
  const auto ref = rh::aab1::appendix_g_sweep();
  if (d.isotherms.size() != ref.isotherms.size()) return false;
  for (std::size_t i = 0; i < d.isotherms.size(); ++i) {
    const auto &a = d.isotherms[i], &b = ref.isotherms[i];
    if (a.temperature_C != b.temperature_C || a.points.size() != b.points.size()) return false;
    for (std::size_t k = 0; k < a.points.size(); ++k)
      if (a.points[k].frequency_Hz != b.points[k].frequency_Hz ||
          std::abs(a.points[k].G_star_Pa / b.points[k].G_star_Pa - 1) > 1e-9 || a.points[k].phase_deg != b.points[k].phase_deg)
        return false;
  }
  return true;
}

std::string sci(double x, int sig) {
  if (x == 0.0 || !std::isfinite(x)) return fmt::format("{}", x);
  const auto s = fmt::format("{:.{}e}", x, sig - 1);
  const auto e = s.find('e');
  return fmt::format("{}e{}", s.substr(0, e), std::stoi(s.substr(e + 1)));
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp));
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(fmt::format("{}: write failed", tmp));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot rename from {}: {}", path, tmp, ec.message()));
  }
}

void add_rheology_binder_commands(CLI::App& rheology) {
  add_mastercurve(rheology);
  add_shift(rheology);
  add_prony(rheology);
  add_burgers(rheology);
  add_rheology_tables_command(rheology);
  add_rheology_model_command(rheology);
}

}  // namespace asbal::cli
