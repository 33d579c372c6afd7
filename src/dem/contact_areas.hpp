// Appendix A contact areas (docs/model.md §4.3), inline and written as selections so that the vector pair
// loop (elastic_lanes.cpp) evaluates them lane by lane with the scalar law's rounding.
#pragma once

#include <cmath>
#include <numbers>

namespace asbal::dem {

// A_pap at h = Lmin/2 ≥ 0: the intersection circle of the coating surfaces (radii Ra+h, Rb+h)
// with centres Ra+Rb+h apart (exactly 0 without a coating: x² has the factor h).
inline double binder_area(double ra, double rb, double lmin) {
  const double h = 0.5 * lmin;
  const double s = ra + rb;
  const double x2 = (h * (h * (h * (3 * h + 8 * s) + 4 * (ra * ra + 5 * ra * rb + rb * rb)) + 8 * ra * rb * s)) /
                    (4 * (s + h) * (s + h));
  return std::numbers::pi * x2;
}

// A_pp of overlapping spheres D apart (0 if apart): π [2(Ra² + Rb²)D² − D⁴ − (Ra² − Rb²)²]/(4D²),
// factored as π ((Ra+Rb)² − D²)(D² − (Ra−Rb)²)/(4D²) so that small overlaps lose no digits.
inline double dry_area(double ra, double rb, double distance) {
  const double d = distance, s = ra + rb, m = std::abs(ra - rb);
  const double a = std::numbers::pi * ((s - d) * (s + d)) * ((d - m) * (d + m)) / (4 * d * d);
  return (d < s ? 1.0 : 0.0) * (d > m ? 1.0 : 0.0) != 0 ? a : 0.0;
}

}  // namespace asbal::dem
