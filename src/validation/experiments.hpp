// The dissertation's numerical experiments as runs of the deck templates in validation/: what each
// run is (RunSpec), the plan of every run for a set of seeds, and running them (each run: fill the
// template, write the deck beside its outputs, run it with deck::run_deck_file, read NAME.csv back).
#pragma once

#include <string>
#include <vector>

#include "deck/post.hpp"
#include "validation/deck_template.hpp"
#include "validation/temperature_inputs.hpp"

namespace asbal::validation {

enum class Group { Example1, Thickness, Extension, LeeDass, Temperature, Rest, Prony };
std::string to_string(Group g);

struct RunSpec {
  std::string id;             // unique: directory and deck name of the run
  Group group = Group::Example1;
  std::string template_file;  // file name under validation/
  Fields fields;              // the template's fields
  long max_cycles = 0;        // > 0: the deck is cut after this many cycles (quick runs)
  long test_start = 5000;     // cycle at which the test (loading) starts
  long rest_start = 0;        // Rest: cycle at which the strain is held
  // What distinguishes the run (for selecting and labelling).
  int seed = 0;
  bool exact = false;         // BINDER EXACT (else ASBAL1995)
  double lmin_mm = 0.4;
  bool extension = false;
  bool with_binder = true;
  double T_C = 0;
  bool unconfined = false;
  double rate = 1e-3;         // axial strain rate of the test, 1/s (Prony)
};

// Cycle counts of the experiments. full(): as the dissertation's decks; quick(): reduced for CI.
struct Scale {
  long test_a = 2800, test_b = 2800, test_c = 1800, test_d = 5200;  // Example 1 test stages
  long temperature_test = 13600;
  long lee_dass_cycles = 0;   // > 0: Example 2 cut after this many cycles in all
  long rest_load = 3000, rest_hold = 1000;
  long prony_test = 10000;    // Prony: test cycles (1 % axial strain at 1e-3 /s, the film binder's time step)
  bool exact_series = true;   // also run the temperature series with BINDER EXACT
  static Scale full() { return {}; }
  static Scale quick();
};

struct PlanOptions {
  int seeds = 3;              // seeds 1995, 1996, ...
  Scale scale = Scale::full();
  std::vector<double> temperatures{5, 15, 25, 35};
  std::string sweep_file = "data/aab1_frequency_sweep.csv";  // the isotherms the temperature decks fit (ISOTHERMS)
  std::string binder_model_file = "data/aab1_binder_model.json";  // the Prony runs' binder (BMODEL)
};

// The Prony runs' bond (BOND): tensile strength (Pa) on A_pap and softening separation (mm).
inline constexpr double kBondStrengthPa = 1e6, kBondSofteningMm = 0.01;

// Every run of the validation; `temperature` holds the inputs at each of opt.temperatures.
std::vector<RunSpec> plan_runs(const PlanOptions& opt, const std::vector<TemperatureInputs>& temperature);

struct RunResult {
  RunSpec spec;
  deck::Series series;
  double seconds = 0;
  std::string deck_path, csv_path;
};

struct RunnerOptions {
  std::string source_dir = ".";      // repository root: validation/*.dat
  std::string work_dir = "out/validate";
  int workers = 2;                    // runs at a time (each run uses one engine thread)
  bool verbose = false;               // a line on stderr per finished run
  bool progress = false;              // a progress line on stderr (a terminal), rewritten per finished run
};

// Runs every spec (independent runs, `workers` at a time; the results do not depend on it) and
// returns them in the order of `specs`. Rethrows the first failure, naming the run.
std::vector<RunResult> run_all(const std::vector<RunSpec>& specs, const RunnerOptions& opt);

// The filled deck text of a spec (template read from source_dir/validation/).
std::string make_deck(const RunSpec& spec, const std::string& source_dir);

}  // namespace asbal::validation
