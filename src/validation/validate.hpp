// asbal validate: the dissertation's numerical experiments re-run from validation/*.dat and the
// results set beside the published ones (docs/validation.md). This is the library entry point; the
// CLI (src/cli/validate_cmd.cpp) and the trend test call it.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "validation/analysis.hpp"
#include "validation/experiments.hpp"
#include "validation/temperature_inputs.hpp"

namespace asbal::validation {

struct ValidateOptions {
  std::string source_dir = ".";          // repository root: validation/*.dat, data/, validation/discussion.md
  std::string out_dir = "docs";          // validation.md and validation/*.png, *.svg
  std::string work_dir = "out/validate"; // one directory per run: the deck run, NAME.csv, .out, .log
  bool quick = false;                    // Scale::quick() and one seed
  int seeds = 3;
  int workers = 2;
  bool verbose = false;
  bool progress = false;                 // a progress line on stderr (set when it is a terminal)
  std::set<Group> groups;                // only these experiments (empty: all)
};

struct Run {
  RunSpec spec;
  Curve test;        // from spec.test_start on
  double seconds = 0;
  std::string deck_path, csv_path;
};

struct Validation {
  ValidateOptions options;
  Scale scale;
  int seeds = 0;
  std::vector<TemperatureInputs> temperature;  // 5, 15, 25, 35 °C
  std::vector<Run> runs;
  double run_seconds = 0;                      // wall time of all runs

  std::vector<const Run*> select(const std::function<bool(const RunSpec&)>& pred) const;
};

// Fits the binder at each temperature from source_dir/data/aab1_frequency_sweep.csv, plans and runs
// every experiment. Throws std::runtime_error naming the run or file that failed.
Validation run_validation(const ValidateOptions& opt);

// Summary numbers of a set of runs (one per seed): the statistic of f over them.
Stat over(const std::vector<const Run*>& runs, const std::function<double(const Run&)>& f);
double peak_q_kPa(const Run& r);              // largest deviatoric stress of the test
double final_dilation_pct(const Run& r);      // volumetric strain at the end of the test (+ = dilation)

}  // namespace asbal::validation
