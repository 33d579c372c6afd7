// Piecewise-constant strain-rate schedules and an element's response to one (docs/model.md §2.1).
//
// Schedule files are CSV: a header line naming the columns, then one stage per line:
//     t_start_s,t_end_s,rate_per_s            (strain rate in 1/s)
//  or t_start_s,t_end_s,rate_percent_per_s    (strain rate in %/s, as the dissertation writes it)
// Each stage starts where the previous one ended; blank lines and lines starting with '#' are skipped.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "rheology/elements.hpp"

namespace asbal::rheology {

struct Stage {
  double t_start, t_end;  // s
  double rate;            // strain rate, 1/s
};

struct Schedule {
  std::vector<Stage> stages;  // contiguous, each t_end > t_start
  double t_begin() const { return stages.front().t_start; }
  double t_end() const { return stages.back().t_end; }
};

// The dissertation's 300 s schedule of Figures 2.4–2.6 (+0.1, 0, −0.1, 0, +0.2, −0.2, 0, −0.1 %/s).
Schedule dissertation_schedule();

// Throw std::runtime_error "SOURCE:LINE: ..." on bad input.
Schedule parse_schedule(std::istream& in, const std::string& source);
Schedule read_schedule(const std::string& path);

// One output row. At every stage boundary two rows share the time: the end of the old stage (old
// rate) and the start of the new one (new rate); a Kelvin element's stress jump η Δε̇ shows there.
// The first row is the element at rest before the schedule starts (rate 0).
struct Sample {
  double t;       // s
  double strain;  // total strain
  double rate;    // strain rate of the stage, 1/s
  double stress;  // stress (units of the element's moduli)
};

enum class Evaluation {
  ClosedForm,  // the closed form of each stage from the state at its start
  Stepping,    // the stateful element advanced sample to sample (exact per step)
  // docs/model.md §2.1 chained stage by stage from σ(0) alone, σ̇(0+) = E1 ε̇0 (the dissertation's
  // derivation drops dσ(0)/dt): for Burgers this forgets the Kelvin part's state at every rate
  // change, so it is not the element's response; Maxwell and Kelvin are unaffected.
  Dissertation,
};

// The response from t_begin to t_end, sampled every dt on the grid t_begin + k dt plus the stage
// boundaries. The element starts at stress sigma0 with its dashpots at rest (Burgers: Kelvin spring
// carrying sigma0; Kelvin: strain sigma0/E).
inline constexpr long kMaxSamples = 10'000'000;  // respond(): at most this many samples (320 MB), or it throws
std::vector<Sample> respond(const Element& element, const Schedule& schedule, double dt,
                            Evaluation how = Evaluation::ClosedForm, double sigma0 = 0);

}  // namespace asbal::rheology
