// §5's Prony runs in docs/validation.md: AAB-1's Prony binder, binder tension with a strength and film
// constants, beside the ASBAL1995 and EXACT unconfined peaks of the temperature series.
#pragma once

#include <string>

#include "validation/validate.hpp"

namespace asbal::validation::report {

struct PronyFindings {
  std::string markdown;          // the subsection (empty without Prony runs)
  std::string peaks;             // mean peak q at 5/15/25/35 °C, kPa
  bool falling_every_seed = false, faster_higher_every_seed = false;
};

PronyFindings prony_findings(const Validation& v);

}  // namespace asbal::validation::report
