// Appendix A contact areas against direct sphere–sphere intersection geometry, the Mohr–Coulomb
// limit of Type I and Type II contacts, and binder-film contact constants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/contact_law.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

using testing::geometry;
constexpr double kPi = std::numbers::pi;

// Circle where spheres of radii R1, R2 with centres d apart intersect: the plane sits at
// x = (d² + R1² − R2²)/(2d) from the first centre and the circle's radius² is R1² − x².
double intersection_area(double R1, double R2, double d) {
  const double x = (d * d + R1 * R1 - R2 * R2) / (2 * d);
  return kPi * (R1 * R1 - x * x);
}
// R1² − x² loses digits when the circle is small: its round-off is about ε·(size)² with size ≥ d, R1, R2.
double direct_tolerance(double size, double area) { return 1e-14 * size * size * kPi + 1e-13 * area; }

TEST(ContactAreas, BinderAreaIsTheIntersectionOfTheCoatings) {
  for (double ra : {0.5, 2.0, 4.75}) {
    for (double rb : {0.5, 1.3, 9.5}) {
      for (double lmin : {0.01, 0.4, 1.0}) {
        const double h = lmin / 2;
        const double direct = intersection_area(ra + h, rb + h, ra + rb + h);
        EXPECT_NEAR(binder_area(ra, rb, lmin), direct, direct_tolerance(ra + rb + h, direct)) << ra << " " << rb << " " << lmin;
      }
    }
  }
  // Equal radii, (A.10): π [3h⁴ + 16 r h³ + 28 r² h² + 16 r³ h] / [4 (2r + h)²].
  for (double r : {0.5, 3.0}) {
    const double h = 0.2;
    const double a10 = kPi * (3 * std::pow(h, 4) + 16 * r * std::pow(h, 3) + 28 * r * r * h * h + 16 * std::pow(r, 3) * h) /
                       (4 * std::pow(2 * r + h, 2));
    EXPECT_NEAR(binder_area(r, r, 2 * h), a10, 1e-12 * a10);
  }
  EXPECT_EQ(binder_area(1, 1, 0), 0);
}

TEST(ContactAreas, DryAreaIsTheIntersectionOfTheSpheres) {
  for (double ra : {0.5, 2.0}) {
    for (double rb : {0.7, 3.0}) {
      for (double frac : {1e-6, 1e-3, 0.1}) {
        const double d = (ra + rb) * (1 - frac);
        const double direct = intersection_area(ra, rb, d);
        EXPECT_NEAR(dry_area(ra, rb, d), direct, direct_tolerance(ra + rb, direct)) << ra << " " << rb << " " << frac;
      }
    }
  }
  // Equal radii: π (4 r² D² − D⁴)/(4 D²).
  const double r = 1.5, D = 2.9;
  EXPECT_NEAR(dry_area(r, r, D), kPi * (4 * r * r * D * D - std::pow(D, 4)) / (4 * D * D), 1e-12);
  EXPECT_EQ(dry_area(1, 2, 3), 0);     // touching
  EXPECT_EQ(dry_area(1, 2, 3.5), 0);   // apart
  EXPECT_EQ(dry_area(1, 3, 1.5), 0);   // one inside the other: no contact circle
}

// Shearing a contact at constant velocity until it slides: from then on |Fs| = Fs,max exactly, along
// the sliding direction, with the sliding flag; before it, the flag is off.
void shear_until_sliding(const PairConstants& c, const ContactGeometry& g0, double dt, double fs_max_expected) {
  ContactState s;
  const Vec3 t = (g0.normal.cross(Vec3(0.3, -0.4, 0.86))).normalized();
  bool slid = false;
  for (int k = 0; k < 2000; ++k) {
    ContactGeometry g = g0;
    g.rel_velocity = g0.rel_velocity + 0.01 * t;
    const ContactResult r = asbal_update(g, c, dt, s);
    if (!r.sliding) {
      ASSERT_FALSE(slid) << "stopped sliding at step " << k;
      EXPECT_LE(r.fs.norm(), fs_max_expected * (1 + 1e-12));
      continue;
    }
    slid = true;
    EXPECT_NEAR(r.fs.norm(), fs_max_expected, 1e-12 * fs_max_expected) << "step " << k;  // round-off
    EXPECT_LT((r.fs / r.fs.norm() + t).norm(), 1e-9);  // opposes the slip of b
  }
  EXPECT_TRUE(slid);
}

TEST(ContactMohrCoulomb, TypeISlidesAtItsLimit) {
  PairConstants c;
  c.kn = 1e6;
  c.ks = 5e5;
  c.mu_p = 0.3;
  c.mu_a = 0.2;
  c.coh_p = 40;
  c.coh_a = 25;
  c.lmin = 0.4;
  const double ra = 2, rb = 3, delta = 1e-3;
  const Vec3 n = Vec3(1, 1, 1).normalized();
  const ContactGeometry g = geometry(n, -delta, ra, rb);
  const double fn = c.kn * delta;  // the first step starts the spring at kn δ; no normal motion after
  const double d = ra + rb - delta;
  const double A_pp = intersection_area(ra, rb, d), A_pap = intersection_area(ra + 0.2, rb + 0.2, ra + rb + 0.2);
  shear_until_sliding(c, g, 1e-3, (c.mu_p + c.mu_a) * fn + c.coh_p * A_pp + c.coh_a * A_pap);
}

TEST(ContactMohrCoulomb, TypeIISlidesAtItsLimit) {
  PairConstants c;
  c.mu_p = 0.3;  // not used in Type II
  c.mu_a = 0.2;
  c.coh_p = 40;  // not used in Type II
  c.coh_a = 2;
  c.lmin = 0.4;
  c.binder_n = {1e6, 1e5, 1e5, 1e5};
  c.binder_s = {5e5, 1e5, 1e5, 1e5};
  c.integration = BinderIntegration::Asbal1995;  // holds its normal force exactly at zero velocity
  const double ra = 1, rb = 1.5;
  const Vec3 n = Vec3(0, -1, 0);
  ContactState s;
  // One compressive step, then check the normal force it leaves.
  const ContactResult r0 = asbal_update(geometry(n, 0.1, ra, rb, -0.02 * n), c, 1e-3, s);
  const double fn = r0.fn;
  ASSERT_GT(fn, 0);
  ContactState s2 = s;
  const Vec3 t = (n.cross(Vec3(0.3, -0.4, 0.86))).normalized();
  bool slid = false;
  const double A_pap = intersection_area(ra + 0.2, rb + 0.2, ra + rb + 0.2);
  const double fs_max = c.mu_a * fn + c.coh_a * A_pap;
  for (int k = 0; k < 5000 && !slid; ++k) {
    const ContactResult r = asbal_update(geometry(n, 0.1, ra, rb, 0.01 * t), c, 1e-3, s2);
    EXPECT_EQ(r.fn, fn);
    if (r.sliding) {
      slid = true;
      EXPECT_NEAR(r.fs.norm(), fs_max, 1e-12 * fs_max);  // tolerance: round-off
    }
  }
  EXPECT_TRUE(slid);
  // Fs,max = 0 (no friction, no cohesion): the shear force is zeroed and the contact counts as sliding.
  c.mu_a = 0;
  c.coh_a = 0;
  const ContactResult r = asbal_update(geometry(n, 0.1, ra, rb, 0.01 * t), c, 1e-3, s2);
  EXPECT_TRUE(r.sliding);
  EXPECT_EQ(r.fs.norm(), 0);
  EXPECT_EQ(r.fn, fn);
}

// Sliding scales the aggregate and binder shear forces by the same factor.
TEST(ContactMohrCoulomb, SlidingScalesAggregateAndBinderAlike) {
  PairConstants c;
  c.kn = 1e6;
  c.ks = 1e6;
  c.mu_p = 0.5;
  c.lmin = 0.2;
  c.binder_s = {1e6, 1e3, 1e5, 1e5};
  ContactState s;
  const Vec3 n = Vec3::UnitX();
  asbal_update(geometry(n, -1e-4, 1, 1), c, 1e-3, s);
  const ContactResult r = asbal_update(geometry(n, -1e-4, 1, 1, Vec3(0, 1, 0)), c, 1e-3, s);
  ASSERT_TRUE(r.sliding);
  EXPECT_NEAR(r.fs.norm(), 0.5 * 100, 1e-12 * 50);
  // Both parts point the same way (−y) and their ratio is that of the unscaled increments.
  const double kb = rheology::asbal1995_increment(c.binder_s.burgers(), 1.0, 1e-3);  // exact from rest = zero-state response
  EXPECT_NEAR(s.fs_agg.y() / s.fs_bind.y(), c.ks * 1e-3 / kb, 1e-12 * c.ks * 1e-3 / kb);
}

// K = E·A_pap/Lmin for every constant in the normal direction; E/3 in shear (docs/model.md §4.2).
TEST(ContactBinderFilm, ConstantsFromModuli) {
  const rheology::Burgers E{2e8, 3e9, 4e7, 5e8};
  const double A = binder_area(2, 3, 0.4), lmin = 0.4;
  const BinderConstants n = from_binder_film(E, A, lmin, false), s = from_binder_film(E, A, lmin, true);
  EXPECT_NEAR(n.Km, 2e8 * A / lmin, 1e-15 * n.Km);
  EXPECT_NEAR(n.Cm, 3e9 * A / lmin, 1e-15 * n.Cm);
  EXPECT_NEAR(n.Kk, 4e7 * A / lmin, 1e-15 * n.Kk);
  EXPECT_NEAR(n.Ck, 5e8 * A / lmin, 1e-15 * n.Ck);
  EXPECT_NEAR(s.Km, n.Km / 3, 1e-15 * n.Km);
  EXPECT_NEAR(s.Ck, n.Ck / 3, 1e-15 * n.Ck);
  EXPECT_TRUE(s.active());
  EXPECT_THROW(from_binder_film(E, A, 0, false), std::invalid_argument);
}

}  // namespace
}  // namespace asbal::dem
