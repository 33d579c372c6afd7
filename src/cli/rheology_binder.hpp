// Helpers shared by the binder subcommands (rheology_binder_cmd.cpp, rheology_tables_cmd.cpp).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "rheology/sweep_data.hpp"

namespace asbal::cli {

inline constexpr const char* kDefaultSweep = "data/aab1_frequency_sweep.csv";

// The --data file, or (when the option was left at its default and the file is absent) the
// built-in copy of Appendix G's sweep. `note` says which was used.
rheology::SweepData load_sweep(const std::string& path, bool given, std::string& note);

// The data are AAB-1's sweep (the file shipped in data/ or the built-in copy): its shift law applies.
bool is_aab1(const rheology::SweepData& d);

// Compact scientific notation with `sig` significant figures: 1.84e9, -9.8e-1.
std::string sci(double x, int sig = 3);

// Writes `text` to `path` through a temporary file in the same directory and a rename.
void write_file_atomic(const std::string& path, const std::string& text);

void add_rheology_tables_command(CLI::App& rheology);
void add_rheology_model_command(CLI::App& rheology);

}  // namespace asbal::cli
