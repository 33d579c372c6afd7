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

double dry_area(double ra, double rb, double distance) {
  const double d = distance;
  if (!(d < ra + rb) || !(d > std::abs(ra - rb))) return 0;
  const double d2 = d * d, dr = ra * ra - rb * rb;
  const double y2 = (2 * (ra * ra + rb * rb) * d2 - d2 * d2 - dr * dr) / (4 * d2);
  return y2 > 0 ? std::numbers::pi * y2 : 0;
}

}  // namespace asbal::dem
