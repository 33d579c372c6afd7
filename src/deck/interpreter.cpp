#include "deck/interpreter.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "deck/csv_writer.hpp"
#include "deck/log.hpp"
#include "deck/ps_plots.hpp"
#include "deck/state_file.hpp"
#include "deck/temperature_commands.hpp"
#include "deck/vtk_writer.hpp"

namespace asbal::deck {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Interpreter::Session {
  const Deck& deck;
  RunOptions opt;
  std::optional<dem::Engine> engine;
  std::string title;
  bool log_on = false;
  Window window;
  int nbox = 1;
  long series_every = 0, paraview_every = 0;
  long deck_cycles = 0, cycles_done = 0;  // for the progress line
  long zero_cycle = 0;                    // the cycle of the last ZERO STRAIN
  int stop_signal = 0;                    // the stop flag's value, once seen
  Clock::time_point started = Clock::now();
  std::unique_ptr<CsvWriter> csv;
  std::unique_ptr<TextFile> out, log;
  std::unique_ptr<PlotWriter> plots;
  std::unique_ptr<VtkWriter> vtk;
  TemperatureSettings temperature;
  std::vector<std::string> files;
  bool stopped = false;
  bool progress_shown = false;
  bool time_step_warned = false;          // once a run (docs/model.md §6)
  bool servo_warned = false;              // once a run: a servo pinned at its clip
  Clock::time_point last_progress{};

  Session(const Deck& d, RunOptions o) : deck(d), opt(std::move(o)) {}
  dem::Engine& eng() {
    if (!engine) throw std::runtime_error("no problem is defined (expected START or RESTART)");
    return *engine;
  }
  std::string path(const std::string& ext) const { return opt.out_dir + "/" + opt.name + ext; }
  void warn(const std::string& w) {  // a run-time warning: the log, and stderr unless quiet
    log->line("warning: " + w);
    if (!opt.quiet) std::fprintf(stderr, "asbal: warning: %s\n", w.c_str());
  }
  std::string resolve(const std::string& file) const {
    if (opt.plain_file_names && (file.find('/') != std::string::npos || file == ".." || file == "."))
      throw std::invalid_argument(fmt::format("'{}': expected a plain file name (this run keeps its files in {})",
                                              excerpt(file), opt.out_dir));
    fs::path p(file);
    return p.is_absolute() ? file : (fs::path(opt.out_dir) / p).string();
  }
  void add_file(const std::string& f) {
    for (const auto& g : files)
      if (g == f) return;
    files.push_back(f);
  }
  void echo(const Command& c) {
    if (!log_on) return;
    std::string e = fmt::format("{:>5}: {}", c.line, excerpt(c.source, 200));
    out->line(e);
    log->line(e);
  }
  void csv_row(int line) { csv->row(eng().measure(), line, zero_cycle); }
  bool stop_raised() {
    if (!stop_signal && opt.stop) stop_signal = opt.stop->load();
    return stop_signal != 0;
  }
  void snapshot() {
    if (!vtk) {
      vtk = std::make_unique<VtkWriter>(opt.out_dir, opt.name);
    }
    vtk->snapshot(eng());
    add_file(vtk->particles_pvd());
    add_file(vtk->contacts_pvd());
  }
  std::string settings_json() const {
    nlohmann::json j;
    j["title"] = title;
    j["log"] = log_on;
    j["nbox"] = nbox;
    j["series"] = series_every;
    j["paraview"] = paraview_every;
    nlohmann::json w = nlohmann::json::array();
    for (double v : window.box) w.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
    j["window"] = w;
    j["zero_cycle"] = zero_cycle;
    j["deck"] = fs::path(deck.file).filename().string();
    return j.dump();
  }
  void load_settings(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    title = j.value("title", "");
    log_on = j.value("log", false);
    nbox = j.value("nbox", 1);
    series_every = j.value("series", 0L);
    paraview_every = j.value("paraview", 0L);
    zero_cycle = j.value("zero_cycle", 0L);
    const auto& w = j.at("window");
    for (std::size_t k = 0; k < 6; ++k)
      window.box[k] = w.at(k).is_null() ? (k % 2 ? 1 : -1) * std::numeric_limits<double>::infinity()
                                        : w.at(k).get<double>();
  }
};

namespace {

using S = Interpreter::Session;
using Handler = void (*)(S&, const Command&);

std::array<bool, 6> flags6(const Command& c) {
  std::array<bool, 6> f{};
  for (std::size_t k = 0; k < 6; ++k) f[k] = c.integer(k) != 0;
  return f;
}

dem::Burgers burgers(const Command& c) { return {c.real(3), c.real(4), c.real(5), c.real(6)}; }

void do_start(S& s, const Command& c) {
  if (s.opt.max_particles > 0 && c.integer(4) > s.opt.max_particles)
    throw std::invalid_argument(fmt::format("nball = {} exceeds this run's budget of {} particles", c.integer(4),
                                            s.opt.max_particles));
  s.engine.emplace(c.real(0), c.real(1), c.real(2), c.integer(3), c.integer(4), kDefaultSeed);
  s.engine->set_stop_flag(s.opt.stop);
  s.zero_cycle = 0;
  if (s.opt.threads > 0) s.engine->set_threads(s.opt.threads);
  s.nbox = static_cast<int>(c.integer(3));
  s.title = c.title;
  if (c.has_word("LOG")) s.log_on = true;
  s.out->line(fmt::format(" {}\n START {} x {} x {}, {} boxes, capacity {} particles", s.title, c.real(0), c.real(1),
                          c.real(2), c.integer(3), c.integer(4)));
  s.echo(c);
}

void do_radius(S& s, const Command& c) {
  s.eng().set_radius(static_cast<int>(c.integer(1)), c.real(0));
  s.temperature.radius_given(static_cast<int>(c.integer(1)), c.real(0));
}
void do_density(S& s, const Command& c) { s.eng().set_density(static_cast<int>(c.integer(1)), c.real(0)); }
void do_generate(S& s, const Command& c) {
  if (c.has_word("SEED")) s.eng().discard_random(c.integer(0));
  else s.eng().generate(c.integer(0), static_cast<int>(c.integer(1)), static_cast<int>(c.integer(2)));
}
void do_create(S& s, const Command& c) {
  s.eng().create({c.real(0), c.real(1), c.real(2)}, static_cast<int>(c.integer(3)), static_cast<int>(c.integer(4)));
}
void do_normal(S& s, const Command& c) {
  s.eng().set_normal(static_cast<int>(c.integer(1)), static_cast<int>(c.integer(2)), c.real(0), burgers(c));
}
void do_shear(S& s, const Command& c) {
  s.eng().set_shear(static_cast<int>(c.integer(1)), static_cast<int>(c.integer(2)), c.real(0), burgers(c));
}
void do_friction(S& s, const Command& c) {
  s.eng().set_friction(static_cast<int>(c.integer(1)), static_cast<int>(c.integer(2)), c.real(0), c.real(3));
}
void do_cohesion(S& s, const Command& c) {
  int i = static_cast<int>(c.integer(1)), j = static_cast<int>(c.integer(2));
  // dmin omitted (as Example 2's first COHESION): Lmin keeps its value
  double lmin = c.num.size() > 4 ? c.real(4) : s.eng().surface_pair(i, j).lmin;
  s.eng().set_cohesion(i, j, c.real(0), c.real(3), lmin);
}
void do_hertz(S& s, const Command& c) { s.eng().set_hertz(static_cast<int>(c.integer(2)), c.real(0), c.real(1)); }
void do_damping(S& s, const Command& c) {
  s.eng().set_damping(c.real(0), c.real(1), c.integer(2) == 0, c.integer(3) == 0);
}
void do_fraction(S& s, const Command& c) { s.eng().set_fraction(c.real(0)); }
void do_gravity(S& s, const Command& c) { s.eng().set_gravity({c.real(0), c.real(1), c.real(2)}); }
void do_grid(S& s, const Command& c) {
  s.eng().set_grid(c.real(0), c.real(1), c.real(2), c.real(3), c.real(4), c.real(5));
}
void do_gain(S& s, const Command& c) { s.eng().set_gain(c.real(0), c.real(1)); }
void do_mode(S& s, const Command& c) {
  s.eng().set_servo_mode(c.integer(0) == 1 ? dem::ServoMode::Direct : dem::ServoMode::Incremental);
}
void do_fix(S& s, const Command& c) {
  if (c.has_word("ALL")) {
    s.eng().fix_all(flags6(c));
    return;
  }
  long addr = c.integer(6);
  if (addr > s.eng().particle_count())
    throw std::runtime_error(fmt::format("particle address {} does not exist ({} particles)", addr, s.eng().particle_count()));
  s.eng().fix(static_cast<int>(addr - 1), flags6(c));
}
void do_zero(S& s, const Command& c) {
  if (!c.has_word("STRAIN")) {
    s.eng().zero_velocities();
    return;
  }
  s.eng().zero_strains();  // the test starts here: a row with the strains at zero marks it
  s.zero_cycle = s.eng().cycle_count();
  s.csv_row(c.line);
  s.log->line(fmt::format("{:>5}: strains zeroed at cycle {}", c.line, s.zero_cycle));
}
void do_twod(S& s, const Command&) { s.eng().set_2d(true); }

// The progress line covers the whole deck: rate and time left from the deck's cycles so far.
void print_progress(S& s, long cycle_now, long deck_done) {
  double secs = std::chrono::duration<double>(Clock::now() - s.started).count();
  double rate = secs > 0 ? static_cast<double>(deck_done) / secs : 0;
  double left = rate > 0 ? static_cast<double>(s.deck_cycles - deck_done) / rate : 0;
  std::fprintf(stderr, "\r  cycle %ld   %.0f cycles/s   deck %ld of %ld cycles, about %.0f s left   ", cycle_now,
               rate, deck_done, s.deck_cycles, left);
  std::fflush(stderr);
  s.progress_shown = true;
}

// A servo that sits at its clip does not hold its target: said once a run, after the CYCLE that
// ends with a run of kPinnedCycles or more.
constexpr long kPinnedCycles = 1000;
void warn_pinned_servo(S& s, const Command& c) {
  const dem::ServoClip clip = s.eng().servo_clip();
  if (s.servo_warned || clip.cycles < kPinnedCycles) return;
  s.servo_warned = true;
  s.warn(fmt::format(
      "line {}: the servo has held the rate for {} at its clip (GAIN edmax {:g}) for the last {} cycles, so the "
      "stress is {:g} from its target: the target is not held (raise edmax or the gain, or slow the test)",
      c.line, clip.target, s.eng().settings().edmax, clip.cycles, clip.error));
}

// A binder that makes the 1995 step unsafe (docs/model.md §6): said once a run, at its first CYCLE.
void warn_unsafe_step(S& s, const Command& c) {
  if (s.time_step_warned) return;
  const dem::Engine::TimeStepCheck step = s.eng().time_step_check();
  if (!step.unsafe) return;
  s.time_step_warned = true;
  s.warn(fmt::format(
      "line {}: the binder's instantaneous stiffness {:g} is {:.3g} times the step's k_max {:g}, so the step is "
      "{:.3g} of its critical one (FRACTION {:g}), above the safe {:.3g}: give TIMESTEP TOTAL or a smaller FRACTION",
      c.line, step.k_total, step.k_total / step.k_max, step.k_max, step.effective_fraction, step.fraction,
      step.safe_fraction));
}

void do_cycle(S& s, const Command& c) {
  dem::Engine& e = s.eng();
  dem::ServoTargets t;
  for (const auto& v : c.servo) {
    if (v.key == "S0") t.s0 = v.value;
    else if (v.key == "S11") t.s11 = v.value;
    else if (v.key == "S22") t.s22 = v.value;
    else if (v.key == "S33") t.s33 = v.value;
    else if (v.key == "S1MS2") t.s1ms2 = v.value;
  }
  long n = c.integer(0);
  warn_unsafe_step(s, c);
  auto t0 = Clock::now();
  const long start_cycle = e.cycle_count(), deck_before = s.cycles_done;
  dem::Engine::Progress progress;
  if (s.opt.progress && !s.opt.quiet) {
    progress = [&](const dem::Measurement& m) {
      auto now = Clock::now();
      if (now - s.started < std::chrono::seconds(1) || now - s.last_progress < std::chrono::milliseconds(250)) return;
      s.last_progress = now;
      print_progress(s, m.cycle, deck_before + (m.cycle - start_cycle));
    };
  }
  if (s.paraview_every > 0 && e.cycle_count() == 0) s.snapshot();
  long left = n;
  while (left > 0) {
    long chunk = left;
    for (long every : {s.series_every, s.paraview_every})
      if (every > 0) chunk = std::min(chunk, every - e.cycle_count() % every);
    const long done = e.cycle(chunk, t, progress, progress ? 10 : 0);
    left -= done;
    s.cycles_done += done;
    if (done < chunk || s.stop_raised()) {
      s.stop_raised();
      n -= left;
      break;
    }
    long now = e.cycle_count();
    if (s.series_every > 0 && now % s.series_every == 0) s.csv_row(0);
    if (s.paraview_every > 0 && now % s.paraview_every == 0) s.snapshot();
  }
  warn_pinned_servo(s, c);
  double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  s.log->line(fmt::format("{:>5}: {:<28} cycles {:>7} to {:>7}  {:8.3f} s  {:10.1f} cycles/s", c.line, c.source,
                          e.cycle_count() - n, e.cycle_count(), secs, secs > 0 ? static_cast<double>(n) / secs : 0.0));
}

void do_print(S& s, const Command& c) {
  s.out->write(print_block(s.eng(), c.words, s.window, s.nbox,
                           fmt::format("PRINT at cycle {} (line {}: {})", s.eng().cycle_count(), c.line, c.source)));
  s.csv_row(c.line);
}

void do_window(S& s, const Command& c) {
  for (std::size_t k = 0; k < 6; ++k) s.window.box[k] = c.real(k);
}

void do_probe(S& s, const Command& c) {
  static const char* names[] = {"E11", "E22", "E33", "E12", "E23", "E31", "E1M2", "E2M3", "E3M1"};
  int k = 0;
  while (c.words[0] != names[k]) ++k;
  double modulus = s.eng().probe(static_cast<dem::ProbeComponent>(k));
  std::string line = fmt::format(" PROBE {} at cycle {}: modulus {:.6e} (stress units)", c.words[0],
                                 s.eng().cycle_count(), modulus);
  s.out->line(line);
  s.log->line(fmt::format("{:>5}: {}", c.line, line));
}

void do_plot(S& s, const Command& c) {
  bool page = false;
  for (const auto& w : c.words) page = page || w != "SAVE";
  if (page) {
    if (!s.plots) s.plots = std::make_unique<PlotWriter>(s.opt.out_dir, s.opt.name);
    int n = s.plots->add(make_plot_page(
        s.eng(), c.words, fmt::format("{}   cycle {}   (line {})", s.title, s.eng().cycle_count(), c.line)));
    s.add_file(s.plots->ps_path());
    s.add_file(s.plots->page_path(n, "svg"));
    s.add_file(s.plots->page_path(n, "png"));
  }
  if (c.has_word("SAVE")) s.eng().plot_save();
}

void do_save(S& s, const Command& c) {
  std::string file = s.resolve(c.words.empty() ? "save.sav" : c.words[0]);
  write_state_file(file, {s.eng().serialize(), s.settings_json()});
  s.log->line(fmt::format("{:>5}: state at cycle {} saved to {}", c.line, s.eng().cycle_count(), file));
  s.add_file(file);
}

void do_restart(S& s, const Command& c) {
  std::string name = c.words.empty() ? "save.sav" : c.words[0];
  std::string file = s.resolve(name);
  if (!fs::exists(file) && !s.opt.plain_file_names) {
    fs::path beside = fs::path(s.deck.file).parent_path() / name;
    if (fs::exists(beside)) file = beside.string();
  }
  SavedState st = read_state_file(file);
  s.engine.emplace(1.0, 1.0, 1.0, 1, 1, kDefaultSeed);
  s.engine->deserialize(st.engine);
  s.engine->set_stop_flag(s.opt.stop);
  if (s.opt.max_particles > 0 && s.engine->capacity() > s.opt.max_particles)
    throw std::invalid_argument(fmt::format("{}: nball = {} exceeds this run's budget of {} particles", file,
                                            s.engine->capacity(), s.opt.max_particles));
  if (s.opt.threads > 0) s.engine->set_threads(s.opt.threads);
  s.load_settings(st.settings);
  const std::string writer = nlohmann::json::parse(st.settings).value("deck", "");
  const std::string here = fs::path(s.deck.file).filename().string();
  if (!writer.empty() && writer != here) {  // a test deck continuing a compaction deck is normal: say it only
    std::string w = fmt::format("{}:{}: {} was saved by the deck {} (title '{}'), not by {}", s.deck.file, c.line,
                                file, writer, s.title, here);
    s.log->line("note: " + w);
    if (!s.opt.quiet) std::fprintf(stderr, "asbal: note: %s\n", w.c_str());
  }
  s.out->line(fmt::format(" {}\n RESTART from {} at cycle {}", s.title, file, s.engine->cycle_count()));
  s.log->line(fmt::format("{:>5}: restarted from {} at cycle {}", c.line, file, s.engine->cycle_count()));
  s.echo(c);
}

void do_new(S& s, const Command&) {
  s.engine.reset();
  s.temperature.clear();
  s.window = Window{};
}
void do_reset(S& s, const Command&) { s.eng().reset_rotations(); }
void do_log(S& s, const Command& c) {
  if (c.words[0] == "ON") {
    s.log_on = true;
    s.echo(c);
  } else {
    s.echo(c);
    s.log_on = false;
  }
}
void do_refused(S&, const Command& c) {
  throw std::runtime_error(fmt::format("{} is not supported: {}", c.spec().name, c.spec().refusal));
}
void do_stop(S& s, const Command&) { s.stopped = true; }
void do_binder(S& s, const Command& c) {
  s.eng().set_binder_integration(c.words[0] == "EXACT" ? dem::BinderIntegration::Exact
                                                       : dem::BinderIntegration::Asbal1995);
}
void do_constants(S& s, const Command& c) {
  s.eng().set_constants_mode(c.words[0] == "FILM" ? dem::ConstantsMode::FromBinderFilm : dem::ConstantsMode::AsGiven);
}
void do_tension(S& s, const Command& c) {
  const bool on = c.words[0] == "ON";
  if (!on && s.eng().settings().bond_strength > 0)
    throw std::invalid_argument("TENSION OFF: BOND has given the binder a tensile strength, which needs TENSION ON "
                                "(give BOND 0 0 first)");
  s.eng().set_binder_tension(on);
}
void do_bond(S& s, const Command& c) {
  if (c.real(0) > 0 && !s.eng().settings().binder_tension)
    throw std::invalid_argument("BOND: a tensile strength needs binder tension; give TENSION ON before BOND");
  s.eng().set_bond(c.real(0), c.real(1));
}
void do_timestep(S& s, const Command& c) {
  s.eng().set_time_step_rule(c.words[0] == "TOTAL" ? dem::TimeStepRule::Total : dem::TimeStepRule::Asbal1995);
}
void do_seed(S& s, const Command& c) { s.eng().set_seed(static_cast<std::uint64_t>(c.integer(0))); }
void do_paraview(S& s, const Command& c) {
  s.paraview_every = c.integer(0);
  if (s.paraview_every > 0) s.snapshot();
}
void do_series(S& s, const Command& c) { s.series_every = c.integer(0); }
void do_binder_model(S& s, const Command& c) {
  if (s.opt.plain_file_names) (void)s.resolve(c.words.at(0));  // untrusted decks: plain names only
  const std::string line = s.temperature.load(s.eng(), c, fs::path(s.deck.file).parent_path().string());
  s.log->line(fmt::format("{:>5}: {}", c.line, line));
}
void do_cohlaw(S& s, const Command& c) { s.temperature.cohesion_law(c); }
void do_expansion(S& s, const Command& c) { s.temperature.expansion(c); }
void do_temperature(S& s, const Command& c) { s.log->line(fmt::format("{:>5}: {}", c.line, s.temperature.apply(s.eng(), c))); }

// The table from commands to engine calls, in CommandId order.
struct Binding {
  CommandId id;
  Handler run;
};
constexpr Binding kHandlers[] = {
    {CommandId::Start, do_start},       {CommandId::Radius, do_radius},     {CommandId::Density, do_density},
    {CommandId::Generate, do_generate}, {CommandId::Create, do_create},     {CommandId::Normal, do_normal},
    {CommandId::Shear, do_shear},       {CommandId::Friction, do_friction}, {CommandId::Cohesion, do_cohesion},
    {CommandId::Hertz, do_hertz},       {CommandId::Damping, do_damping},   {CommandId::Fraction, do_fraction},
    {CommandId::Gravity, do_gravity},   {CommandId::Grid, do_grid},         {CommandId::Cycle, do_cycle},
    {CommandId::Gain, do_gain},         {CommandId::Mode, do_mode},         {CommandId::Fix, do_fix},
    {CommandId::Zero, do_zero},         {CommandId::Print, do_print},       {CommandId::Window, do_window},
    {CommandId::Probe, do_probe},       {CommandId::Plot, do_plot},         {CommandId::Save, do_save},
    {CommandId::Restart, do_restart},   {CommandId::New, do_new},           {CommandId::Reset, do_reset},
    {CommandId::Log, do_log},           {CommandId::Iset, do_refused},      {CommandId::Rset, do_refused},
    {CommandId::Wall, do_refused},      {CommandId::TwoD, do_twod},         {CommandId::Stop, do_stop},
    {CommandId::Binder, do_binder},     {CommandId::Constants, do_constants}, {CommandId::Tension, do_tension},
    {CommandId::Seed, do_seed},         {CommandId::Paraview, do_paraview}, {CommandId::Series, do_series},
    {CommandId::Bmodel, do_binder_model}, {CommandId::Isotherms, do_binder_model}, {CommandId::Cohlaw, do_cohlaw},
    {CommandId::Expansion, do_expansion}, {CommandId::Temperature, do_temperature},
    {CommandId::Bond, do_bond},         {CommandId::Timestep, do_timestep},
};
static_assert(std::size(kHandlers) == command_count, "every command needs an engine binding");
constexpr bool bindings_in_order() {
  for (std::size_t k = 0; k < std::size(kHandlers); ++k)
    if (static_cast<std::size_t>(kHandlers[k].id) != k) return false;
  return true;
}
static_assert(bindings_in_order(), "kHandlers must be in CommandId order");

}  // namespace

Interpreter::Interpreter(const Deck& deck, RunOptions options) : s_(std::make_unique<Session>(deck, std::move(options))) {
  if (s_->opt.name.empty()) s_->opt.name = fs::path(deck.file).stem().string();
  if (s_->opt.name.empty()) s_->opt.name = "asbal";
  fs::create_directories(s_->opt.out_dir);
}

Interpreter::~Interpreter() = default;

const dem::Engine* Interpreter::engine() const { return s_->engine ? &*s_->engine : nullptr; }

namespace {

// The outputs the deck asks for, counted before anything runs: SERIES rows and PARAVIEW snapshots.
void check_planned_outputs(const Deck& deck, const RunOptions& opt, long& deck_cycles) {
  long series = 0, paraview = 0;
  double rows = 0, snapshots = 0;
  deck_cycles = 0;
  for (const Command& c : deck.commands) {
    if (c.id == CommandId::Series) series = c.integer(0);
    if (c.id == CommandId::Paraview) paraview = c.integer(0), snapshots += 1;
    if (c.id == CommandId::New) series = paraview = 0;
    if (c.id == CommandId::Probe) deck_cycles += 500;  // dem::Engine::probe's cycles
    if (c.id != CommandId::Cycle && c.id != CommandId::Probe) continue;
    const long n = c.id == CommandId::Cycle ? c.integer(0) : 0;
    deck_cycles += n;
    if (series > 0) rows += static_cast<double>(n) / static_cast<double>(series) + 1;
    if (paraview > 0) snapshots += static_cast<double>(n) / static_cast<double>(paraview) + 1;
    auto at = [&](const char* what, double planned, long max) {
      if (planned > static_cast<double>(max))
        throw std::runtime_error(fmt::format("{}:{}: {}: the deck asks for about {:.3g} {} by here (expected at most {}; "
                                             "a longer SERIES or PARAVIEW interval)",
                                             deck.file, c.line, c.source, planned, what, max));
    };
    at("CSV rows", rows, kMaxCsvRows);
    at("ParaView snapshots", snapshots, kMaxSnapshots);
    if (opt.max_cycles > 0 && deck_cycles > opt.max_cycles)
      throw std::runtime_error(fmt::format("{}:{}: {}: the deck's cycles exceed this run's budget of {}", deck.file,
                                           c.line, c.source, opt.max_cycles));
  }
}

const char* signal_name(int sig) { return sig == 2 ? "SIGINT" : sig == 15 ? "SIGTERM" : "a signal"; }

}  // namespace

RunSummary Interpreter::run() {
  S& s = *s_;
  auto end_progress = [&s] {
    if (s.progress_shown) std::fputc('\n', stderr);
    s.progress_shown = false;
  };
  s.started = Clock::now();
  check_planned_outputs(s.deck, s.opt, s.deck_cycles);
  s.out = std::make_unique<TextFile>(s.path(".out"));
  s.log = std::make_unique<TextFile>(s.path(".log"));
  s.csv = std::make_unique<CsvWriter>(s.path(".csv"));
  s.add_file(s.csv->path());
  s.add_file(s.csv->schema_path());
  s.add_file(s.out->path());
  s.add_file(s.log->path());
  s.log->line(fmt::format("asbal run {}", s.deck.file));
  for (const auto& w : s.deck.warnings) s.log->line("warning: " + w.message);

  auto fail = [&](const Command& c, std::string what) {
    std::string msg = fmt::format("{}:{}: {}: {}", s.deck.file, c.line, excerpt(c.source, 200), what);
    try {
      s.log->line("error: " + msg);
    } catch (const std::exception& e) {  // the log cannot take it (disk full): the message goes on
      msg += fmt::format(" (not logged: {})", e.what());
    }
    end_progress();
    throw std::runtime_error(msg);
  };
  for (const Command& c : s.deck.commands) {
    if (s.stop_raised()) break;
    try {
      if (c.id != CommandId::Start && c.id != CommandId::Restart && c.id != CommandId::Log) s.echo(c);
      kHandlers[static_cast<std::size_t>(c.id)].run(s, c);
    } catch (const dem::NumericalError& e) {
      std::string what = e.what();
      if (what.find("cycle") == std::string::npos) what += fmt::format(" (cycle {})", e.cycle());
      fail(c, what);
    } catch (const std::exception& e) {
      fail(c, e.what());
    }
    if (s.stopped || s.stop_signal) break;
  }
  end_progress();
  RunSummary r;
  if (s.engine) {
    s.csv_row(0);
    if (s.paraview_every > 0 && !s.stop_signal) s.snapshot();
    r.final = s.engine->measure();
    r.have_engine = true;
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - s.started).count();
  r.csv_rows = s.csv->rows();
  r.plot_pages = s.plots ? s.plots->pages() : 0;
  r.vtk_snapshots = s.vtk ? s.vtk->snapshots() : 0;
  r.files = s.files;
  r.stop_signal = s.stop_signal;
  if (s.stop_signal)
    s.log->line(fmt::format("stopped by {} at cycle {} after {:.3f} s: the final row is written", signal_name(s.stop_signal),
                            r.final.cycle, r.seconds));
  else
    s.log->line(fmt::format("end of run: {} cycles in {:.3f} s", r.final.cycle, r.seconds));
  return r;
}

RunSummary run_deck_file(const std::string& path, RunOptions options) {
  Deck deck = parse_deck_file(path);
  for (const auto& w : deck.warnings) std::fprintf(stderr, "asbal: warning: %s\n", w.message.c_str());
  Interpreter in(deck, std::move(options));
  return in.run();
}

}  // namespace asbal::deck
