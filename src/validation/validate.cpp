#include "validation/validate.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include <fmt/core.h>

#include "rheology/sweep_data.hpp"

namespace asbal::validation {
namespace fs = std::filesystem;

std::vector<const Run*> Validation::select(const std::function<bool(const RunSpec&)>& pred) const {
  std::vector<const Run*> out;
  for (const Run& r : runs)
    if (pred(r.spec)) out.push_back(&r);
  return out;
}

Validation run_validation(const ValidateOptions& opt) {
  const fs::path tmpl = fs::path(opt.source_dir) / "validation" / "constant_p_150.dat";
  if (!fs::exists(tmpl))
    throw std::runtime_error(fmt::format("{}: not found (run asbal validate in the repository root, or give --source)",
                                         tmpl.string()));
  Validation v;
  v.options = opt;
  v.scale = opt.quick ? Scale::quick() : Scale::full();
  v.seeds = opt.quick ? 1 : opt.seeds;
  PlanOptions po;
  po.sweep_file = fs::absolute(fs::path(opt.source_dir) / "data" / "aab1_frequency_sweep.csv").lexically_normal().string();
  po.binder_model_file =
      fs::absolute(fs::path(opt.source_dir) / "data" / "aab1_binder_model.json").lexically_normal().string();
  const auto sweep = rheology::read_sweep_file(po.sweep_file);
  for (double T : {5.0, 15.0, 25.0, 35.0}) v.temperature.push_back(temperature_inputs(sweep, T));

  po.seeds = v.seeds;
  po.scale = v.scale;
  std::vector<RunSpec> specs;
  for (auto& s : plan_runs(po, v.temperature))
    if (opt.groups.empty() || opt.groups.count(s.group)) specs.push_back(std::move(s));

  RunnerOptions ro;
  ro.source_dir = opt.source_dir;
  ro.work_dir = opt.work_dir;
  ro.workers = opt.workers;
  ro.verbose = opt.verbose;
  ro.progress = opt.progress;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RunResult> results = run_all(specs, ro);
  v.run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& r : results) {
    Run run;
    run.spec = r.spec;
    run.test = test_curve(r.series, r.spec.test_start, r.csv_path);
    run.seconds = r.seconds;
    run.deck_path = r.deck_path;
    run.csv_path = r.csv_path;
    v.runs.push_back(std::move(run));
  }
  return v;
}

Stat over(const std::vector<const Run*>& runs, const std::function<double(const Run&)>& f) {
  std::vector<double> v;
  for (const Run* r : runs) v.push_back(f(*r));
  return stat_of(v);
}

double peak_q_kPa(const Run& r) {
  const Curve c = r.spec.rest_start > 0 ? slice(r.test, 0, r.spec.rest_start) : r.test;
  return peak_of(c, c.q_kPa, c.dev_strain_pct).value;
}

double final_dilation_pct(const Run& r) { return r.test.vol_strain_pct.back(); }

}  // namespace asbal::validation
