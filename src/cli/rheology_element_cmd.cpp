// asbal rheology schedule | sweep: the Chapter 2 elements under the strain-rate schedule and in a
// frequency sweep, written as CSV with PNG and SVG plots (Figures 2.4–2.6 and 2.8–2.10).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/os.h>
#include <nlohmann/json.hpp>

#include "cli/validators.hpp"
#include "cli/commands.hpp"
#include "plot/figure.hpp"
#include "rheology/element_sets.hpp"
#include "rheology/schedule.hpp"

namespace asbal::cli {
namespace {

namespace rh = asbal::rheology;

// How the element(s) are chosen: a named set, a dissertation figure, or parameters.
struct ElementChoice {
  std::string set, figure, element;
  double E1 = 0, eta1 = 0, E2 = 0, eta2 = 0;
};

void add_element_options(CLI::App& cmd, ElementChoice& c, const std::string& figures) {
  auto* set = cmd.add_option("--set", c.set,
                             "Named parameter set: Table 2.1 maxwell1..3, kelvin1..3, burgers1..3; "
                             "Table 2.3 maxwell, kelvin, burgers");
  auto* fig = cmd.add_option("--figure", c.figure, "Reproduce a dissertation figure (" + figures + ") with its three sets");
  auto* el = cmd.add_option("--element", c.element, "Element given by parameters: maxwell, kelvin or burgers")
                 ->check(CLI::IsMember({"maxwell", "kelvin", "burgers"}));
  cmd.add_option("--E1", c.E1, "Spring modulus E (Maxwell, Kelvin) or Maxwell spring E1 (Burgers), Pa")->needs(el);
  cmd.add_option("--eta1", c.eta1, "Dashpot viscosity eta (Maxwell, Kelvin) or Maxwell dashpot eta1 (Burgers), Pa.s")->needs(el);
  cmd.add_option("--E2", c.E2, "Kelvin spring E2 of a Burgers element, Pa")->needs(el);
  cmd.add_option("--eta2", c.eta2, "Kelvin dashpot eta2 of a Burgers element, Pa.s")->needs(el);
  set->excludes(fig)->excludes(el);
  fig->excludes(el);
}

struct Chosen {
  std::string title;
  std::vector<rh::NamedSet> sets;
};

std::string element_title(const std::string& kind) {
  return kind == "maxwell" ? "Maxwell" : kind == "kelvin" ? "Kelvin-Voigt" : "Burgers";
}

Chosen choose(const ElementChoice& c, bool schedule) {
  if (!c.set.empty()) {
    const auto& s = rh::element_set(c.set);
    return {s.description, {s}};
  }
  if (!c.figure.empty()) {
    const std::vector<std::string> names = schedule ? std::vector<std::string>{"2.4", "2.5", "2.6"}
                                                    : std::vector<std::string>{"2.8", "2.9", "2.10"};
    const char* kinds[] = {"maxwell", "kelvin", "burgers"};
    for (std::size_t i = 0; i < 3; ++i) {
      if (c.figure != names[i]) continue;
      Chosen out;
      if (schedule) {
        out.title = fmt::format("Figure {} Response of {} element (Table 2.1)", c.figure, element_title(kinds[i]));
        for (int k = 1; k <= 3; ++k) out.sets.push_back(rh::element_set(fmt::format("{}{}", kinds[i], k)));
      } else {
        out.title = fmt::format("Figure {} Complex moduli of {} element (Table 2.3)", c.figure, element_title(kinds[i]));
        out.sets.push_back(rh::element_set(kinds[i]));
      }
      return out;
    }
    throw std::runtime_error(fmt::format("--figure {}: expected one of {}, {} or {}", c.figure, names[0], names[1], names[2]));
  }
  if (c.element.empty()) throw std::runtime_error("choose the element: --set NAME, --figure N or --element KIND with its parameters");
  rh::Element e;
  std::string desc;
  if (c.element == "burgers") {
    e = rh::Burgers{c.E1, c.eta1, c.E2, c.eta2};
    desc = fmt::format("Burgers: E1={:g} Pa, eta1={:g} Pa.s, E2={:g} Pa, eta2={:g} Pa.s", c.E1, c.eta1, c.E2, c.eta2);
  } else {
    if (c.E2 != 0 || c.eta2 != 0) throw std::runtime_error("--E2 and --eta2 apply only to --element burgers");
    if (c.element == "maxwell") e = rh::Maxwell{c.E1, c.eta1};
    else e = rh::Kelvin{c.E1, c.eta1};
    desc = fmt::format("{}: E={:g} Pa, eta={:g} Pa.s", element_title(c.element), c.E1, c.eta1);
  }
  try {
    rh::validate(e);
  } catch (const std::invalid_argument& ex) {
    throw std::runtime_error(fmt::format("{} (give it with --E1, --eta1{})", ex.what(), c.element == "burgers" ? ", --E2, --eta2" : ""));
  }
  return {desc, {rh::NamedSet{c.element, desc, e}}};
}

std::string default_prefix(const ElementChoice& c, const char* what) {
  if (!c.figure.empty()) return fmt::format("figure_{}", c.figure);
  if (!c.set.empty()) return fmt::format("{}_{}", what, c.set);
  return fmt::format("{}_{}", what, c.element);
}

void write_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (const auto dir = fs::path(path).parent_path(); !dir.empty()) fs::create_directories(dir);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(fmt::format("{}: cannot write", path));
  }
  fs::rename(tmp, path);
}

void save_plots(const plot::Figure& fig, const std::string& prefix, std::vector<std::string>& written) {
  for (const char* ext : {".png", ".svg"}) {
    fig.save(prefix + ext);
    written.push_back(prefix + ext);
  }
}

// ---- schedule ----
struct ScheduleOptions {
  ElementChoice choice;
  std::string schedule_file, out, method = "closed";
  double dt = 0.1, sigma0 = 0;
  bool no_plot = false;
};

void run_schedule(const ScheduleOptions& o) {
  const Chosen chosen = choose(o.choice, true);
  const rh::Schedule sch = o.schedule_file.empty() ? rh::dissertation_schedule() : rh::read_schedule(o.schedule_file);
  const auto how = o.method == "stepping"       ? rh::Evaluation::Stepping
                   : o.method == "dissertation" ? rh::Evaluation::Dissertation
                                                : rh::Evaluation::ClosedForm;
  const std::string prefix = o.out.empty() ? default_prefix(o.choice, "schedule") : o.out;

  plot::Figure fig;
  fig.title = chosen.title;
  fig.width = 900;
  fig.height = chosen.sets.size() > 1 ? 1100 : 560;
  fig.panels.clear();
  std::vector<std::string> written;
  const char* panel = "abc";
  for (std::size_t i = 0; i < chosen.sets.size(); ++i) {
    const auto& set = chosen.sets[i];
    const auto rows = rh::respond(set.element, sch, o.dt, how, o.sigma0);
    std::string csv = "t_s,strain,rate_per_s,stress_Pa\n";
    std::vector<double> t, s;
    double peak = 0;
    for (const auto& r : rows) {
      csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g}\n", r.t, r.strain, r.rate, r.stress);
      t.push_back(r.t);
      s.push_back(r.stress);
      peak = std::max(peak, std::abs(r.stress));
    }
    const std::string path = chosen.sets.size() > 1 ? fmt::format("{}_{}.csv", prefix, set.name) : prefix + ".csv";
    write_atomic(path, csv);
    written.push_back(path);
    fmt::print("{}: {} rows, peak |stress| {:.6g} Pa\n", set.description, rows.size(), peak);
    auto& ax = fig.add_panel();
    ax.xlabel = "time (s)";
    ax.ylabel = "stress (Pa)";
    ax.add(chosen.sets.size() > 1 ? fmt::format("({}) {}", panel[i], set.name) : set.name, std::move(t), std::move(s));
  }
  if (!o.no_plot) save_plots(fig, prefix, written);
  for (const auto& w : written) fmt::print("wrote {}\n", w);
}

// ---- sweep ----
struct SweepOptions {
  ElementChoice choice;
  std::string out;
  double fmin = 1e-4, fmax = 1e4;
  int points = 81;
  bool json = false, no_plot = false;
};

void run_sweep(const SweepOptions& o) {
  const Chosen chosen = choose(o.choice, false);
  if (!(o.fmin > 0) || !(o.fmax > o.fmin)) throw std::runtime_error(fmt::format("--fmin {} and --fmax {}: need 0 < fmin < fmax", o.fmin, o.fmax));
  if (o.points < 2) throw std::runtime_error(fmt::format("--points {}: need at least 2", o.points));
  const std::string prefix = o.out.empty() ? default_prefix(o.choice, "sweep") : o.out;
  const auto& set = chosen.sets.front();

  std::vector<double> f, storage, loss, mag, phase;
  std::string csv = "f_Hz,omega_rad_s,storage_Pa,loss_Pa,abs_Pa,phase_deg\n";
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < o.points; ++i) {
    const double fi = o.fmin * std::pow(o.fmax / o.fmin, static_cast<double>(i) / (o.points - 1));
    const double w = 2 * std::numbers::pi * fi;
    const auto m = rh::dynamic_modulus(set.element, w);
    f.push_back(fi), storage.push_back(m.storage), loss.push_back(m.loss), mag.push_back(m.magnitude), phase.push_back(m.phase_deg);
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", fi, w, m.storage, m.loss, m.magnitude, m.phase_deg);
    rows.push_back({{"f_Hz", fi}, {"omega_rad_s", w}, {"storage_Pa", m.storage}, {"loss_Pa", m.loss},
                    {"abs_Pa", m.magnitude}, {"phase_deg", m.phase_deg}});
  }
  std::vector<std::string> written;
  write_atomic(prefix + ".csv", csv);
  written.push_back(prefix + ".csv");
  if (!o.no_plot) {
    plot::Figure fig;
    fig.title = chosen.title;
    fig.width = 800;
    fig.height = 900;
    auto& top = fig.axes();
    top.xscale = top.yscale = plot::Scale::Log;
    top.xlabel = "frequency (Hz)";
    top.ylabel = "modulus (Pa)";
    top.add("|E*|", f, mag);
    top.add("storage E'", f, storage);
    top.add("loss E''", f, loss);
    top.legend_corner = plot::Corner::TopLeft;
    auto& bottom = fig.add_panel();
    bottom.xscale = plot::Scale::Log;
    bottom.xlabel = "frequency (Hz)";
    bottom.ylabel = "phase angle (deg)";
    bottom.yrange = std::pair{0.0, 90.0};
    bottom.add("phase angle", f, phase);
    bottom.legend = false;
    save_plots(fig, prefix, written);
  }
  if (o.json) {
    fmt::print("{}\n", nlohmann::json{{"element", set.description}, {"files", written}, {"rows", rows}}.dump(2));
    return;
  }
  fmt::print("{}: {} frequencies {:g}..{:g} Hz\n", set.description, o.points, o.fmin, o.fmax);
  for (const auto& w : written) fmt::print("wrote {}\n", w);
}

}  // namespace

void add_rheology_element_commands(CLI::App& rheology) {
  {
    auto o = std::make_shared<ScheduleOptions>();
    auto* cmd = rheology.add_subcommand(
        "schedule",
        "Stress response of a Maxwell, Kelvin-Voigt or Burgers element to a piecewise-constant strain-rate "
        "schedule (default: the dissertation's 300 s schedule, Figures 2.4-2.6). Writes PREFIX.csv "
        "(t_s, strain, rate_per_s, stress_Pa; two rows at each stage boundary, before and after the rate "
        "change) and PREFIX.png/.svg");
    add_element_options(*cmd, o->choice, "2.4 Maxwell, 2.5 Kelvin, 2.6 Burgers");
    cmd->add_option("--schedule", o->schedule_file,
                    "Strain-rate schedule CSV: header t_start_s,t_end_s,rate_per_s (or rate_percent_per_s), one "
                    "stage per line")
        ->check(CLI::ExistingFile);
    cmd->add_option("--dt", o->dt, "Sample interval, s (stage boundaries are always sampled)")
        ->capture_default_str()->check(positive_number());
    cmd->add_option("--sigma0", o->sigma0, "Initial stress, Pa, with the dashpots at rest")->capture_default_str();
    cmd->add_option("--method", o->method,
                    "closed: the closed form of each stage; stepping: the stateful element advanced exactly per "
                    "sample (the same numbers); dissertation: the printed formula restarted at each stage from the "
                    "stress alone (differs for Burgers: it forgets the Kelvin state)")
        ->capture_default_str()->check(CLI::IsMember({"closed", "stepping", "dissertation"}));
    cmd->add_option("--out", o->out,
                    "Output prefix (folders are created); with --figure one CSV per set, PREFIX_SET.csv. "
                    "Default: figure_N or schedule_NAME");
    cmd->add_flag("--no-plot", o->no_plot, "Write the CSV only");
    cmd->callback([o] { run_schedule(*o); });
  }
  {
    auto o = std::make_shared<SweepOptions>();
    auto* cmd = rheology.add_subcommand(
        "sweep",
        "Complex modulus of an element over a log-spaced frequency range (Figures 2.8-2.10). Writes PREFIX.csv "
        "(f_Hz, omega_rad_s, storage_Pa, loss_Pa, abs_Pa, phase_deg) and PREFIX.png/.svg");
    add_element_options(*cmd, o->choice, "2.8 Maxwell, 2.9 Kelvin, 2.10 Burgers");
    cmd->add_option("--fmin", o->fmin, "Lowest frequency, Hz")->capture_default_str();
    cmd->add_option("--fmax", o->fmax, "Highest frequency, Hz")->capture_default_str();
    cmd->add_option("--points", o->points, "Number of frequencies, log-spaced (2..1000000)")
        ->check(CLI::Range(2, 1000000))
        ->capture_default_str();
    cmd->add_option("--out", o->out, "Output prefix (folders are created). Default: figure_N or sweep_NAME");
    cmd->add_flag("--json", o->json, "Print the table and the files written as JSON on standard output");
    cmd->add_flag("--no-plot", o->no_plot, "Write the CSV only");
    cmd->callback([o] { run_sweep(*o); });
  }
}

}  // namespace asbal::cli
