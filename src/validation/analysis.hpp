// What the report reads off a run's time series (NAME.csv of docs/deck.md). Units of the results:
// strains in %, stresses in kPa (compression positive, as the dissertation plots them), counts as
// the engine reports them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "deck/post.hpp"

namespace asbal::validation {

// The rows from cycle `start` on (a row per cycle: repeated cycles keep the last row), strains
// relative to the row at `start`.
struct Curve {
  std::vector<double> cycle;
  std::vector<double> dev_strain_pct;    // |ed − ed0| × 100 (the dissertation's deviatoric strain)
  std::vector<double> axial_strain_pct;  // |e33 − e33_0| × 100
  std::vector<double> vol_strain_pct;    // (ev − ev0) × 100: positive = dilation
  std::vector<double> q_kPa;             // deviatoric stress
  std::vector<double> sz_kPa;            // −s33: axial (z) stress, compression positive
  std::vector<double> lateral_kPa;       // −(s11 + s22)/2
  std::vector<double> vma, coord, type1, type2, sliding, disp_mm, rot_deg;
  std::size_t size() const { return cycle.size(); }
  std::size_t index_at(long c) const;    // the row at cycle c; throws when there is none
};
Curve test_curve(const deck::Series& s, long start, const std::string& source);
// Rows from `start` to `end` (inclusive; end < 0: to the last row).
Curve slice(const Curve& c, long start, long end);
// The rows whose cycle `keep` accepts.
Curve keep_rows(const Curve& c, const std::function<bool(long cycle)>& keep);

struct Peak {
  double value = 0;
  double at = 0;      // x at the peak
  long cycle = 0;
};
Peak peak_of(const Curve& c, const std::vector<double>& y, const std::vector<double>& x);

// Least-squares slope of y against x (in the same units as y per unit of x) over x in [0, x_max].
double initial_slope(const std::vector<double>& x, const std::vector<double>& y, double x_max);

// Mean and range of a set of values (one per seed).
struct Stat {
  double mean = 0, min = 0, max = 0;
  int n = 0;
};
Stat stat_of(const std::vector<double>& v);

// Row-wise mean of curves that share their cycles (seeds of one experiment); rows that every curve
// has are kept.
Curve mean_curve(const std::vector<const Curve*>& curves);

}  // namespace asbal::validation
