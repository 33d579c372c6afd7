// Appendix A contact areas (model.md §4.3).
#include <cmath>
#include <numbers>

#include "dem/contact_law.hpp"

namespace asbal::dem {

// Intersection circle of the coating surfaces (radii Ra+h, Rb+h) with centres Ra+Rb+h apart, h = Lmin/2.
double binder_area(double ra, double rb, double lmin) {
  const double h = 0.5 * lmin;
  if (!(h > 0)) return 0;
  const double s = ra + rb;
  const double x2 = (h * (h * (h * (3 * h + 8 * s) + 4 * (ra * ra + 5 * ra * rb + rb * rb)) + 8 * ra * rb * s)) /
                    (4 * (s + h) * (s + h));
  return std::numbers::pi * x2;
}

// A_pp = π [2(Ra² + Rb²)D² − D⁴ − (Ra² − Rb²)²]/(4D²), factored as
// π ((Ra+Rb)² − D²)(D² − (Ra−Rb)²)/(4D²) so that small overlaps lose no digits.
double dry_area(double ra, double rb, double distance) {
  const double d = distance, s = ra + rb, m = std::abs(ra - rb);
  if (!(d < s) || !(d > m)) return 0;
  return std::numbers::pi * ((s - d) * (s + d)) * ((d - m) * (d + m)) / (4 * d * d);
}

}  // namespace asbal::dem
