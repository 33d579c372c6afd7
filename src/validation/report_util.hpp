// Small helpers shared by the report's figures and tables.
#pragma once

#include <string>
#include <vector>

#include "validation/validate.hpp"

namespace asbal::validation::report {

// Mean curve of the selected runs (seeds of one condition); empty when none is selected.
Curve mean_of(const Validation& v, const std::function<bool(const RunSpec&)>& pred);

bool is_example1(const RunSpec& s, bool exact);
bool is_constant_p_150(const RunSpec& s, double lmin, bool extension);  // ASBAL1995 runs
bool is_lee_dass(const RunSpec& s, bool binder);
bool is_temperature(const RunSpec& s, double T, bool unconfined, bool exact);

// "mean (min–max)" with `digits` decimals; just the mean when n == 1; "–" when n == 0.
std::string fmt_stat(const Stat& s, int digits);
std::string fmt_num(double v, int digits);
// Relative difference (asbal − published)/published as a signed percentage.
std::string fmt_rel(double asbal, double published);

inline constexpr long kStages[] = {5000, 8000, 11000, 13000, 18400};  // Table 3.1 cycles

}  // namespace asbal::validation::report
