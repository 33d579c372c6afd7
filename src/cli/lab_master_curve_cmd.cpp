// asbal lab master-curve: |E*| and phase angle over temperatures and frequencies in the frequency
// domain (src/freq/frequency_test.hpp), the sigmoid fit and the Hirsch curve (src/lab/master_curve.hpp).
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "cli/rheology_shift_options.hpp"
#include "deck/post.hpp"
#include "deck/state_file.hpp"
#include "freq/frequency_test.hpp"
#include "lab/master_curve.hpp"
#include "lab/test_setup.hpp"
#include "plot/figure.hpp"
#include "rheology/binder_model.hpp"

namespace asbal::cli {

namespace {
struct McArgs {
  std::string specimen, out = "out/lab", name = "master_curve", method = "frequency", binder_model, lateral = "free";
  std::string solver = "auto";
  freq::FrequencyTest test;
  ShiftLawOptions shift;
  bool tension = true;
  bool binder_at_temperature = false;
  std::string compare;  // a lab dynamic-modulus CSV
  double mastic = 1;
};

bool covers(const rheology::ShiftLaw& law, const std::vector<double>& temperatures_C, double Tref_C) {
  try {
    for (double T : temperatures_C) (void)law.log_shift(T, Tref_C);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

void run_mc(McArgs& a) {
  auto& t = a.test;
  std::string shift_note;
  rheology::BinderModel model;
  const bool have_model = !a.binder_model.empty();
  if (have_model) model = rheology::read_binder_model(a.binder_model);
  if (a.shift.given()) {
    t.shift = a.shift.resolve(), shift_note = "from the options";
  } else if (have_model && covers(model.shift, t.temperatures_C, t.Tref_C)) {
    t.shift = model.shift, shift_note = "of " + a.binder_model;
  } else {
    t.shift = a.shift.resolve(), shift_note = "AAB-1's (WLF above -11.6 C, Arrhenius below)";
  }
  t.lateral = a.lateral == "fixed" ? freq::Lateral::Fixed : freq::Lateral::Free;
  t.sweep.solver = a.solver == "direct"      ? freq::SweepSolver::Direct
                   : a.solver == "iterative" ? freq::SweepSolver::Iterative
                                             : freq::SweepSolver::Auto;
  const auto st = deck::read_state_file(a.specimen);
  dem::Engine e(1, 1, 1, 1, 1, 1);
  e.deserialize(st.engine);
  e.set_binder_tension(a.tension);
  std::string binder_note = "the specimen's binder constants as saved, taken to hold at the reference";
  if (a.binder_at_temperature) {  // as lab dynamic-modulus sets it; the shift law carries it to each temperature
    if (!have_model) throw std::invalid_argument("--binder-at-temperature: give the binder model (--binder-model FILE)");
    const auto b = lab::load_binder_for({a.binder_model, t.Tref_C, a.mastic}, t.temperatures_C);
    binder_note = lab::set_binder_at(e, b, t.Tref_C);
    t.shift = b.model.shift, shift_note = "of " + a.binder_model;
  }
  const auto r = freq::frequency_test(e, t);
  const auto& s = r.sweep;
  fmt::print("specimen {}: {} particles, {} contacts with stiffness, {} rattlers, {} held, {} unknowns\n", a.specimen,
             e.particle_count(), r.contacts, s.rattlers, s.held, s.dofs);
  fmt::print("shift law {}; reference {:g} C; {}\n", shift_note, t.Tref_C, binder_note);
  std::filesystem::create_directories(a.out);
  const auto base = (std::filesystem::path(a.out) / a.name).string();
  std::string csv = "temperature_C,frequency_Hz,log_shift,reduced_frequency_Hz,E_star_Pa,phase_deg,nu_real,nu_imag,residual,direct\n";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::vector<lab::ModulusPoint> mp;
  for (const auto& p : r.points) {
    const double fr = p.f_Hz * std::pow(10.0, p.log_shift);
    csv += fmt::format("{},{},{},{},{},{},{},{},{:.3g},{}\n", p.T_C, p.f_Hz, p.log_shift, fr, p.E_star_Pa, p.phase_deg, p.nu.real(),
                       p.nu.imag(), p.residual, p.direct ? 1 : 0);
    rows.push_back({{"temperature_C", p.T_C}, {"frequency_Hz", p.f_Hz}, {"log_shift", p.log_shift}, {"reduced_frequency_Hz", fr},
                    {"E_star_Pa", p.E_star_Pa}, {"phase_deg", p.phase_deg}, {"nu_real", p.nu.real()}, {"nu_imag", p.nu.imag()},
                    {"residual", p.residual}, {"direct", p.direct}});
    mp.push_back({p.T_C, p.f_Hz, p.E_star_Pa});
    fmt::print("{:>6g} C {:>6g} Hz  |E*| {:>10}  phase {:>6.2f} deg  nu {:.3f}\n", p.T_C, p.f_Hz, sci(p.E_star_Pa, 4), p.phase_deg,
               p.nu.real());
  }
  write_file_atomic(base + ".csv", csv);
  nlohmann::ordered_json j{{"specimen", a.specimen}, {"test", "dynamic modulus in the frequency domain (linearised specimen)"},
                           {"method", a.method}, {"lateral", a.lateral}, {"reference_C", t.Tref_C},
                           {"initial_stress", t.initial_stress}, {"inertia", t.sweep.inertia}, {"binder_tension", a.tension},
                           {"solver", {{"unknowns", s.dofs}, {"rattlers", s.rattlers}, {"held", s.held}, {"basis", s.basis},
                                       {"factorisations", s.factorisations}, {"enrichments", s.enrichments},
                                       {"shift_solver", s.iterative ? "iterative" : "direct"},
                                       {"cg_iterations", s.iterations}, {"real_solves", s.solves},
                                       {"coarse_unknowns", s.coarse},
                                       {"direct_solves", s.direct_solves}, {"tolerance", t.sweep.tolerance},
                                       {"seconds", s.seconds_total + r.seconds_linearise}}},
                           {"points", rows}};
  // the sigmoid, where the grid allows it (points at Tref, at least five)
  std::vector<double> fit_x, fit_y;
  try {
    const auto fit = lab::fit_sigmoid(mp, t.Tref_C);
    j["sigmoid"] = {{"delta", fit.curve.delta}, {"alpha", fit.curve.alpha}, {"beta", fit.curve.beta}, {"gamma", fit.curve.gamma},
                    {"temperatures_C", fit.temperatures_C}, {"log_shifts", fit.log_shifts}, {"rms_relative", fit.rms_relative}};
    fmt::print("sigmoid: delta {:.4g} alpha {:.4g} beta {:.4g} gamma {:.4g}, rms {:.2f} %\n", fit.curve.delta, fit.curve.alpha,
               fit.curve.beta, fit.curve.gamma, 100 * fit.rms_relative);
    for (int k = 0; k <= 60; ++k) {
      const double lf = -8 + 16.0 * k / 60;
      fit_x.push_back(std::pow(10.0, lf)), fit_y.push_back(std::pow(10.0, fit.curve.log10_E(lf)));
    }
  } catch (const std::invalid_argument& ex) {
    fmt::print("no sigmoid fit: {}\n", ex.what());
  }
  // Hirsch from the binder model's |G*| = |E*|/3 and the specimen's VMA, VFA
  double vma = 0, vfa = 0;
  std::vector<double> hx, hy;
  if (have_model && lab::specimen_volumetrics(a.specimen, vma, vfa)) {
    nlohmann::ordered_json h = nlohmann::ordered_json::array();
    for (const auto& p : r.points) {
      if (!covers(model.shift, {p.T_C}, model.reference_C)) continue;  // outside its law
      const double G = std::abs(model.complex_modulus(2 * M_PI * p.f_Hz, p.T_C)) / 3;
      const auto hz = lab::hirsch(G, vma, vfa);
      h.push_back({{"temperature_C", p.T_C}, {"frequency_Hz", p.f_Hz}, {"E_star_Pa", hz.E_star_Pa}, {"phase_deg", hz.phase_deg},
                   {"ratio_model_to_hirsch", p.E_star_Pa / hz.E_star_Pa}});
      hx.push_back(p.f_Hz * std::pow(10.0, p.log_shift)), hy.push_back(hz.E_star_Pa);
    }
    j["hirsch"] = {{"VMA_pct", vma}, {"VFA_pct", vfa}, {"binder_model", a.binder_model}, {"points", h}};
  }
  j["units"] = {{"temperature_C", "C"}, {"frequency_Hz", "Hz"}, {"log_shift", "log10 a(T)/a(Tref)"},
                {"reduced_frequency_Hz", "Hz at Tref"}, {"E_star_Pa", "Pa"}, {"phase_deg", "degrees (strain lags stress)"},
                {"nu", "-"}, {"residual", "relative, of the linear solve"}};
  write_file_atomic(base + ".json", j.dump(2) + "\n");
  write_file_atomic(base + ".units.json", j["units"].dump(2) + "\n");
  // the time-domain test's points beside these: a table of both and their differences
  std::vector<std::array<double, 4>> td;  // T, f, |E*|, phase of the matched rows
  if (!a.compare.empty()) {
    const auto cs = deck::read_csv_series(a.compare);
    const auto &cT = cs.at("temperature_C", a.compare), &cf = cs.at("frequency_Hz", a.compare);
    const auto &cE = cs.at("E_star_Pa", a.compare), &cp = cs.at("phase_deg", a.compare);
    std::string cmp = "temperature_C,frequency_Hz,E_time_Pa,E_frequency_Pa,E_difference_pct,phase_time_deg,phase_frequency_deg,"
                      "phase_difference_deg\n";
    for (std::size_t k = 0; k < cs.rows(); ++k)
      for (const auto& p : r.points) {
        if (std::abs(p.T_C - cT[k]) > 1e-9 || std::abs(p.f_Hz - cf[k]) > 1e-9 * p.f_Hz) continue;
        cmp += fmt::format("{},{},{},{},{:.3f},{},{},{:.3f}\n", p.T_C, p.f_Hz, cE[k], p.E_star_Pa, 100 * (p.E_star_Pa / cE[k] - 1),
                           cp[k], p.phase_deg, p.phase_deg - cp[k]);
        td.push_back({p.T_C, p.f_Hz * std::pow(10.0, p.log_shift), cE[k], cp[k]});
      }
    if (td.empty()) throw std::invalid_argument(fmt::format("--compare {}: no row at this run's temperatures and frequencies", a.compare));
    write_file_atomic(base + "_compare.csv", cmp);
    fmt::print("{} points beside {}: {}_compare.csv\n", td.size(), a.compare, base);
  }
  plot::Figure fig;
  fig.title = "master curve (frequency domain)";
  fig.height = 800;
  fig.add_panel();
  auto& top = fig.axes(0);
  top.xlabel = "reduced frequency (Hz)", top.ylabel = "|E*| (Pa)", top.xscale = plot::Scale::Log, top.yscale = plot::Scale::Log;
  auto& bottom = fig.axes(1);
  bottom.xlabel = "reduced frequency (Hz)", bottom.ylabel = "phase angle (deg)", bottom.xscale = plot::Scale::Log;
  const std::size_t nf = t.frequencies_Hz.size();
  for (std::size_t k = 0; k < t.temperatures_C.size(); ++k) {
    std::vector<double> x, y, ph;
    for (std::size_t i = 0; i < nf; ++i) {
      const auto& p = r.points[k * nf + i];
      x.push_back(p.f_Hz * std::pow(10.0, p.log_shift)), y.push_back(p.E_star_Pa), ph.push_back(p.phase_deg);
    }
    top.add(fmt::format("{:g} C", t.temperatures_C[k]), x, y, plot::Style::Markers);
    bottom.add(fmt::format("{:g} C", t.temperatures_C[k]), x, ph, plot::Style::LineAndMarkers);
  }
  if (!td.empty()) {
    std::vector<double> x, y, ph;
    for (const auto& q : td) x.push_back(q[1]), y.push_back(q[2]), ph.push_back(q[3]);
    top.add("time domain", x, y, plot::Style::Markers);
    bottom.add("time domain", x, ph, plot::Style::Markers);
  }
  if (!fit_x.empty()) top.add("sigmoid", fit_x, fit_y, plot::Style::Line);
  if (!hx.empty()) top.add("Hirsch", hx, hy, plot::Style::Markers);
  fig.save(base + ".png");
  fig.save(base + ".svg");
  if (s.iterative)
    fmt::print("{} points in {:.2f} s (linearise {:.2f} s, {} shifts preconditioned {:.2f} s (coarse level {} unknowns), {} "
               "real solves in {} conjugate-gradient iterations {:.2f} s, basis {})\n", r.points.size(),
               s.seconds_total + r.seconds_linearise, r.seconds_linearise, s.factorisations, s.seconds_factor, s.coarse,
               s.solves, s.iterations, s.seconds_solve, s.basis);
  else
    fmt::print("{} points in {:.2f} s (linearise {:.2f} s, {} factorisations {:.2f} s, basis {}, {} direct)\n", r.points.size(),
               s.seconds_total + r.seconds_linearise, r.seconds_linearise, s.factorisations, s.seconds_factor, s.basis,
               s.direct_solves);
  fmt::print("wrote {}.csv, .json, .units.json, .png, .svg\n", base);
}
}  // namespace

void add_lab_master_curve_command(CLI::App* lab) {
  auto a = std::make_shared<McArgs>();
  auto* mc = lab->add_subcommand("master-curve",
                                 "|E*|, phase angle and Poisson's ratio of the linearised specimen over temperatures and "
                                 "frequencies (AASHTO T 342's grid by default), solved in the frequency domain; the sigmoid "
                                 "fit and the Hirsch curve");
  mc->add_option("specimen", a->specimen, "state file written by asbal specimen or a deck's SAVE")->required();
  mc->add_option("--method", a->method, "frequency: the linearised specimen (the time-domain test is lab dynamic-modulus)")
      ->check(CLI::IsMember({"frequency"}))->capture_default_str();
  mc->add_option("-T,--temperature", a->test.temperatures_C, "temperatures (C)")->capture_default_str();
  mc->add_option("-f,--frequency", a->test.frequencies_Hz, "frequencies (Hz)")->check(CLI::PositiveNumber)->capture_default_str();
  mc->add_option("--Tref", a->test.Tref_C, "temperature (C) of the specimen's binder constants")->capture_default_str();
  mc->add_option("--binder-model", a->binder_model,
                 "binder model file (asbal rheology prony --master): its shift law, and its |G*| for the Hirsch curve")
      ->check(CLI::ExistingFile);
  add_shift_law_options(mc, a->shift);
  mc->add_option("--lateral", a->lateral, "free: lateral stresses zero (uniaxial |E*|); fixed: lateral strains zero (C33)")
      ->check(CLI::IsMember({"free", "fixed"}))->capture_default_str();
  mc->add_flag("--initial-stress", a->test.initial_stress, "keep the geometric term of the forces the contacts carry");
  mc->add_flag("--inertia", a->test.sweep.inertia, "add the inertia term -w^2 M (where the time-domain test stops being quasi-static)");
  mc->add_option("--tolerance", a->test.sweep.tolerance, "relative residual every point must reach")
      ->check(CLI::Range(1e-14, 1e-2))->capture_default_str();
  mc->add_option("--shifts-per-decade", a->test.sweep.shifts_per_decade, "real shifts factored per decade of the binder modulus")
      ->check(CLI::Range(0.1, 10.0))->capture_default_str();
  mc->add_option("--solver", a->solver,
                 "the real shifted systems: direct (CHOLMOD), iterative (preconditioned conjugate gradients, memory linear "
                 "in the size), auto (direct up to 20,000 unknowns)")
      ->check(CLI::IsMember({"auto", "direct", "iterative"}))->capture_default_str();
  mc->add_flag("--binder-at-temperature", a->binder_at_temperature,
              "set the specimen's binder from --binder-model at --Tref (its Prony series, CONSTANTS FILM), as lab "
              "dynamic-modulus does at each temperature; the model's shift law moves it to the others");
  mc->add_option("--mastic", a->mastic, "with --binder-at-temperature: every binder modulus x this (the fines' stiffening)")
      ->check(CLI::Range(0.01, 1000.0))->capture_default_str();
  mc->add_option("--compare", a->compare,
                 "a lab dynamic-modulus CSV: its points in the figure and NAME_compare.csv (both methods, differences in % "
                 "and degrees)")->check(CLI::ExistingFile);
  mc->add_flag("!--no-tension", a->tension, "keep ASBAL's no-tension rule for the binder (default: the bridge pulls)");
  mc->add_option("--out", a->out, "output directory")->capture_default_str();
  mc->add_option("--name", a->name, "file name stem")->capture_default_str();
  mc->callback([a] { run_mc(*a); });
}

}  // namespace asbal::cli
