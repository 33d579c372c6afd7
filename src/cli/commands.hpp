// The subcommands of the asbal program. Each group lives in its own file and registers itself on
// the parent command it is given; the program's main() only wires the groups together.
#pragma once

#include <CLI/CLI.hpp>

namespace asbal::cli {

void add_rheology_element_commands(CLI::App& rheology);  // schedule, sweep
void add_rheology_binder_commands(CLI::App& rheology);   // mastercurve, shift, prony, burgers, tables
void add_run_command(CLI::App& app);                     // run DECK
void add_post_command(CLI::App& app);                    // post NAME.csv
void add_bench_command(CLI::App& app);                   // bench
void add_validate_command(CLI::App& app);                // validate
void add_specimen_command(CLI::App& app);                // specimen GRADATION
void add_lab_command(CLI::App& app);                     // lab dynamic-modulus | master-curve
void add_lab_master_curve_command(CLI::App* lab);        // lab master-curve SPEC.sav
void add_lab_flow_number_commands(CLI::App* lab);       // lab flow-number | creep SPEC.sav
void add_sweep_command(CLI::App& app);                   // sweep SPEC (the Python module's runner)

}  // namespace asbal::cli
