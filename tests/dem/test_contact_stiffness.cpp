// The complex stiffness of a contact (ContactLaw::complex_stiffness): for the ASBAL law, the
// aggregate spring plus the binder's Burgers E*(ω), against the closed form E*(ω) = (i q1 ω − q2 ω²)/
// (1 + i p1 ω − p2 ω²) written from the p/q form of test_contact_util.hpp and against rheology's
// Burgers::complex_modulus, over 1e-4 … 1e4 Hz; zero where the contact carries nothing, tangential
// zero while it slides, zero at the no-tension cut.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "dem/contact_law.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

using testing::BurgersForm;
using testing::geometry;
using cd = std::complex<double>;

cd closed_form(const BinderConstants& b, double omega) {
  const BurgersForm f(b.Km, b.Cm, b.Kk, b.Ck);
  return cd(-f.q2 * omega * omega, f.q1 * omega) / cd(1 - f.p2 * omega * omega, f.p1 * omega);
}

std::vector<double> frequencies() {  // Hz, 8 per decade
  std::vector<double> f;
  for (int k = -32; k <= 32; ++k) f.push_back(std::pow(10.0, k / 8.0));
  return f;
}

double rel(cd a, cd b) { return std::abs(a - b) / std::abs(b); }

PairConstants binder_pair() {
  PairConstants c;
  c.kn = 2e5;
  c.ks = 1e5;
  c.binder_n = {2e6, 3e5, 1e5, 4e4};  // Km Cm Kk Ck
  c.binder_s = {1e6, 2e5, 3e5, 1e5};
  c.mu_p = 0.5;
  c.mu_a = 0.5;
  c.lmin = 0.1;
  c.coh_a = 1e6;  // no sliding
  return c;
}

constexpr double kDt = 1e-4;

// A contact loaded in compression and shear for a few steps, at gap `gap`.
ContactState loaded(const PairConstants& c, double gap, bool* sliding = nullptr) {
  ContactState s;
  ContactResult r;
  for (int i = 0; i < 5; ++i)
    r = asbal_update(geometry(Vec3(1, 2, 2), gap, 1, 1.5, Vec3(-0.03, -0.04, 0.01)), c, kDt, s);  // closing
  if (sliding) *sliding = r.sliding;
  return s;
}

void expect_burgers(double gap, double kn, double ks) {
  const PairConstants c = binder_pair();
  bool sliding = true;
  const ContactState s = loaded(c, gap, &sliding);
  ASSERT_FALSE(sliding);
  ASSERT_GT(s.fn_agg + s.fn_bind, 0);
  const ContactGeometry g = geometry(Vec3(1, 2, 2), gap, 1, 1.5);
  const auto law = make_contact_law("asbal");
  double worst = 0;
  for (double f : frequencies()) {
    const double w = 2 * std::numbers::pi * f;
    const ContactStiffness k = asbal_complex_stiffness(g, c, kDt, s, false, w);
    const cd n_ref = kn + closed_form(c.binder_n, w), t_ref = ks + closed_form(c.binder_s, w);
    worst = std::max({worst, rel(k.normal, n_ref), rel(k.tangential, t_ref)});
    EXPECT_LE(rel(k.normal - kn, c.binder_n.burgers().complex_modulus(w)), 1e-12) << f << " Hz";
    EXPECT_LE(rel(k.tangential - ks, c.binder_s.burgers().complex_modulus(w)), 1e-12) << f << " Hz";
    const auto v = law->complex_stiffness(g, c, kDt, s, false, w);  // through the registry's law
    ASSERT_TRUE(v.has_value());
    EXPECT_EQ(v->normal, k.normal);
    EXPECT_EQ(v->tangential, k.tangential);
  }
  EXPECT_LE(worst, 1e-12);
  // the limits: E*(ω → 0) → 0 (the Maxwell dashpot flows), E*(ω → ∞) → Km (the Maxwell spring)
  const ContactStiffness lo = asbal_complex_stiffness(g, c, kDt, s, false, 1e-9);
  const ContactStiffness hi = asbal_complex_stiffness(g, c, kDt, s, false, 1e12);
  EXPECT_NEAR(std::abs(lo.normal - kn), 0, 1e-6 * c.binder_n.Km);
  EXPECT_NEAR(hi.normal.real() - kn, c.binder_n.Km, 1e-6 * c.binder_n.Km);
}

TEST(ContactStiffness, TypeIIsAggregateSpringPlusBurgers) { expect_burgers(-0.01, 2e5, 1e5); }
TEST(ContactStiffness, TypeIIIsTheBurgersBinderAlone) { expect_burgers(0.05, 0, 0); }

TEST(ContactStiffness, ZeroWhereTheContactCarriesNothing) {
  const PairConstants c = binder_pair();
  const double w = 2 * std::numbers::pi * 10;
  const ContactState s = loaded(c, -0.01);
  // out of range (L > Lmin)
  const ContactStiffness out = asbal_complex_stiffness(geometry(Vec3::UnitX(), 0.2, 1, 1.5), c, kDt, s, false, w);
  EXPECT_EQ(out.normal, cd(0));
  EXPECT_EQ(out.tangential, cd(0));
  // a fresh contact (no force yet)
  const ContactStiffness fresh =
      asbal_complex_stiffness(geometry(Vec3::UnitX(), 0.05, 1, 1.5), c, kDt, ContactState{}, false, w);
  EXPECT_EQ(fresh.normal, cd(0));
  EXPECT_EQ(fresh.tangential, cd(0));
  // a Type II contact without binder: nothing carried
  PairConstants dry = c;
  dry.binder_n = dry.binder_s = {};
  const ContactState sd = loaded(dry, 0.05);
  const ContactStiffness k = asbal_complex_stiffness(geometry(Vec3::UnitX(), 0.05, 1, 1.5), dry, kDt, sd, false, w);
  EXPECT_EQ(k.normal, cd(0));
  EXPECT_EQ(k.tangential, cd(0));
}

TEST(ContactStiffness, TensionCutUnlessTensionIsKept) {
  PairConstants c = binder_pair();
  const double w = 2 * std::numbers::pi * 10;
  const ContactGeometry g = geometry(Vec3::UnitX(), 0.05, 1, 1.5, Vec3(0.05, 0, 0));  // opening
  for (bool tension : {false, true}) {
    c.binder_tension = tension;
    ContactState s;
    for (int i = 0; i < 3; ++i) asbal_update(g, c, kDt, s);
    const ContactStiffness k = asbal_complex_stiffness(g, c, kDt, s, false, w);
    if (!tension) {
      EXPECT_EQ(s.fn_bind, 0);  // the law cut it
      EXPECT_EQ(k.normal, cd(0));
      EXPECT_EQ(k.tangential, cd(0));
    } else {
      EXPECT_LT(s.fn_bind, 0);  // pulled
      EXPECT_LE(rel(k.normal, closed_form(c.binder_n, w)), 1e-12);
      EXPECT_LE(rel(k.tangential, closed_form(c.binder_s, w)), 1e-12);
    }
  }
}

TEST(ContactStiffness, SlidingHasNoTangentialStiffness) {
  PairConstants c = binder_pair();
  c.coh_a = 0;
  c.mu_p = c.mu_a = 1e-3;
  bool sliding = false;
  const ContactState s = loaded(c, -0.01, &sliding);
  ASSERT_TRUE(sliding);
  const double w = 2 * std::numbers::pi * 3;
  const ContactStiffness k = asbal_complex_stiffness(geometry(Vec3(1, 2, 2), -0.01, 1, 1.5), c, kDt, s, true, w);
  EXPECT_EQ(k.tangential, cd(0));
  EXPECT_LE(rel(k.normal, c.kn + closed_form(c.binder_n, w)), 1e-12);
}

// Hertz: dFn/dδ of Fn = (4/3) E* sqrt(R*) δ^1.5 by central differences, and Mindlin's 8 G* sqrt(R* δ).
TEST(ContactStiffness, HertzTangentStiffness) {
  PairConstants c;
  c.hertz = {true, 3e9, 0.25, 2e9, 0.3};
  c.lmin = 0;
  const double ra = 1e-3, rb = 2e-3, delta = 1e-6;
  const auto fn = [&](double d) {
    ContactState s;
    return asbal_update(geometry(Vec3::UnitZ(), -d, ra, rb), c, 1e-6, s).fn;
  };
  const ContactState s = [&] {
    ContactState st;
    asbal_update(geometry(Vec3::UnitZ(), -delta, ra, rb), c, 1e-6, st);
    return st;
  }();
  const ContactStiffness k = asbal_complex_stiffness(geometry(Vec3::UnitZ(), -delta, ra, rb), c, 1e-6, s, false, 1.0);
  const double h = 1e-3 * delta;
  const double dfdd = (fn(delta + h) - fn(delta - h)) / (2 * h);
  EXPECT_NEAR(k.normal.real(), dfdd, 1e-6 * dfdd);
  EXPECT_EQ(k.normal.imag(), 0);
  const double Gs = 1 / ((2 - 0.25) / 3e9 + (2 - 0.3) / 2e9), R = ra * rb / (ra + rb);
  EXPECT_NEAR(k.tangential.real(), 8 * Gs * std::sqrt(R * delta), 1e-12 * k.tangential.real());
}

// The 1995 increment is a spring of stiffness increment/dt, which tends to Km as dt → 0.
TEST(ContactStiffness, Asbal1995BinderIsASpring) {
  PairConstants c = binder_pair();
  c.integration = BinderIntegration::Asbal1995;
  const double dt = 1e-9;
  ContactState s;
  for (int i = 0; i < 3; ++i) asbal_update(geometry(Vec3::UnitX(), 0.05, 1, 1.5, Vec3(-0.02, 0, 0)), c, dt, s);
  const ContactStiffness k = asbal_complex_stiffness(geometry(Vec3::UnitX(), 0.05, 1, 1.5), c, dt, s, false, 100.0);
  EXPECT_EQ(k.normal.imag(), 0);
  EXPECT_NEAR(k.normal.real(), c.binder_n.Km, 1e-3 * c.binder_n.Km);
}

}  // namespace
}  // namespace asbal::dem
