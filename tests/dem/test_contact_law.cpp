// The contact law driven directly with prescribed geometry: classification, aggregate springs
// (linear and Hertz–Mindlin), no tension, moments, the prepare() cache and the law registry.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dem/contact_law.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

using testing::geometry;

PairConstants linear(double kn, double ks) {
  PairConstants c;
  c.kn = kn;
  c.ks = ks;
  c.mu_p = 1e6;  // no sliding unless a test wants it
  return c;
}

TEST(ContactLaw, TypeByGapAtTheBoundaries) {
  PairConstants c = linear(1e3, 1e3);
  c.lmin = 0.4;
  const Vec3 n = Vec3::UnitX();
  auto type_at = [&](double gap) {
    ContactState s;
    return asbal_update(geometry(n, gap, 1, 1), c, 1e-3, s).type;
  };
  EXPECT_EQ(type_at(0.4), ContactType::TypeII);  // L = Lmin is still Type II
  EXPECT_EQ(type_at(0.4 + 1e-12), ContactType::None);
  EXPECT_EQ(type_at(0.4 - 1e-12), ContactType::TypeII);
  EXPECT_EQ(type_at(1e-12), ContactType::TypeII);
  EXPECT_EQ(type_at(0.0), ContactType::TypeI);  // L = 0 is Type I
  EXPECT_EQ(type_at(-1e-12), ContactType::TypeI);
  c.lmin = 0;  // no coating: no Type II at all
  EXPECT_EQ(type_at(1e-12), ContactType::None);
  EXPECT_EQ(type_at(0.0), ContactType::TypeI);
}

TEST(ContactLaw, NoneClearsTheHistory) {
  const PairConstants c = linear(1e3, 1e3);
  ContactState s;
  asbal_update(geometry(Vec3::UnitX(), -1e-3, 1, 1, Vec3(0, 1, 0)), c, 1e-3, s);
  ASSERT_GT(s.fn_agg, 0);
  const ContactResult r = asbal_update(geometry(Vec3::UnitX(), 1e-3, 1, 1), c, 1e-3, s);
  EXPECT_EQ(r.type, ContactType::None);
  EXPECT_FALSE(r.carries_force());
  EXPECT_EQ(s.fn_agg, 0);
  EXPECT_EQ(s.fs_agg.norm(), 0);
  EXPECT_EQ(s.last_type, ContactType::None);
}

// Linear springs: a new Type I contact starts at kn·δ; then Fn ← Fn − kn Δun, Fs ← Fs − ks Δus.
TEST(ContactLaw, LinearSpringIncrements) {
  const double kn = 2e8, ks = 1e8, dt = 1e-3;
  const PairConstants c = linear(kn, ks);
  const Vec3 n = Vec3(1, 2, 2) / 3.0;
  const Vec3 t = Vec3(2, 1, -2) / 3.0;  // unit, n·t = 0
  ContactState s;
  ContactResult r = asbal_update(geometry(n, -1e-4, 2, 3), c, dt, s);
  EXPECT_NEAR(r.fn, kn * 1e-4, 1e-12 * kn * 1e-4);
  const Vec3 v = -0.05 * n + 0.02 * t;  // approaching and sliding
  r = asbal_update(geometry(n, -1e-4 - 0.05 * dt, 2, 3, v), c, dt, s);
  EXPECT_NEAR(r.fn, kn * (1e-4 + 0.05 * dt), 1e-12 * r.fn);  // tolerance: round-off
  EXPECT_NEAR((r.fs + ks * 0.02 * dt * t).norm(), 0, 1e-12 * r.fs.norm());
  EXPECT_NEAR((r.force_on_b - (r.fn * n + r.fs)).norm(), 0, 1e-12 * r.force_on_b.norm());
  EXPECT_GT(r.force_on_b.dot(n), 0);  // compression pushes b away from a
  EXPECT_TRUE(r.carries_force());
  EXPECT_FALSE(r.sliding);
}

// Hertz: Fn = (4/3) E* sqrt(R*) δ^1.5 from the current overlap, kt = 8 G* sqrt(R* δ).
TEST(ContactLaw, HertzNormalForceAndMindlinStiffness) {
  PairConstants c;
  c.mu_p = 1e6;
  c.hertz = {true, 3e10, 0.25, 2e10, 0.3};
  const double Ea = 2 * 3e10 * 1.25, Eb = 2 * 2e10 * 1.3;
  const double Es = 1 / ((1 - 0.0625) / Ea + (1 - 0.09) / Eb);
  const double Gs = 1 / ((2 - 0.25) / 3e10 + (2 - 0.3) / 2e10);
  const double ra = 1.5, rb = 4, Rs = ra * rb / (ra + rb), dt = 1e-4;
  const Vec3 n = Vec3(0, 0.6, 0.8);
  for (double delta : {1e-7, 1e-5, 1e-3, 2e-2}) {
    ContactState s;
    const ContactResult r = asbal_update(geometry(n, -delta, ra, rb), c, dt, s);
    const double expected = 4.0 / 3.0 * Es * std::sqrt(Rs) * std::pow(delta, 1.5);
    EXPECT_NEAR(r.fn, expected, 1e-12 * expected) << "delta " << delta;  // tolerance: round-off
    // Path independent: approaching further gives the Hertz force of the new overlap.
    const ContactResult r2 = asbal_update(geometry(n, -2 * delta, ra, rb, -n * (delta / dt)), c, dt, s);
    const double expected2 = 4.0 / 3.0 * Es * std::sqrt(Rs) * std::pow(2 * delta, 1.5);
    EXPECT_NEAR(r2.fn, expected2, 1e-12 * expected2);
    // One tangential step: |ΔFs| = kt |Δus|.
    ContactState s2;
    const Vec3 t = Vec3::UnitX();
    const ContactResult r3 = asbal_update(geometry(n, -delta, ra, rb, 0.3 * t), c, dt, s2);
    const double kt = 8 * Gs * std::sqrt(Rs * delta);
    EXPECT_NEAR(r3.fs.dot(t), -kt * 0.3 * dt, 1e-12 * kt * 0.3 * dt);
  }
}

// No tension: a separating Type I contact whose normal force would go negative carries nothing and
// its history restarts; with binder_tension the binder keeps its tension.
TEST(ContactLaw, NoTensionResetsTheContact) {
  PairConstants c = linear(1e6, 1e6);
  c.binder_n = {1e6, 1e5, 1e5, 1e5};
  c.binder_s = {1e6, 1e5, 1e5, 1e5};
  c.lmin = 0.1;
  const Vec3 n = Vec3::UnitY();
  ContactState s;
  asbal_update(geometry(n, -1e-4, 1, 1, Vec3(0.1, 0, 0)), c, 1e-3, s);
  ASSERT_GT(s.fn_agg, 0);
  // Separating at 1 length/time for 1e-3: kn·Δun = 1e3 ≫ kn·δ = 100, still Type I by gap.
  const ContactResult r = asbal_update(geometry(n, -1e-5, 1, 1, Vec3(0.1, 1, 0)), c, 1e-3, s);
  EXPECT_EQ(r.type, ContactType::TypeI);
  EXPECT_EQ(r.fn, 0);
  EXPECT_EQ(r.fs.norm(), 0);
  EXPECT_EQ(r.force_on_b.norm(), 0);
  EXPECT_EQ(r.torque_a.norm() + r.torque_b.norm(), 0);
  EXPECT_FALSE(r.carries_force());
  EXPECT_FALSE(r.sliding);
  EXPECT_EQ(s.fn_agg, 0);
  EXPECT_EQ(s.fn_bind, 0);
  EXPECT_EQ(s.uk_n, 0);
  EXPECT_EQ(s.fs_bind.norm() + s.uk_s.norm() + s.fs_agg.norm(), 0);

  // A Type II binder contact pulled apart: reset without, tension kept with binder_tension.
  for (bool tension : {false, true}) {
    c.binder_tension = tension;
    c.coh_a = 1e9;
    ContactState s2;
    const ContactResult r2 = asbal_update(geometry(n, 0.05, 1, 1, Vec3(0, 0.1, 0)), c, 1e-3, s2);
    EXPECT_EQ(r2.type, ContactType::TypeII);
    if (tension) {
      const double expected = -rheology::asbal1995_increment(c.binder_n.burgers(), 0.1, 1e-3);  // exact from rest == zero-state response
      EXPECT_NEAR(r2.fn, expected, 1e-12 * std::abs(expected));
      EXPECT_LT(r2.fn, 0);
      EXPECT_LT(r2.force_on_b.dot(n), 0);  // tension pulls b towards a
    } else {
      EXPECT_EQ(r2.fn, 0);
      EXPECT_EQ(s2.fn_bind, 0);
    }
  }
}

// Leaving Type I for Type II drops the aggregate forces (the aggregates no longer touch); the binder stays.
TEST(ContactLaw, TypeIToTypeIIDropsTheAggregateSpring) {
  PairConstants c = linear(1e6, 1e6);
  c.binder_n = {1e5, 1e5, 1e5, 1e5};
  c.integration = BinderIntegration::Asbal1995;
  c.lmin = 0.1;
  const Vec3 n = Vec3::UnitZ();
  ContactState s;
  asbal_update(geometry(n, -1e-3, 1, 1, Vec3(0.2, 0, -0.1)), c, 1e-3, s);
  const double fb = s.fn_bind;
  ASSERT_GT(s.fn_agg, 0);
  const ContactResult r = asbal_update(geometry(n, 1e-3, 1, 1), c, 1e-3, s);
  EXPECT_EQ(r.type, ContactType::TypeII);
  EXPECT_EQ(s.fn_agg, 0);
  EXPECT_EQ(s.fs_agg.norm(), 0);
  EXPECT_EQ(r.fn, fb);  // 1995 binder at zero velocity: unchanged
}

// Moments. A pure tangential force gives both spheres torques of the same sign, opposing the relative
// rolling; about any point, torques + r × F sum to −L (fs × n): zero when the spheres touch.
TEST(ContactLaw, MomentsSignsAndAngularMomentumBalance) {
  const double ks = 1e5, dt = 1e-3, ra = 2, rb = 3;
  PairConstants c = linear(0, ks);
  c.mu_p = 0;
  c.lmin = 0.1;
  c.coh_a = 1e12;  // no sliding: a large binder cohesion
  const Vec3 n = Vec3::UnitX();
  // a spins about +z, b held still: a's contact point moves +y, so v_rel = −ω Ra ŷ.
  const Vec3 wa(0, 0, 0.7);
  const Vec3 v_rel = -(wa.cross(ra * n));
  for (double gap : {0.0, -1e-3}) {
    ContactState s;
    const ContactResult r = asbal_update(geometry(n, gap, ra, rb, v_rel), c, dt, s);
    ASSERT_GT(r.fs.norm(), 0);
    EXPECT_LT(r.torque_a.dot(wa), 0);              // resists a's spin
    EXPECT_GT(r.torque_a.dot(r.torque_b), 0);      // same sign on both
    EXPECT_NEAR((r.torque_a - ra * r.fs.cross(n)).norm(), 0, 1e-15 * r.torque_a.norm());
    EXPECT_NEAR((r.torque_b / rb - r.torque_a / ra).norm(), 0, 1e-15 * r.torque_a.norm());
    // Angular momentum about an arbitrary point p.
    const Vec3 p(0.3, -7, 2), xa(1, 2, 3), xb = xa + (ra + rb + gap) * n;
    const Vec3 total = r.torque_a + r.torque_b + (xa - p).cross(-r.force_on_b) + (xb - p).cross(r.force_on_b);
    const Vec3 expected = -gap * r.fs.cross(n);
    const double scale = r.force_on_b.norm() * (xb - p).norm();
    EXPECT_NEAR((total - expected).norm(), 0, 1e-12 * scale) << "gap " << gap;  // tolerance: round-off
    // The law does no work through the spins: the power of the contact forces on the two spheres
    // equals force_on_b · v_rel (arms in torques and in v_rel agree).
    const Vec3 va = Vec3::Zero(), vb = Vec3::Zero(), wb = Vec3::Zero();
    const double power = (-r.force_on_b).dot(va) + r.force_on_b.dot(vb) + r.torque_a.dot(wa) + r.torque_b.dot(wb);
    EXPECT_NEAR(power, r.force_on_b.dot(v_rel), 1e-12 * r.force_on_b.norm() * v_rel.norm());
  }
}

// prepare() precomputes the binder steps; results equal the on-the-fly computation, and a stale cache
// (other dt, other constants) is ignored.
TEST(ContactLaw, PreparedCacheMatchesOnTheFly) {
  for (auto integ : {BinderIntegration::Exact, BinderIntegration::Asbal1995}) {
    PairConstants c = linear(1e6, 1e6);
    c.binder_n = {2e6, 3e5, 1e5, 4e4};
    c.binder_s = {1e6, 2e5, 3e5, 1e5};
    c.lmin = 0.1;
    c.coh_a = 1e9;
    c.integration = integ;
    PairConstants cp = c;
    prepare(cp, 1e-3);
    PairConstants stale = c;
    prepare(stale, 2e-3);
    PairConstants stale2 = c;
    prepare(stale2, 1e-3);
    stale2.binder_n.Km *= 1.5;
    PairConstants fresh2 = c;
    fresh2.binder_n.Km *= 1.5;
    ContactState s1, s2, s3, s4, s5;
    for (int i = 0; i < 50; ++i) {
      const Vec3 v(-0.03 + 0.01 * std::sin(0.3 * i), -0.02, 0.005 * i);  // compressive throughout
      const ContactGeometry g = geometry(Vec3(1, 0.1 * i, 0), 0.02, 1, 2, v);
      const ContactResult a = asbal_update(g, c, 1e-3, s1), b = asbal_update(g, cp, 1e-3, s2);
      const ContactResult d = asbal_update(g, stale, 1e-3, s3);
      const ContactResult e = asbal_update(g, stale2, 1e-3, s4), f = asbal_update(g, fresh2, 1e-3, s5);
      const double tol = 1e-13 * (std::abs(a.fn) + a.fs.norm());  // round-off (1995: rate factored out)
      EXPECT_NEAR(a.fn, b.fn, tol);
      EXPECT_NEAR((a.fs - b.fs).norm(), 0, tol);
      EXPECT_EQ(a.fn, d.fn);
      EXPECT_EQ(e.fn, f.fn);
    }
  }
}

TEST(ContactLaw, RegistryAndVirtualCall) {
  const auto law = make_contact_law("asbal");
  EXPECT_EQ(law->name(), "asbal");
  ASSERT_EQ(contact_law_names().size(), 1u);
  EXPECT_THROW(make_contact_law("hooke"), std::invalid_argument);
  const PairConstants c = linear(1e3, 1e3);
  ContactState s1, s2;
  const ContactGeometry g = geometry(Vec3::UnitX(), -1e-2, 1, 1, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(law->update(g, c, 1e-3, s1).fn, asbal_update(g, c, 1e-3, s2).fn);
  EXPECT_EQ(law->update(g, c, 1e-3, s1).fn, 10.0 - 1e3 * 0.1 * 1e-3);  // kn δ, then − kn Δun
}

}  // namespace
}  // namespace asbal::dem
