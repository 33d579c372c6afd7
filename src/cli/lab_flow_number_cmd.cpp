// asbal lab flow-number | creep: the repeated-load (AASHTO T 378 flow number) and static creep tests on a
// saved specimen (src/lab/repeated_load.*, src/lab/creep.*).
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "lab/creep.hpp"
#include "lab/repeated_load.hpp"
#include "lab/test_setup.hpp"
#include "plot/figure.hpp"

namespace asbal::cli {

namespace {
using json = nlohmann::ordered_json;

struct SpecimenArgs {
  std::string specimen, out = "out/lab", name;
  lab::BinderAtTemperature binder;  // model_file empty: the specimen's binder as saved
  bool tension = true;
  int threads = 1;
};

// The specimen, its binder at the temperature when a model is given (lab/test_setup.hpp); the line
// saying which binder goes to the console and the JSON.
dem::Engine setup_specimen(const SpecimenArgs& a, std::string& binder_note) {
  std::optional<deck::TemperatureBinder> tb;
  if (!a.binder.model_file.empty()) tb = lab::load_binder_for(a.binder, {a.binder.temperature_C});  // before any work
  auto e = lab::load_specimen(a.specimen, a.threads, a.tension);
  binder_note = tb ? lab::set_binder_at(e, *tb, a.binder.temperature_C) : "the specimen's binder constants as saved";
  fmt::print("{}\n", binder_note);
  std::filesystem::create_directories(a.out);
  return e;
}

void add_specimen_options(CLI::App* c, SpecimenArgs& a, lab::PulseSchedule* s, double* density, lab::StressControlOptions* ctl) {
  c->add_option("specimen", a.specimen, "state file written by asbal specimen or a deck's SAVE")->required();
  if (s) {
    c->add_option("--load", s->load_s, "haversine pulse duration (s)")->capture_default_str();
    c->add_option("--rest", s->rest_s, "rest after each pulse (s)")->capture_default_str();
    c->add_option("--steps-per-pulse", s->steps_per_load, "time steps in a pulse (10-100000): dt = load/steps")->capture_default_str();
    c->add_option("--step-fraction", s->step_fraction, "the quasi-static rule: dt as a fraction of the critical step, "
                  "(0, 0.3]; the densities are set by it")->capture_default_str();
  }
  c->add_option("--density-factor", *density, "every density x this (on top of the quasi-static rule's; < 1: more quasi-static)")
      ->capture_default_str();
  c->add_option("--kappa", ctl->kappa, "axial stress control: fraction of the error corrected a step, (0, 1]")->capture_default_str();
  c->add_option("--beta", ctl->beta, "axial stress control: weight of a step's drift in its estimate, [0, 1]")->capture_default_str();
  c->add_option("--binder-model", a.binder.model_file, "Prony binder model (JSON) set on every binder pair at --temperature; "
                 "none: the specimen's binder as saved");
  c->add_option("-T,--temperature", a.binder.temperature_C, "test temperature (C), within the model's shift law")
      ->capture_default_str();
  c->add_option("--mastic", a.binder.mastic, "every binder modulus x this (stiffening by the fines)")->capture_default_str();
  c->add_flag("!--no-tension", a.tension, "keep ASBAL's no-tension rule for the binder (default: the bridge pulls)");
  c->add_option("--threads", a.threads, "engine threads")->check(CLI::Range(1, 256));
  c->add_option("--out", a.out, "output directory")->capture_default_str();
  c->add_option("--name", a.name, "file name stem")->capture_default_str();
}

const json kFlowUnits = {{"cycle", "-"}, {"time_s", "s"}, {"permanent_strain", "- (axial, compression positive)"},
                         {"strain_rate_per_cycle", "1/cycle (dεp/dN, central differences)"}, {"peak_strain", "-"},
                         {"resilient_strain", "-"}, {"peak_stress_Pa", "Pa (axial, above the confinement)"},
                         {"stress_error_Pa", "Pa (largest |σ33 - target| in the cycle)"},
                         {"lateral_error_Pa", "Pa (largest |σ11, σ22 - target|)"}, {"coordination", "-"},
                         {"francken_strain", "- (the fit at the cycle)"}};

std::string flow_csv(const lab::RepeatedLoadResult& r) {
  std::string csv;
  for (const auto& [k, v] : kFlowUnits.items()) csv += (csv.empty() ? "" : ",") + k;
  csv += "\n";
  const auto rate = lab::permanent_strain_rate(r.cycles);
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const auto& c = r.cycles[i];
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", c.cycle, c.time_s, c.permanent_strain, rate[i], c.peak_strain,
                       c.resilient_strain, c.peak_stress_Pa, c.stress_error_Pa, c.lateral_error_Pa, c.coordination,
                       r.flow ? r.flow->fit.strain(c.cycle) : 0.0);
  }
  return csv;
}

struct FlowArgs : SpecimenArgs {
  lab::RepeatedLoadOptions opt;
  int write_every = 10;
};

void run_flow(FlowArgs& a) {
  std::string binder_note;
  auto e = setup_specimen(a, binder_note);
  const auto base = (std::filesystem::path(a.out) / a.name).string();
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  bool said = false;
  const auto r = lab::repeated_load(e, a.opt, [&](const lab::RepeatedLoadResult& p) {
    const auto& c = p.cycles.back();
    if (!said) {
      said = true;
      fmt::print("time step {:.4g} s ({} steps a cycle), densities x {:.4g}; axial stiffness over a step {} Pa; lowest "
                 "specimen frequency about {:.3g} Hz against the pulse's {:.3g} Hz\n", p.dt, p.steps_per_cycle, p.density_factor,
                 sci(p.stiffness_Pa, 4), p.lowest_frequency_Hz, 1 / a.opt.schedule.load_s);
      if (p.lowest_frequency_Hz < 3 / a.opt.schedule.load_s)
        fmt::print(stderr, "warning: the specimen's lowest frequency (about {:.3g} Hz) is not well above the pulse's ({:.3g} "
                   "Hz): inertia is part of the response; a lower --density-factor (x 1/4 doubles the frequency) or more "
                   "--steps-per-pulse makes it more quasi-static\n", p.lowest_frequency_Hz, 1 / a.opt.schedule.load_s);
    }
    if (c.cycle % a.write_every == 0 || !p.stop_reason.empty()) {
      write_file_atomic(base + ".csv", flow_csv(p));  // whole rows so far: a stopped run keeps them
      fmt::print("cycle {:>5}  permanent strain {:.5f}  resilient {:.3g}  peak stress {}  error {} Pa  ({:.0f} s)\n",
                 c.cycle, c.permanent_strain, c.resilient_strain, sci(c.peak_stress_Pa, 4), sci(c.stress_error_Pa, 3),
                 wall());
      std::fflush(stdout);
    }
  });
  write_file_atomic(base + ".csv", flow_csv(r));
  const auto& last = r.cycles.back();
  const auto rates = lab::permanent_strain_rate(r.cycles);
  const auto smallest_rate = static_cast<std::size_t>(std::min_element(rates.begin(), rates.end()) - rates.begin());
  bool monotonic = true;
  for (std::size_t i = 1; i < r.cycles.size(); ++i) monotonic = monotonic && r.cycles[i].permanent_strain >= r.cycles[i - 1].permanent_strain;
  json j{{"specimen", a.specimen}, {"test", "repeated load, flow number (AASHTO T 378 protocol)"}, {"binder", binder_note},
         {"temperature_C", a.binder.model_file.empty() ? json(nullptr) : json(a.binder.temperature_C)},
         {"deviator_Pa", a.opt.deviator_Pa}, {"confinement_Pa", a.opt.confinement_Pa}, {"contact_stress_Pa", a.opt.contact_Pa},
         {"load_s", a.opt.schedule.load_s}, {"rest_s", a.opt.schedule.rest_s}, {"dt_s", r.dt},
         {"steps_per_cycle", r.steps_per_cycle}, {"density_factor", r.density_factor},
         {"axial_stiffness_Pa", r.stiffness_Pa}, {"lowest_frequency_Hz", r.lowest_frequency_Hz},
         {"cycles", last.cycle}, {"stop", r.stop_reason}, {"final_permanent_strain", last.permanent_strain},
         {"permanent_strain_monotonic", monotonic},
         {"smallest_measured_rate_cycle", r.cycles[smallest_rate].cycle}};
  if (r.flow) {
    j["francken"] = {{"A", r.flow->fit.A}, {"B", r.flow->fit.B}, {"C", r.flow->fit.C}, {"D", r.flow->fit.D},
                     {"rms_strain", r.flow->rms}, {"model", "εp = A N^B + C (exp(D N) - 1)"}};
    j["flow_number"] = r.flow->flow_number ? json(*r.flow->flow_number) : json(nullptr);
  }
  j["units"] = kFlowUnits;
  write_file_atomic(base + ".json", j.dump(2) + "\n");
  write_file_atomic(base + ".units.json", kFlowUnits.dump(2) + "\n");

  std::vector<double> N, ep, fit;
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    N.push_back(r.cycles[i].cycle), ep.push_back(r.cycles[i].permanent_strain);
    if (r.flow) fit.push_back(r.flow->fit.strain(r.cycles[i].cycle));
  }
  plot::Figure fig;
  fig.title = "repeated load: permanent axial strain";
  fig.height = 800;
  fig.add_panel();
  auto& top = fig.axes(0);
  top.xlabel = "cycles", top.ylabel = "permanent axial strain (-)";
  top.add("measured", N, ep, plot::Style::Markers);
  if (r.flow) top.add("Francken fit", N, fit);
  auto& bottom = fig.axes(1);
  bottom.xlabel = "cycles", bottom.ylabel = "strain rate (1/cycle)", bottom.yscale = plot::Scale::Log;
  bottom.add("dεp/dN", N, rates, plot::Style::LineAndMarkers);
  if (r.flow) {
    std::vector<double> fr;
    for (double n : N) fr.push_back(r.flow->fit.rate(n));
    bottom.add("Francken dεp/dN", N, fr);
  }
  fig.save(base + ".png");
  fig.save(base + ".svg");
  fmt::print("{} cycles (stopped on {}), permanent strain {:.5f}, {:.0f} s wall\n", last.cycle, r.stop_reason,
             last.permanent_strain, wall());
  if (r.flow) {
    const auto& f = r.flow->fit;
    fmt::print("Francken: A {} B {:.4f} C {} D {} (rms {}); flow number {}\n", sci(f.A, 4), f.B, sci(f.C, 4), sci(f.D, 4),
               sci(r.flow->rms, 3), r.flow->flow_number ? fmt::format("{:.1f}", *r.flow->flow_number) : "none (no tertiary flow)");
  }
  fmt::print("smallest measured rate dεp/dN {} at cycle {}{}\n", sci(rates[smallest_rate], 4), r.cycles[smallest_rate].cycle,
             smallest_rate + 1 == r.cycles.size() ? " (the last: the rate still falls, no tertiary flow measured)" : "");
  fmt::print("wrote {}.csv, .json, .units.json, .png, .svg\n", base);
}

struct CreepArgs : SpecimenArgs {
  lab::CreepOptions opt;
};

void run_creep(CreepArgs& a) {
  std::string binder_note;
  auto e = setup_specimen(a, binder_note);
  const auto base = (std::filesystem::path(a.out) / a.name).string();
  const auto r = lab::creep(e, a.opt);
  const json units{{"t_s", "s"}, {"axial_strain", "- (compression positive)"}, {"lateral_strain", "- (mean of e11, e22)"},
                   {"axial_stress_Pa", "Pa (above the confinement)"}, {"D_per_Pa", "1/Pa (ε(t)/σ0)"}};
  std::string csv = "t_s,axial_strain,lateral_strain,axial_stress_Pa,D_per_Pa\n";
  std::vector<double> t, D;
  for (const auto& s : r.samples) {
    csv += fmt::format("{},{},{},{},{}\n", s.t_s, s.axial_strain, s.lateral_strain, s.axial_stress_Pa, s.compliance_per_Pa);
    t.push_back(s.t_s), D.push_back(s.compliance_per_Pa);
  }
  write_file_atomic(base + ".csv", csv);
  json j{{"specimen", a.specimen}, {"test", "static creep"}, {"binder", binder_note},
         {"temperature_C", a.binder.model_file.empty() ? json(nullptr) : json(a.binder.temperature_C)}, {"stress_Pa", a.opt.stress_Pa},
         {"confinement_Pa", a.opt.confinement_Pa}, {"duration_s", a.opt.duration_s}, {"dt_s", r.dt}, {"steps", r.steps},
         {"density_factor", r.density_factor}, {"axial_stiffness_Pa", r.stiffness_Pa},
         {"lowest_frequency_Hz", r.lowest_frequency_Hz}, {"final_D_per_Pa", r.samples.back().compliance_per_Pa},
         {"units", units}};
  write_file_atomic(base + ".json", j.dump(2) + "\n");
  write_file_atomic(base + ".units.json", units.dump(2) + "\n");
  plot::Figure fig;
  fig.title = "creep compliance";
  auto& ax = fig.add_panel();
  ax.xlabel = "time (s)", ax.ylabel = "D(t) (1/Pa)", ax.xscale = plot::Scale::Log, ax.yscale = plot::Scale::Log;
  ax.add("D(t)", t, D, plot::Style::LineAndMarkers);
  fig.save(base + ".png");
  fig.save(base + ".svg");
  fmt::print("creep at {} Pa for {} s ({} steps of {:.4g} s): D = {} 1/Pa at the end\nwrote {}.csv, .json, .units.json, "
             ".png, .svg\n", sci(a.opt.stress_Pa, 4), a.opt.duration_s, r.steps, r.dt, sci(r.samples.back().compliance_per_Pa, 4),
             base);
}
}  // namespace

void add_lab_flow_number_commands(CLI::App* lab) {
  auto f = std::make_shared<FlowArgs>();
  f->name = "flow_number";
  auto* fn = lab->add_subcommand("flow-number",
                                 "repeated haversine axial stress pulses (AASHTO T 378): permanent strain against cycles, "
                                 "the flow number from a Francken fit; stops at --cycles or --max-strain");
  add_specimen_options(fn, *f, &f->opt.schedule, &f->opt.schedule.density_factor, &f->opt.schedule.control);
  fn->add_option("--deviator", f->opt.deviator_Pa, "haversine peak axial stress above the confinement (Pa)")->capture_default_str();
  fn->add_option("--confinement", f->opt.confinement_Pa, "confining stress on all three axes (Pa, compression positive)")
      ->capture_default_str();
  fn->add_option("--contact-stress", f->opt.contact_Pa, "axial stress above the confinement kept during the rest (Pa)")
      ->capture_default_str();
  fn->add_option("--cycles", f->opt.max_cycles, "stop after so many cycles")->capture_default_str();
  fn->add_option("--max-strain", f->opt.max_strain, "stop when the permanent axial strain reaches this")->capture_default_str();
  fn->add_option("--seating-steps", f->opt.seating_steps, "time steps at the rest stresses before the first pulse")
      ->capture_default_str();
  fn->add_option("--write-every", f->write_every, "rewrite the CSV every so many cycles")->check(CLI::Range(1, 100000))
      ->capture_default_str();
  fn->callback([f] { run_flow(*f); });

  auto c = std::make_shared<CreepArgs>();
  c->name = "creep";
  auto* cr = lab->add_subcommand("creep", "static creep: constant axial stress from t = 0, creep compliance D(t) = ε(t)/σ0");
  add_specimen_options(cr, *c, nullptr, &c->opt.density_factor, &c->opt.control);
  cr->add_option("--stress", c->opt.stress_Pa, "axial stress σ0 above the confinement (Pa)")->capture_default_str();
  cr->add_option("--confinement", c->opt.confinement_Pa, "confining stress on all three axes (Pa)")->capture_default_str();
  cr->add_option("--duration", c->opt.duration_s, "test duration (s)")->capture_default_str();
  cr->add_option("--dt", c->opt.dt_s, "time step (s); the densities are set by the quasi-static rule")->capture_default_str();
  cr->add_option("--step-fraction", c->opt.step_fraction, "the rule: dt as a fraction of the critical step, (0, 0.3]")
      ->capture_default_str();
  cr->add_option("--samples-per-decade", c->opt.samples_per_decade, "samples per decade of time")->capture_default_str();
  cr->callback([c] { run_creep(*c); });
}

}  // namespace asbal::cli
