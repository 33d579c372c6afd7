// asbal rheology binder-model: one Prony series fitted to a binder's whole master curve, with its
// shift law, written as a binder model file; the misfit at every isotherm, and its figure.
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "cli/rheology_shift_options.hpp"
#include "plot/figure.hpp"
#include "rheology/binder_model.hpp"
#include "rheology/prony_master.hpp"

namespace asbal::cli {

namespace rh = asbal::rheology;

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct ModelOpts {
  std::string data = kDefaultSweep, out, plot, fit_shift = "free";
  double Tref = 25.0;
  rh::PronyMasterOptions fit;
  ShiftLawOptions shift;
  bool json = false, tail = true;
  CLI::Option *data_opt = nullptr, *fit_shift_opt = nullptr;
};

void plot_isotherms(const rh::SweepData& data, const rh::BinderModel& m, const std::string& path) {
  plot::Figure fig;
  fig.title = "binder: measured (markers) and the Prony model moved by its shift law (lines)";
  fig.height = 900;
  fig.add_panel();
  auto& top = fig.axes(0);
  top.xlabel = "frequency (Hz)", top.ylabel = "|E*| = 3|G*| (Pa)";
  top.xscale = plot::Scale::Log, top.yscale = plot::Scale::Log;
  top.legend_corner = plot::Corner::BottomRight;
  auto& bottom = fig.axes(1);
  bottom.xlabel = "frequency (Hz)", bottom.ylabel = "phase angle (deg)";
  bottom.xscale = plot::Scale::Log;
  for (const auto& iso : data.isotherms) {
    std::vector<double> f, E, d, fm, Em, dm;
    for (const auto& p : iso.points) f.push_back(p.frequency_Hz), E.push_back(3 * p.G_star_Pa), d.push_back(p.phase_deg);
    for (double lf = -2; lf <= 2.0001; lf += 0.05) {
      const double fr = std::pow(10.0, lf);
      const auto e = m.complex_modulus(kTwoPi * fr, iso.temperature_C);
      fm.push_back(fr), Em.push_back(std::abs(e)), dm.push_back(std::arg(e) * 180 / std::numbers::pi);
    }
    const auto name = fmt::format("{:g} C", iso.temperature_C);
    top.add(name + " data", f, E, plot::Style::Markers);
    top.add(name + " model", fm, Em);
    bottom.add("", f, d, plot::Style::Markers);
    bottom.add("", fm, dm);
  }
  fig.save(path);
}

void run_binder_model(const ModelOpts& o) {
  std::string note;
  const auto data = load_sweep(o.data, o.data_opt->count() > 0, note);
  if (!is_aab1(data) && !o.shift.given() && !o.fit_shift_opt->count())
    throw std::invalid_argument(fmt::format(
        "{}: give the binder's shift law (--shift-law and its constants) or --fit-shift free|wlf; AAB-1's law is "
        "the default only for AAB-1's data", o.data));
  rh::BinderModel m;
  m.reference_C = o.Tref;
  rh::ShiftLaw law = o.shift.resolve();
  std::string how = "given";
  rh::PronyMasterOptions fit = o.fit;
  if (o.tail) fit.tail = rh::master_curve_tail(data, law, o.Tref, fit);
  if (o.fit_shift == "none") {
    m.prony = rh::fit_prony_master(data, law, o.Tref, fit);
  } else {
    auto f = rh::fit_prony_master_free_shifts(data, law, o.Tref, fit);
    m.prony = f.series, law = f.law, how = "fitted with the series";
    if (o.fit_shift == "wlf") {
      std::vector<double> T, a;
      for (const auto& p : f.law.table) T.push_back(p.T_C), a.push_back(p.log_a);
      law = rh::fit_wlf(T, a, o.Tref);
      m.prony = rh::fit_prony_master(data, law, o.Tref, fit);
      how = "WLF fitted to the free shifts, series refitted";
    }
  }
  m.shift = law;
  m.source = fmt::format("asbal rheology binder-model: {} (shifts {})", note, how);
  const auto mis = rh::isotherm_misfits(data, [&](double w, double T) { return m.complex_modulus(w, T); });
  if (!o.out.empty()) rh::write_binder_model(m, o.out);
  if (!o.plot.empty()) plot_isotherms(data, m, o.plot);
  if (o.json) {
    auto j = nlohmann::ordered_json::parse(rh::binder_model_json(m));
    auto arr = nlohmann::ordered_json::array();
    for (const auto& i : mis)
      arr.push_back({{"temperature_C", i.T_C}, {"points", i.points}, {"rms_rel_E", i.rms_rel_E}, {"rms_phase_deg", i.rms_phase_deg}});
    j["misfit"] = arr;
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("Prony binder model at {:g} C from {}: {} terms (extensional, E* = 3 G*)\n", o.Tref, note, m.prony.terms.size());
  fmt::print("shift law ({}): {}\n", how, law.describe());
  fmt::print("{:>5} {:>14} {:>12}\n", "term", "E_k (Pa)", "tau_k (s)");
  for (std::size_t i = 0; i < m.prony.terms.size(); ++i)
    fmt::print("{:>5} {:>14} {:>12}\n", i + 1, sci(m.prony.terms[i].strength_Pa, 5), sci(m.prony.terms[i].time_s, 5));
  fmt::print("{:>8} {:>7} {:>14} {:>16}\n", "T (C)", "points", "rms |E*| (%)", "rms phase (deg)");
  for (const auto& i : mis) fmt::print("{:>8g} {:>7} {:>14.2f} {:>16.2f}\n", i.T_C, i.points, 100 * i.rms_rel_E, i.rms_phase_deg);
  if (!o.out.empty()) fmt::print("wrote {}\n", o.out);
  if (!o.plot.empty()) fmt::print("wrote {}\n", o.plot);
}
}  // namespace

void add_rheology_model_command(CLI::App& rheology) {
  auto o = std::make_shared<ModelOpts>();
  auto* sub = rheology.add_subcommand(
      "binder-model",
      "Fit one Prony series to a binder's whole master curve (every isotherm of --data shifted to --reference) "
      "and write it with its shift law as a binder model file (JSON); prints the misfit at every isotherm with the "
      "shift law alone");
  o->data_opt = sub->add_option("--data", o->data, "frequency-sweep CSV (columns temperature_C, frequency_Hz, "
                                "G_star_psi or G_star_Pa, phase_deg); default AAB-1's")->capture_default_str();
  sub->add_option("--reference", o->Tref, "reference temperature (C); needs an isotherm there to fit shifts")
      ->capture_default_str();
  add_shift_law_options(sub, o->shift);
  o->fit_shift_opt = sub->add_option("--fit-shift", o->fit_shift,
                     "free: fit each isotherm's shift with the series (starting from --shift-law); wlf: then fit WLF "
                     "constants about --reference to those shifts; none: use --shift-law as given")
      ->check(CLI::IsMember({"free", "wlf", "none"}))->capture_default_str();
  sub->add_option("--terms-per-decade", o->fit.terms_per_decade, "relaxation times per decade of reduced frequency")
      ->check(CLI::Range(0.25, 4.0))->capture_default_str();
  sub->add_option("--fmin", o->fit.f_min_Hz, "lowest reduced frequency (Hz) of the times")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--fmax", o->fit.f_max_Hz, "highest reduced frequency (Hz) of the times")->check(CLI::PositiveNumber)->capture_default_str();
  sub->add_option("--phase-weight", o->fit.phase_weight, "weight of the phase misfit (rad) against the relative |E*| misfit")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  sub->add_flag("!--no-tail", o->tail, "fit the measured points only (no CAM curve beyond the data)");
  sub->add_option("-o,--out", o->out, "binder model file to write (JSON; temporary file, then rename)");
  sub->add_option("--plot", o->plot, "figure of data and model at every isotherm (.png, .svg, .pdf)");
  sub->add_flag("--json", o->json, "print the model and the misfits as JSON");
  sub->footer("E*(w, T) = sum_k E_k i w a tau_k / (1 + i w a tau_k), a = a(T)/a(reference): one series, every "
              "temperature.\nMisfit: rms of |E*|model/|E*|data - 1 and of the phase difference, per isotherm.");
  sub->callback([o] { run_binder_model(*o); });
}

}  // namespace asbal::cli
