// The flow number of a repeated-load test (AASHTO T 378 / NCHRP 9-29): the permanent axial strain
// εp(N) fitted by Francken's model, εp = A N^B + C (e^{D N} − 1), and the flow number the cycle at which
// the permanent strain rate dεp/dN is smallest (the onset of tertiary flow: d²εp/dN² = 0).
#pragma once

#include <optional>
#include <vector>

namespace asbal::lab {

struct Francken {
  double A = 0, B = 0, C = 0, D = 0;
  [[nodiscard]] double strain(double N) const;
  [[nodiscard]] double rate(double N) const;        // dεp/dN
  [[nodiscard]] double curvature(double N) const;   // d²εp/dN²
};

struct FlowNumber {
  Francken fit;
  double rms = 0;                  // of the fit, in strain
  std::optional<double> flow_number;  // none: no tertiary flow within the cycles tested
};

// Fits cycles (1-based counts) and permanent strains (positive in compression); needs six points or more.
FlowNumber flow_number(const std::vector<double>& cycles, const std::vector<double>& permanent_strain);

}  // namespace asbal::lab
