// asbal validate: re-run the dissertation's numerical experiments from validation/*.dat and write
// docs/validation.md with its figures (src/validation/).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "validation/report.hpp"
#include "validation/validate.hpp"

namespace asbal::cli {

void add_validate_command(CLI::App& app) {
  struct Args {
    validation::ValidateOptions o;
    bool out_given = false;
  };
  auto a = std::make_shared<Args>();
  auto* v = app.add_subcommand("validate",
                               "Re-run the dissertation's numerical experiments (validation/*.dat) and write validation.md "
                               "with its figures, every result beside the published one");
  auto* out = v->add_option("--out", a->o.out_dir, "directory of validation.md and validation/*.png, *.svg (default: docs; "
                                                    "with --quick: out/validate-quick)");
  v->add_flag("--quick", a->o.quick, "reduced runs (fewer cycles, one seed), as the CI trend test runs them");
  v->add_option("--seeds", a->o.seeds, "packings per experiment: seeds 1995, 1996, ... (default 3)")
      ->check(CLI::Range(1, 20));
  v->add_option("--source", a->o.source_dir, "repository root holding validation/ and data/ (default: .)");
  v->add_option("--work", a->o.work_dir, "directory for the runs' decks and outputs (default: out/validate)");
  v->add_option("--workers", a->o.workers, "runs at a time, each on one engine thread (default 2; results do not depend on it)")
      ->check(CLI::Range(1, 64));
  v->add_flag("--verbose,-v", a->o.verbose, "a line per finished run");
  v->callback([a, out] {
    const auto t0 = std::chrono::steady_clock::now();
    validation::ValidateOptions o = a->o;
    if (o.quick && out->count() == 0) o.out_dir = "out/validate-quick";
    o.progress = isatty(fileno(stderr)) != 0;
    const validation::Validation val = validation::run_validation(o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const validation::ReportFiles f = validation::write_report(val, secs);
    fmt::print("{} runs in {:.0f} s; wrote {} and {} figure files\n", val.runs.size(), val.run_seconds, f.markdown,
               f.figures.size());
  });
}

}  // namespace asbal::cli
