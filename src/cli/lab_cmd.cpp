// asbal lab dynamic-modulus: the T 342 dynamic-modulus test on a saved specimen (src/lab/).
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "deck/state_file.hpp"
#include "lab/dynamic_modulus.hpp"
#include "plot/figure.hpp"

namespace asbal::cli {

namespace {
// AASHTO T 342: frequencies from the highest, and the cycles at each.
const std::vector<double> kT342Hz{25, 10, 5, 1, 0.5, 0.1};
const std::vector<int> kT342Cycles{200, 200, 100, 20, 15, 15};

struct DmArgs {
  std::string specimen, out = "out/lab", name = "dynamic_modulus";
  std::vector<double> freqs = kT342Hz;
  int cycles = 0;  // 0: the standard's count at each frequency
  lab::DynamicModulusOptions opt;
  bool tension = true;
  int threads = 1;
};

int t342_cycles(double f) {
  for (std::size_t i = 0; i < kT342Hz.size(); ++i)
    if (std::abs(f - kT342Hz[i]) < 1e-12) return kT342Cycles[i];
  return 10;
}

void run_dm(const DmArgs& a) {
  const auto st = deck::read_state_file(a.specimen);
  dem::Engine e(1, 1, 1, 1, 1, 1);
  e.deserialize(st.engine);
  e.set_threads(a.threads);
  e.set_binder_tension(a.tension);
  std::filesystem::create_directories(a.out);
  const auto base = (std::filesystem::path(a.out) / a.name).string();
  std::string csv = "frequency_Hz,E_star_Pa,phase_deg,strain_amplitude,stress_amplitude_Pa,lateral_rms_Pa,cycles,steps,dt_s\n";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::vector<double> fs, Es, ps;
  for (double f : a.freqs) {
    auto o = a.opt;
    o.frequency_Hz = f;
    o.cycles = a.cycles ? a.cycles : t342_cycles(f);
    o.fit_cycles = std::min(o.fit_cycles, o.cycles);
    const auto r = lab::dynamic_modulus(e, o);
    csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", f, r.E_star_Pa, r.phase_deg, r.strain_amplitude, r.stress_amplitude_Pa,
                       r.lateral_rms_Pa, o.cycles, r.steps, r.dt);
    rows.push_back({{"frequency_Hz", f}, {"E_star_Pa", r.E_star_Pa}, {"phase_deg", r.phase_deg},
                    {"strain_amplitude", r.strain_amplitude}, {"stress_amplitude_Pa", r.stress_amplitude_Pa},
                    {"lateral_rms_Pa", r.lateral_rms_Pa}, {"cycles", o.cycles}, {"steps", r.steps}, {"dt_s", r.dt}});
    fs.push_back(f), Es.push_back(r.E_star_Pa), ps.push_back(r.phase_deg);
    fmt::print("{:>8g} Hz  |E*| {:>11}  phase {:>6.2f} deg  (strain {:.3g}, {} cycles, lateral rms {:.3g} Pa)\n", f,
               sci(r.E_star_Pa, 4), r.phase_deg, r.strain_amplitude, o.cycles, r.lateral_rms_Pa);
  }
  write_file_atomic(base + ".csv", csv);
  nlohmann::ordered_json j{{"specimen", a.specimen}, {"test", "dynamic modulus (AASHTO T 342 protocol)"},
                           {"strain_amplitude", a.opt.strain_amplitude}, {"confinement_Pa", a.opt.confinement_Pa},
                           {"binder_tension", a.tension}, {"points", rows},
                           {"units", {{"frequency_Hz", "Hz"}, {"E_star_Pa", "Pa"}, {"phase_deg", "degrees (strain lags stress)"},
                                      {"strain_amplitude", "-"}, {"stress_amplitude_Pa", "Pa"}, {"lateral_rms_Pa", "Pa"},
                                      {"dt_s", "s"}}}};
  write_file_atomic(base + ".json", j.dump(2) + "\n");
  plot::Figure fig;
  fig.title = "dynamic modulus";
  fig.height = 800;
  fig.add_panel();
  auto& top = fig.axes(0);
  top.xlabel = "frequency (Hz)", top.ylabel = "|E*| (Pa)", top.xscale = plot::Scale::Log, top.yscale = plot::Scale::Log;
  top.add("|E*|", fs, Es, plot::Style::LineAndMarkers);
  auto& bottom = fig.axes(1);
  bottom.xlabel = "frequency (Hz)", bottom.ylabel = "phase angle (deg)", bottom.xscale = plot::Scale::Log;
  bottom.add("phase", fs, ps, plot::Style::LineAndMarkers);
  fig.save(base + ".png");
  fig.save(base + ".svg");
  fmt::print("wrote {}.csv, .json, .png, .svg\n", base);
}
}  // namespace

void add_lab_command(CLI::App& app) {
  auto* lab = app.add_subcommand("lab", "Laboratory tests on a saved specimen (asbal specimen)");
  lab->require_subcommand(1);
  auto a = std::make_shared<DmArgs>();
  auto* dm = lab->add_subcommand("dynamic-modulus",
                                 "|E*| and phase angle under sinusoidal axial strain, lateral stresses servo-held "
                                 "(AASHTO T 342 frequencies and cycle counts by default)");
  dm->add_option("specimen", a->specimen, "state file written by asbal specimen or a deck's SAVE")->required();
  dm->add_option("-f,--frequency", a->freqs, "frequencies (Hz), run in the order given")->check(CLI::PositiveNumber)
      ->capture_default_str();
  dm->add_option("--cycles", a->cycles, "loading cycles at each frequency (0: T 342's 200, 200, 100, 20, 15, 15)")
      ->check(CLI::Range(0, 10000));
  dm->add_option("--fit-cycles", a->opt.fit_cycles, "the last cycles fitted")->check(CLI::Range(1, 10000))->capture_default_str();
  dm->add_option("--amplitude", a->opt.strain_amplitude, "axial strain amplitude (T 342: 50-150e-6)")
      ->check(CLI::Range(1e-9, 0.0099999))->capture_default_str();
  dm->add_option("--steps-per-period", a->opt.steps_per_period, "time steps in a loading period, at least")
      ->check(CLI::Range(20, 100000))->capture_default_str();
  dm->add_option("--confinement", a->opt.confinement_Pa, "lateral stress held (Pa, compression positive)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  dm->add_option("--gain", a->opt.servo_gain, "lateral servo gain, velocity mode (1/(Pa s)); 0: the specimen's servo as saved")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  dm->add_flag("!--no-tension", a->tension, "keep ASBAL's no-tension rule for the binder (default: the bridge pulls)");
  dm->add_option("--threads", a->threads, "engine threads")->check(CLI::Range(1, 256));
  dm->add_option("--out", a->out, "output directory")->capture_default_str();
  dm->add_option("--name", a->name, "file name stem")->capture_default_str();
  dm->callback([a] { run_dm(*a); });
  add_lab_master_curve_command(lab);
  add_lab_flow_number_commands(lab);
}

}  // namespace asbal::cli
