// An aggregate gradation: sieve sizes (mm) and the percent of the aggregate's mass passing each,
// read from a CSV (`sieve_mm,percent_passing`, '#' comments) or a JSON file
// ({"sieves": [{"mm": 19, "passing": 100}, ...]}). Sieves may come in any order; the percent passing
// must not decrease with size, lie in [0, 100], and reach 100 at the largest sieve.
#pragma once

#include <string>
#include <vector>

namespace asbal::lab {

struct Sieve {
  double size_mm;
  double passing_pct;
  int line = 0;  // line in the source file (0: given in code)
};

struct Gradation {
  std::string source;
  std::vector<Sieve> sieves;  // ascending size

  // Percent passing at d (mm), interpolated linearly in log d between sieves; 100 above the largest,
  // and the smallest sieve's value below it.
  [[nodiscard]] double passing(double d_mm) const;
  // Nominal maximum aggregate size (Superpave): one sieve larger than the first sieve retaining
  // more than 10 %.
  [[nodiscard]] double nominal_max_mm() const;
};

// Checks the rules above; throws std::runtime_error "source:line: what was expected".
Gradation make_gradation(std::vector<Sieve> sieves, const std::string& source);
Gradation read_gradation_file(const std::string& path);
Gradation parse_gradation(const std::string& text, const std::string& source);  // CSV or JSON by content

}  // namespace asbal::lab
