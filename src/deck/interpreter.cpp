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
  Clock::time_point started = Clock::now();
  std::unique_ptr<CsvWriter> csv;
  std::unique_ptr<TextFile> out, log;
  std::unique_ptr<PlotWriter> plots;
  std::unique_ptr<VtkWriter> vtk;
  std::vector<std::string> files;
  bool stopped = false;
  bool progress_shown = false;
  Clock::time_point last_progress{};

  Session(const Deck& d, RunOptions o) : deck(d), opt(std::move(o)) {}
  dem::Engine& eng() {
    if (!engine) throw std::runtime_error("no problem is defined (expected START or RESTART)");
    return *engine;
  }
  std::string path(const std::string& ext) const { return opt.out_dir + "/" + opt.name + ext; }
  std::string resolve(const std::string& file) const {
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
    std::string e = fmt::format("{:>5}: {}", c.line, c.source);
    out->line(e);
    log->line(e);
  }
  void csv_row(int line) {
    csv->row(eng().measure(), line);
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
    return j.dump();
  }
  void load_settings(const std::string& text) {
    nlohmann::json j = nlohmann::json::parse(text);
    title = j.value("title", "");
    log_on = j.value("log", false);
    nbox = j.value("nbox", 1);
    series_every = j.value("series", 0L);
    paraview_every = j.value("paraview", 0L);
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
  s.engine.emplace(c.real(0), c.real(1), c.real(2), static_cast<int>(c.integer(3)), static_cast<int>(c.integer(4)),
                   kDefaultSeed);
  if (s.opt.threads > 0) s.engine->set_threads(s.opt.threads);
  s.nbox = static_cast<int>(c.integer(3));
  s.title = c.title;
  if (c.has_word("LOG")) s.log_on = true;
  s.out->line(fmt::format(" {}\n START {} x {} x {}, {} boxes, capacity {} particles", s.title, c.real(0), c.real(1),
                          c.real(2), c.integer(3), c.integer(4)));
  s.echo(c);
}

void do_radius(S& s, const Command& c) { s.eng().set_radius(static_cast<int>(c.integer(1)), c.real(0)); }
void do_density(S& s, const Command& c) { s.eng().set_density(static_cast<int>(c.integer(1)), c.real(0)); }
void do_generate(S& s, const Command& c) {
  if (c.has_word("SEED")) s.eng().discard_random(c.integer(0));
  else s.eng().generate(static_cast<int>(c.integer(0)), static_cast<int>(c.integer(1)), static_cast<int>(c.integer(2)));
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
  double lmin = c.num.size() > 4 ? c.real(4) : s.eng().capture().set.pairs[i - 1][j - 1].lmin;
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
void do_mode(S& s, const Command& c) { s.eng().set_servo_mode(static_cast<int>(c.integer(0))); }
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
void do_zero(S& s, const Command&) { s.eng().zero_velocities(); }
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
    e.cycle(chunk, t, progress, progress ? 10 : 0);
    left -= chunk;
    s.cycles_done += chunk;
    long now = e.cycle_count();
    if (s.series_every > 0 && now % s.series_every == 0) s.csv_row(0);
    if (s.paraview_every > 0 && now % s.paraview_every == 0) s.snapshot();
  }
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
  if (!fs::exists(file)) {
    fs::path beside = fs::path(s.deck.file).parent_path() / name;
    if (fs::exists(beside)) file = beside.string();
  }
  SavedState st = read_state_file(file);
  s.engine.emplace(1.0, 1.0, 1.0, 1, 1, kDefaultSeed);
  s.engine->deserialize(st.engine);
  if (s.opt.threads > 0) s.engine->set_threads(s.opt.threads);
  s.load_settings(st.settings);
  s.out->line(fmt::format(" {}\n RESTART from {} at cycle {}", s.title, file, s.engine->cycle_count()));
  s.log->line(fmt::format("{:>5}: restarted from {} at cycle {}", c.line, file, s.engine->cycle_count()));
  s.echo(c);
}

void do_new(S& s, const Command&) {
  s.engine.reset();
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
void do_tension(S& s, const Command& c) { s.eng().set_binder_tension(c.words[0] == "ON"); }
void do_seed(S& s, const Command& c) {
  dem::EngineState st = s.eng().capture();
  st.rng.seed(static_cast<std::uint64_t>(c.integer(0)));
  s.eng().restore(st);
}
void do_paraview(S& s, const Command& c) {
  s.paraview_every = c.integer(0);
  if (s.paraview_every > 0) s.snapshot();
}
void do_series(S& s, const Command& c) { s.series_every = c.integer(0); }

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

RunSummary Interpreter::run() {
  S& s = *s_;
  auto end_progress = [&s] {
    if (s.progress_shown) std::fputc('\n', stderr);
    s.progress_shown = false;
  };
  s.started = Clock::now();
  s.out = std::make_unique<TextFile>(s.path(".out"));
  s.log = std::make_unique<TextFile>(s.path(".log"));
  s.csv = std::make_unique<CsvWriter>(s.path(".csv"));
  s.add_file(s.csv->path());
  s.add_file(s.out->path());
  s.add_file(s.log->path());
  s.log->line(fmt::format("asbal run {}", s.deck.file));
  for (const auto& w : s.deck.warnings) s.log->line("warning: " + w.message);
  for (const auto& c : s.deck.commands)
    if (c.id == CommandId::Cycle) s.deck_cycles += c.integer(0);

  for (const Command& c : s.deck.commands) {
    try {
      if (c.id != CommandId::Start && c.id != CommandId::Restart && c.id != CommandId::Log) s.echo(c);
      kHandlers[static_cast<std::size_t>(c.id)].run(s, c);
    } catch (const dem::NumericalError& e) {
      std::string what = e.what();
      if (what.find("cycle") == std::string::npos) what += fmt::format(" (cycle {})", e.cycle());
      std::string msg = fmt::format("{}:{}: {}: {}", s.deck.file, c.line, c.source, what);
      s.log->line("error: " + msg);
      end_progress();
      throw std::runtime_error(msg);
    } catch (const std::exception& e) {
      std::string msg = fmt::format("{}:{}: {}: {}", s.deck.file, c.line, c.source, e.what());
      s.log->line("error: " + msg);
      end_progress();
      throw std::runtime_error(msg);
    }
    if (s.stopped) break;
  }
  end_progress();
  RunSummary r;
  if (s.engine) {
    s.csv_row(0);
    if (s.paraview_every > 0) s.snapshot();
    r.final = s.engine->measure();
    r.have_engine = true;
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - s.started).count();
  r.csv_rows = s.csv->rows();
  r.plot_pages = s.plots ? s.plots->pages() : 0;
  r.vtk_snapshots = s.vtk ? s.vtk->snapshots() : 0;
  r.files = s.files;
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
