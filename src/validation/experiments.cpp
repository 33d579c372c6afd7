#include "validation/experiments.hpp"

#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/core.h>

#include "deck/interpreter.hpp"

namespace asbal::validation {
namespace fs = std::filesystem;

std::string to_string(Group g) {
  switch (g) {
    case Group::Example1: return "example1";
    case Group::Thickness: return "thickness";
    case Group::Extension: return "extension";
    case Group::LeeDass: return "lee_dass";
    case Group::Temperature: return "temperature";
    case Group::Rest: return "rest";
    case Group::Prony: return "prony";
  }
  return "?";
}

Scale Scale::quick() {
  Scale s;
  s.test_a = 1800;  // the test to cycle 8000 + 3 × 200: about 3.5 % deviatoric strain
  s.test_b = 200;
  s.test_c = 200;
  s.test_d = 200;
  s.temperature_test = 3000;
  s.lee_dass_cycles = 7000;  // 2000 test cycles, 6 % axial strain
  s.rest_load = 1000;
  s.rest_hold = 300;
  s.prony_test = 3000;
  s.exact_series = false;
  return s;
}

namespace {

std::string num(double v) { return fmt::format("{:.6g}", v); }

// The temperature commands' arguments (shortest round-trip numbers: the decks get the constants'
// doubles): ISOTHERMS' file, COHLAW's law for the pair 1 1, EXPANSION's law. The binder constants
// and radii are rounded as the decks printed them before the temperature commands (6 digits, 6
// decimals), so that the runs and the report stay as they were (to the bit).
constexpr int kBinderDigits = 6, kRadiusDecimals = 6;
std::string cohlaw_field() {
  const deck::CohesionLaw& c = kCohesionLaw;
  return fmt::format("{} 1 1 {} {}", c.acoh_ref, c.Tref_C, c.degrees_per_decade);
}
void temperature_fields(Fields& f, const PlanOptions& opt, double T_C) {
  f["T"] = fmt::format("{}", T_C);
  f["SWEEP"] = opt.sweep_file;
  f["COHLAW"] = cohlaw_field();
  f["DIGITS"] = std::to_string(kBinderDigits);
}

RunSpec constant_p(const Scale& sc, int seed, bool exact, double lmin, bool extension, Group g) {
  RunSpec r;
  r.group = g;
  r.template_file = "constant_p_150.dat";
  r.seed = seed;
  r.exact = exact;
  r.lmin_mm = lmin;
  r.extension = extension;
  r.id = fmt::format("cp150_{}_L{:03.0f}_{}_s{}", extension ? "ext" : "comp", lmin * 100, exact ? "exact" : "1995", seed);
  r.fields = {{"TITLE", fmt::format("asbal validate: 150 particles, constant P, {}, Lmin {} mm, {}, seed {}",
                                    extension ? "extension" : "compression", num(lmin), exact ? "EXACT" : "ASBAL1995", seed)},
              {"BINDER", exact ? "EXACT" : "ASBAL1995"},
              {"SEED", std::to_string(seed)},
              {"LMIN", num(lmin)},
              {"ED33", extension ? "1E-3" : "-1E-3"},
              {"S0", "-2.00E5"},
              {"TEST_A", std::to_string(sc.test_a)},
              {"TEST_B", std::to_string(sc.test_b)},
              {"TEST_C", std::to_string(sc.test_c)},
              {"TEST_D", std::to_string(sc.test_d)}};
  return r;
}

// The Prony binder of AAB-1 from its model file, binder tension with a strength and film constants:
// unconfined compression at every temperature at 1e-3 /s and at 1e-2 /s (over the same strain: a tenth of
// the cycles).
std::vector<RunSpec> prony_runs(const PlanOptions& opt, int seed) {
  std::vector<RunSpec> runs;
  std::vector<std::pair<double, double>> cases;  // (T, rate)
  for (double rate : {1e-3, 1e-2})
    for (double T : opt.temperatures) cases.emplace_back(T, rate);
  for (const auto& [T, rate] : cases) {
    RunSpec r;
    r.group = Group::Prony;
    r.template_file = "prony_150.dat";
    r.seed = seed;
    r.exact = true;
    r.T_C = T;
    r.rate = rate;
    r.unconfined = true;
    r.id = fmt::format("prony150_{}C_rate{}_s{}", num(T), num(rate), seed);
    r.fields = {{"TITLE", fmt::format("asbal validate: 150 particles at {} C, Prony binder, BOND, FILM, {} /s, seed {}",
                                      num(T), num(rate), seed)},
                {"SEED", std::to_string(seed)},
                {"MODEL", opt.binder_model_file},
                {"COHLAW", cohlaw_field()},
                {"STRENGTH", fmt::format("{}", kBondStrengthPa)},
                {"SOFTENING", fmt::format("{}", kBondSofteningMm)},
                {"T", fmt::format("{}", T)},
                {"RATE", fmt::format("{}", rate)},
                {"TEST", std::to_string(std::lround(static_cast<double>(opt.scale.prony_test) * 1e-3 / rate))}};
    runs.push_back(r);
  }
  return runs;
}

}  // namespace

std::vector<RunSpec> plan_runs(const PlanOptions& opt, const std::vector<TemperatureInputs>& temperature) {
  const Scale& sc = opt.scale;
  std::vector<RunSpec> runs;
  for (int k = 0; k < opt.seeds; ++k) {
    const int seed = 1995 + k;
    runs.push_back(constant_p(sc, seed, false, 0.4, false, Group::Example1));
    runs.push_back(constant_p(sc, seed, true, 0.4, false, Group::Example1));
    for (double lmin : {0.2, 0.6, 0.8}) runs.push_back(constant_p(sc, seed, false, lmin, false, Group::Thickness));
    runs.push_back(constant_p(sc, seed, false, 0.4, true, Group::Extension));
    for (bool binder : {true, false}) {
      RunSpec r;
      r.group = Group::LeeDass;
      r.template_file = "lee_dass_512.dat";
      r.seed = seed;
      r.with_binder = binder;
      r.max_cycles = sc.lee_dass_cycles;
      r.id = fmt::format("leedass512_{}_s{}", binder ? "binder" : "nobinder", seed);
      r.fields = {{"BINDER", "ASBAL1995"},
                  {"SEED", std::to_string(seed)},
                  {"BINDER_C", binder ? "2E1 2E1 2E1 2E1" : "0 0 0 0"},
                  {"BINDER_N", binder ? "2E9 2E7 2E5 2E5" : "0 0 0 0"},
                  {"BINDER_S", binder ? "2E9 2E7 2E5 2E5" : "0 0 0 0"},
                  {"COH", binder ? "1E5" : "0"}};
      runs.push_back(r);
    }
    for (bool exact : {false, true}) {
      if (exact && !sc.exact_series) continue;
      for (const auto& t : temperature)
        for (bool unconfined : {true, false}) {
          RunSpec r;
          r.group = Group::Temperature;
          r.template_file = "temperature_150.dat";
          r.seed = seed;
          r.exact = exact;
          r.T_C = t.T_C;
          r.unconfined = unconfined;
          r.id = fmt::format("temp150_{}C_{}_{}_s{}", num(t.T_C), unconfined ? "unconf" : "constP", exact ? "exact" : "1995", seed);
          r.fields = {{"TITLE", fmt::format("asbal validate: 150 particles at {} C, {}, {}, seed {}", num(t.T_C),
                                            unconfined ? "unconfined compression" : "constant P 300 kPa",
                                            exact ? "EXACT" : "ASBAL1995", seed)},
                      {"BINDER", exact ? "EXACT" : "ASBAL1995"},
                      {"SEED", std::to_string(seed)},
                      {"EXPANSION", fmt::format("{} {} DECIMALS={}", kExpansionLaw.alpha_per_C, kExpansionLaw.Tref_C,
                                                kRadiusDecimals)},
                      {"SERVO", unconfined ? "S11=0 S22=0" : "S0=-3E5"},
                      {"TEST", std::to_string(sc.temperature_test)}};
          temperature_fields(r.fields, opt, t.T_C);
          runs.push_back(r);
        }
    }
  }
  for (int k = 0; k < opt.seeds; ++k)
    for (const RunSpec& r : prony_runs(opt, 1995 + k)) runs.push_back(r);
  // The rest period: one seed, the 5 °C and 25 °C binders, both integrations.
  for (const auto& t : temperature) {
    if (t.T_C != 5 && t.T_C != 25) continue;
    for (bool exact : {false, true}) {
      RunSpec r;
      r.group = Group::Rest;
      r.template_file = "rest_150.dat";
      r.seed = 1995;
      r.exact = exact;
      r.T_C = t.T_C;
      r.rest_start = 5000 + sc.rest_load;
      r.id = fmt::format("rest150_{}C_{}", num(t.T_C), exact ? "exact" : "1995");
      r.fields = {{"TITLE", fmt::format("asbal validate: rest period after constant-P loading, {} C binder, {}", num(t.T_C),
                                        exact ? "EXACT" : "ASBAL1995")},
                  {"BINDER", exact ? "EXACT" : "ASBAL1995"},
                  {"SEED", "1995"},
                  {"LOAD", std::to_string(sc.rest_load)},
                  {"REST", std::to_string(sc.rest_hold)}};
      temperature_fields(r.fields, opt, t.T_C);
      runs.push_back(r);
    }
  }
  return runs;
}

std::string make_deck(const RunSpec& spec, const std::string& source_dir) {
  const std::string path = (fs::path(source_dir) / "validation" / spec.template_file).string();
  return cut_after_cycles(fill_template(read_text_file(path), spec.fields, path), spec.max_cycles);
}

namespace {

RunResult run_one(const RunSpec& spec, const RunnerOptions& opt) {
  RunResult r;
  r.spec = spec;
  const fs::path dir = fs::path(opt.work_dir) / spec.id;
  fs::create_directories(dir);
  r.deck_path = (dir / (spec.id + ".dat")).string();
  {
    const std::string text = make_deck(spec, opt.source_dir);
    const std::string tmp = r.deck_path + ".tmp";
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write the deck", tmp));
    fs::rename(tmp, r.deck_path);
  }
  deck::RunOptions ro;
  ro.out_dir = dir.string();
  ro.quiet = true;
  ro.threads = 1;
  const deck::RunSummary s = deck::run_deck_file(r.deck_path, ro);
  r.seconds = s.seconds;
  r.csv_path = (dir / (spec.id + ".csv")).string();
  r.series = deck::read_csv_series(r.csv_path);
  return r;
}

}  // namespace

std::vector<RunResult> run_all(const std::vector<RunSpec>& specs, const RunnerOptions& opt) {
  std::vector<RunResult> out(specs.size());
  std::vector<std::exception_ptr> errors(specs.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  std::size_t done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto show = [&](const char* last) {  // under `print`
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double left = done ? secs / static_cast<double>(done) * static_cast<double>(specs.size() - done) : 0;
    std::fprintf(stderr, "\r  asbal validate: %zu of %zu runs done (last %s), %.0f s so far, about %.0f s left   ", done,
                 specs.size(), last, secs, left);
    if (done == specs.size()) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  if (opt.progress) {
    std::lock_guard lock(print);
    show("none yet");
  }
  auto worker = [&] {
    for (std::size_t k = next++; k < specs.size(); k = next++) {
      try {
        out[k] = run_one(specs[k], opt);
        std::lock_guard lock(print);
        ++done;
        if (opt.verbose) std::fprintf(stderr, "asbal validate: %s done (%.1f s)\n", specs[k].id.c_str(), out[k].seconds);
        else if (opt.progress) show(specs[k].id.c_str());
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  const int n = std::max(1, opt.workers);
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (std::size_t k = 0; k < specs.size(); ++k) {
    if (!errors[k]) continue;
    try {
      std::rethrow_exception(errors[k]);
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("validation run {}: {}", specs[k].id, e.what()));
    }
  }
  return out;
}

}  // namespace asbal::validation
