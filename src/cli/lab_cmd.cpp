// asbal lab dynamic-modulus: the T 342 dynamic-modulus schedule on a saved specimen (src/lab/): the
// binder at each temperature from a binder model, the master curve and the Hirsch curve beside it.
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "lab/dm_schedule.hpp"
#include "lab/master_curve.hpp"
#include "lab/test_setup.hpp"
#include "plot/figure.hpp"

namespace asbal::cli {

namespace {
struct DmArgs {
  std::string specimen, out = "out/lab", name = "dynamic_modulus";
  lab::ScheduleOptions sched;
  lab::BinderAtTemperature binder;
  double Tref_C = 21.1;
  bool tension = true;
  int threads = 1;
};

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

// The sigmoid fit, the Hirsch curve and the ratio table, into the JSON; the curves for the figure.
struct Curves {
  std::vector<double> fit_x, fit_y, hx, hy;
  std::vector<double> log_shift_fit;  // per point, the sigmoid's shift of its temperature
};

Curves analyse(const DmArgs& a, const lab::ScheduleResult& res, const deck::TemperatureBinder* b, nlohmann::ordered_json& j) {
  Curves c;
  std::vector<lab::ModulusPoint> mp;
  for (const auto& p : res.points) mp.push_back({p.T_C, p.f_Hz, p.r.E_star_Pa});
  c.log_shift_fit.assign(res.points.size(), 0.0);
  if (!b) return c;
  try {
    const auto fit = lab::fit_sigmoid(mp, a.Tref_C);
    j["sigmoid"] = {{"Tref_C", a.Tref_C}, {"delta", fit.curve.delta}, {"alpha", fit.curve.alpha}, {"beta", fit.curve.beta},
                    {"gamma", fit.curve.gamma}, {"temperatures_C", fit.temperatures_C}, {"log_shifts", fit.log_shifts},
                    {"rms_relative", fit.rms_relative}};
    fmt::print("sigmoid about {:g} C: delta {:.4g} alpha {:.4g} beta {:.4g} gamma {:.4g}; rms {:.2f} % of |E*|\n", a.Tref_C,
               fit.curve.delta, fit.curve.alpha, fit.curve.beta, fit.curve.gamma, 100 * fit.rms_relative);
    for (std::size_t i = 0; i < res.points.size(); ++i)
      for (std::size_t k = 0; k < fit.temperatures_C.size(); ++k)
        if (fit.temperatures_C[k] == res.points[i].T_C) c.log_shift_fit[i] = fit.log_shifts[k];
    for (int k = 0; k <= 80; ++k) {
      const double lf = -6 + 14.0 * k / 80;
      c.fit_x.push_back(std::pow(10.0, lf)), c.fit_y.push_back(std::pow(10.0, fit.curve.log10_E(lf)));
    }
    double vma = 0, vfa = 0;
    if (!lab::specimen_volumetrics(a.specimen, vma, vfa)) {
      fmt::print("no Hirsch curve: {} has no VMA/VFA beside it (NAME.json of asbal specimen)\n", a.specimen);
      return c;
    }
    nlohmann::ordered_json h = nlohmann::ordered_json::array();
    fmt::print("Hirsch (binder |G*| of the model, VMA {:.2f} %, VFA {:.1f} %): sigmoid/Hirsch at each point\n", vma, vfa);
    for (std::size_t i = 0; i < res.points.size(); ++i) {
      const auto& p = res.points[i];
      const double G = std::abs(b->model.complex_modulus(2 * M_PI * p.f_Hz, p.T_C)) / 3;
      const auto hz = lab::hirsch(G, vma, vfa);
      const double fr = p.f_Hz * std::pow(10.0, c.log_shift_fit[i]);
      const double sig = std::pow(10.0, fit.curve.log10_E(std::log10(fr)));
      h.push_back({{"temperature_C", p.T_C}, {"frequency_Hz", p.f_Hz}, {"binder_G_star_Pa", G}, {"E_star_Pa", hz.E_star_Pa},
                   {"phase_deg", hz.phase_deg}, {"sigmoid_E_star_Pa", sig}, {"ratio_sigmoid_to_hirsch", sig / hz.E_star_Pa}});
      c.hx.push_back(fr), c.hy.push_back(hz.E_star_Pa);
      fmt::print("  {:>6g} C {:>5g} Hz  binder |G*| {:>9}  Hirsch {:>9}  sigmoid {:>9}  ratio {:.4f}\n", p.T_C, p.f_Hz, sci(G, 3),
                 sci(hz.E_star_Pa, 3), sci(sig, 3), sig / hz.E_star_Pa);
    }
    j["hirsch"] = {{"VMA_pct", vma}, {"VFA_pct", vfa}, {"binder_model", b->file}, {"binder", "the model's |G*| = |E*|/3, no mastic factor"},
                   {"points", h}};
  } catch (const std::invalid_argument& ex) {
    fmt::print("no sigmoid fit: {}\n", ex.what());
  }
  return c;
}

void figures(const std::string& base, const lab::ScheduleResult& res, const Curves& c, bool temperatures) {
  plot::Figure fig;
  fig.title = temperatures ? "dynamic modulus: master curve (time domain)" : "dynamic modulus";
  fig.height = 800;
  fig.add_panel();
  auto& top = fig.axes(0);
  top.xlabel = temperatures ? "reduced frequency (Hz)" : "frequency (Hz)", top.ylabel = "|E*| (Pa)";
  top.xscale = plot::Scale::Log, top.yscale = plot::Scale::Log, top.legend_corner = plot::Corner::BottomRight;
  auto& bottom = fig.axes(1);
  bottom.xlabel = top.xlabel, bottom.ylabel = "phase angle (deg)", bottom.xscale = plot::Scale::Log;
  plot::Figure iso;
  iso.title = "dynamic modulus: isotherms and Black space";
  iso.height = 800;
  iso.add_panel();
  auto& it = iso.axes(0);
  it.xlabel = "frequency (Hz)", it.ylabel = "|E*| (Pa)", it.xscale = plot::Scale::Log, it.yscale = plot::Scale::Log;
  auto& black = iso.axes(1);
  black.xlabel = "|E*| (Pa)", black.ylabel = "phase angle (deg)", black.xscale = plot::Scale::Log;
  for (std::size_t i = 0; i < res.points.size();) {
    const double T = res.points[i].T_C;
    std::vector<double> fr, f, E, ph;
    for (; i < res.points.size() && (res.points[i].T_C == T || (std::isnan(T) && std::isnan(res.points[i].T_C))); ++i) {
      const auto& p = res.points[i];
      fr.push_back(p.f_Hz * std::pow(10.0, c.log_shift_fit[i])), f.push_back(p.f_Hz), E.push_back(p.r.E_star_Pa),
          ph.push_back(p.r.phase_deg);
    }
    const std::string name = std::isfinite(T) ? fmt::format("{:g} C", T) : "|E*|";
    top.add(name, fr, E, plot::Style::Markers);
    bottom.add(name, fr, ph, plot::Style::Markers);
    it.add(name, f, E, plot::Style::LineAndMarkers);
    black.add(name, E, ph, plot::Style::LineAndMarkers);
  }
  if (!c.fit_x.empty()) top.add("sigmoid", c.fit_x, c.fit_y, plot::Style::Line);
  if (!c.hx.empty()) top.add("Hirsch", c.hx, c.hy, plot::Style::Markers);
  fig.save(base + ".png");
  fig.save(base + ".svg");
  iso.save(base + "_isotherms.png");
  iso.save(base + "_isotherms.svg");
}

void run_dm(DmArgs& a) {
  dem::Engine e = lab::load_specimen(a.specimen, a.threads, a.tension);
  std::unique_ptr<deck::TemperatureBinder> b;
  if (!a.binder.model_file.empty())
    b = std::make_unique<deck::TemperatureBinder>(lab::load_binder_for(a.binder, a.sched.temperatures_C));
  std::filesystem::create_directories(a.out);
  const auto base = (std::filesystem::path(a.out) / a.name).string();
  if (b) fmt::print("binder {} ({}), mastic x {:g}\n", b->file, b->model.shift.describe(), b->mastic);
  const auto res = lab::run_schedule(e, b.get(), a.sched, [](const lab::SchedulePoint* p, const lab::InertiaCheck* c) {
    if (c)
      fmt::print("inertia check {:g} C {:g} Hz, {} steps a period: |E*| {} at the density factor, {} at twice it: "
                 "change {:+.3f} % (phase {:.2f} / {:.2f} deg)\n",
                 c->T_C, c->f_Hz, c->steps_per_period, sci(c->E1_Pa, 5), sci(c->E2_Pa, 5), 100 * c->change(), c->phase1_deg, c->phase2_deg);
    if (p)
      fmt::print("{:>6g} C {:>6g} Hz  |E*| {:>10}  phase {:>6.2f} deg  lateral rms {:.3g} Pa ({:.2f} % of the axial)  "
                 "{} cycles, dt {:.3g} s, density x {:.3g}\n",
                 p->T_C, p->f_Hz, sci(p->r.E_star_Pa, 4), p->r.phase_deg, p->r.lateral_rms_Pa,
                 100 * p->r.lateral_rms_Pa / p->r.stress_amplitude_Pa, p->cycles, p->r.dt, p->r.density_factor);
    std::fflush(stdout);
  });
  std::string csv = "temperature_C,frequency_Hz,E_star_Pa,phase_deg,log_shift,strain_amplitude,stress_amplitude_Pa,"
                    "lateral_rms_Pa,cycles,steps,dt_s,density_factor\n";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& p : res.points) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", cell(p.T_C), p.f_Hz, p.r.E_star_Pa, p.r.phase_deg, p.log_shift,
                       p.r.strain_amplitude, p.r.stress_amplitude_Pa, p.r.lateral_rms_Pa, p.cycles, p.r.steps, p.r.dt,
                       p.r.density_factor);
    rows.push_back({{"temperature_C", std::isfinite(p.T_C) ? nlohmann::ordered_json(p.T_C) : nlohmann::ordered_json()},
                    {"frequency_Hz", p.f_Hz}, {"E_star_Pa", p.r.E_star_Pa}, {"phase_deg", p.r.phase_deg},
                    {"log_shift", p.log_shift}, {"strain_amplitude", p.r.strain_amplitude},
                    {"stress_amplitude_Pa", p.r.stress_amplitude_Pa}, {"lateral_rms_Pa", p.r.lateral_rms_Pa},
                    {"lateral_stiffness_Pa", p.r.lateral_stiffness_Pa}, {"cycles", p.cycles}, {"steps", p.r.steps},
                    {"dt_s", p.r.dt}, {"density_factor", p.r.density_factor}});
  }
  nlohmann::ordered_json checks = nlohmann::ordered_json::array();
  for (const auto& c : res.checks)
    checks.push_back({{"temperature_C", std::isfinite(c.T_C) ? nlohmann::ordered_json(c.T_C) : nlohmann::ordered_json()},
                      {"frequency_Hz", c.f_Hz}, {"steps_per_period", c.steps_per_period}, {"E_star_Pa", c.E1_Pa}, {"E_star_Pa_density_x2", c.E2_Pa},
                      {"change", c.change()}, {"phase_deg", c.phase1_deg}, {"phase_deg_density_x2", c.phase2_deg}});
  const auto& t = a.sched.test;
  nlohmann::ordered_json j{{"specimen", a.specimen}, {"test", "dynamic modulus (AASHTO T 342 protocol, time domain)"},
                           {"binder_model", b ? b->file : ""}, {"mastic", a.binder.mastic},
                           {"strain_amplitude", t.strain_amplitude}, {"confinement_Pa", t.confinement_Pa},
                           {"steps_per_period", t.steps_per_period}, {"step_fraction", t.step_fraction}, {"damping", t.damping},
                           {"binder_tension", a.tension}, {"threads", a.threads}, {"seconds", res.seconds}, {"steps", res.steps},
                           {"inertia_checks", checks}, {"points", rows}};
  const Curves c = analyse(a, res, b.get(), j);
  j["units"] = {{"temperature_C", "C"}, {"frequency_Hz", "Hz"}, {"E_star_Pa", "Pa"}, {"phase_deg", "degrees (strain lags stress)"},
                {"log_shift", "log10 a(T)/a(Tref) of the binder model"}, {"strain_amplitude", "-"},
                {"stress_amplitude_Pa", "Pa"}, {"lateral_rms_Pa", "Pa"}, {"lateral_stiffness_Pa", "Pa"}, {"dt_s", "s"},
                {"density_factor", "x the specimen's densities"}, {"seconds", "s (wall)"}};
  write_file_atomic(base + ".csv", csv);
  write_file_atomic(base + ".json", j.dump(2) + "\n");
  write_file_atomic(base + ".units.json", j["units"].dump(2) + "\n");
  figures(base, res, c, b != nullptr);
  fmt::print("{} points, {} time steps (the inertia checks' included) in {:.1f} s wall: {:.1f} steps/s\n",
             res.points.size(), res.steps, res.seconds, static_cast<double>(res.steps) / res.seconds);
  fmt::print("wrote {0}.csv, .json, .units.json, .png, .svg, {0}_isotherms.png, .svg\n", base);
}
}  // namespace

void add_lab_command(CLI::App& app) {
  auto* lab = app.add_subcommand("lab", "Laboratory tests on a saved specimen (asbal specimen)");
  lab->require_subcommand(1);
  auto a = std::make_shared<DmArgs>();
  auto& o = a->sched;
  auto* dm = lab->add_subcommand("dynamic-modulus",
                                 "|E*| and phase angle under sinusoidal axial strain, lateral stresses servo-held "
                                 "(AASHTO T 342 temperatures, frequencies and cycle counts by default); with "
                                 "--binder-model the binder at each temperature, the master curve and the Hirsch curve");
  dm->add_option("specimen", a->specimen, "state file written by asbal specimen or a deck's SAVE")->required();
  dm->add_option("--binder-model", a->binder.model_file,
                 "Prony binder model (JSON, asbal rheology binder-model) setting the binder at each temperature; "
                 "without it one pass over the frequencies with the specimen's binder as saved")
      ->check(CLI::ExistingFile);
  dm->add_option("-T,--temperature,--temperatures", o.temperatures_C, "temperatures (C, a comma list), with --binder-model")
      ->delimiter(',')
      ->capture_default_str();
  dm->add_option("--mastic", a->binder.mastic, "binder moduli x this (the stiffening by the fines)")->capture_default_str();
  dm->add_option("--Tref", a->Tref_C, "reference temperature (C) of the sigmoid's shifts (one of the temperatures)")
      ->capture_default_str();
  dm->add_option("-f,--frequency", o.frequencies_Hz, "frequencies (Hz, a comma list), run in the order given")
      ->delimiter(',')->capture_default_str();
  dm->add_option("--cycles", o.cycles, "loading cycles at each frequency (0: T 342's 200, 200, 100, 20, 15, 15)")
      ->check(CLI::Range(0, 10000));
  dm->add_option("--fit-cycles", o.test.fit_cycles, "the last cycles fitted")->check(CLI::Range(1, 10000))->capture_default_str();
  dm->add_option("--amplitude", o.test.strain_amplitude, "axial strain amplitude, < 0.01 (T 342: 50-150e-6)")
      ->capture_default_str();
  dm->add_option("--steps-per-period", o.test.steps_per_period,
                 "time steps a loading period (the density is chosen for it, docs/lab.md)")
      ->capture_default_str();
  dm->add_option("--confinement", o.test.confinement_Pa, "lateral stress held (Pa, compression positive)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  dm->add_option("--servo-kp", o.test.servo_kp, "lateral servo: proportional gain (of the loop, 0..2)")->capture_default_str();
  dm->add_option("--servo-ki", o.test.servo_ki, "lateral servo: integral gain (of the loop, (0, 1])")->capture_default_str();
  dm->add_option("--damping", o.test.damping,
                 "mass-proportional damping, fraction of critical at the loading frequency (< 0: the specimen's)")
      ->check(CLI::Range(-1.0, 1.0))->capture_default_str();
  dm->add_option("--step-fraction", o.test.step_fraction,
                 "the quasi-static rule: the step 1/(N f) is this fraction of the critical step (0, 0.3]")
      ->capture_default_str();
  dm->add_option("--density-factor", o.test.density_factor,
                 "every density x this on top of the quasi-static rule's (the inertia check doubles it)")
      ->capture_default_str();
  dm->add_option("--inertia-tolerance", o.inertia_tolerance,
                 "largest change of |E*| the check accepts; beyond it the temperature's steps per period double")
      ->capture_default_str();
  dm->add_option("--max-doublings", o.max_doublings, "doublings of the steps per period the check may make (0-4)")
      ->capture_default_str();
  dm->add_option("--inertia-check-cycles", o.inertia_check_cycles,
                 "cycles of each of the two runs of the inertia check at the first frequency of each temperature (0: none)")
      ->capture_default_str();
  dm->add_flag("!--no-tension", a->tension, "keep ASBAL's no-tension rule for the binder (default: the bridge pulls)");
  dm->add_option("--threads", a->threads, "engine threads")->check(CLI::Range(1, 256));
  dm->add_option("--out", a->out, "output directory")->capture_default_str();
  dm->add_option("--name", a->name, "file name stem")->capture_default_str();
  dm->callback([a] { run_dm(*a); });
  add_lab_master_curve_command(lab);
}

}  // namespace asbal::cli
