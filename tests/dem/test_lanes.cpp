// The vectorised pair loop (elastic_lanes.hpp, used when the pair types present share constants
// without Hertz or cohesion) against the general law: the same engine driven through
// asbal_update() as a user law takes the general path. Without damping the two must agree bitwise
// in every particle state and contact history, dry or with the exact or 1995 binder, with or without
// cohesion; with stiffness
// damping (whose moment the general path forms in two parts) to 1e-12 of the particle radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "dem/bench.hpp"
#include "dem/engine_testing.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

class GeneralPath : public ContactLaw {
 public:
  std::string name() const override { return "asbal-general"; }
  ContactResult update(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s) const override {
    return asbal_update(g, c, dt, s);
  }
};

const Packing& dense() {
  static const Packing p = testing::dense_packing(300);
  return p;
}

using Switch = std::function<void(Engine&)>;  // a switch of the law, applied to both engines

// A sheared, compressed packing: contacts form, slide, turn and open.
Engine sample(BenchMode mode, bool damped, bool general, bool cohesive, const Switch& with = {}) {
  Engine e = bench_engine(dense(), mode);
  if (!damped) e.set_damping(0, 0, false, false);
  if (cohesive) e.set_cohesion(1, 1, 2e3, 1e3, mode == BenchMode::Elastic ? 0 : 4e-4);  // Pa, Pa, m
  e.set_grid(-20, -20, -20, 50, 0, 0);
  if (with) with(e);
  if (general) e.set_contact_law(std::make_shared<GeneralPath>());
  return e;
}

void compare(BenchMode mode, bool damped, bool cohesive = false, const Switch& with = {}) {
  const long cycles = testing::kSanitized ? 40 : 400;
  Engine fast = sample(mode, damped, false, cohesive, with), slow = sample(mode, damped, true, cohesive, with);
  fast.cycle(cycles);
  slow.cycle(cycles);
  const Measurement m = fast.measure();
  ASSERT_GT(m.n_force, dense().size());  // dense: the law is exercised
  ASSERT_GT(m.n_sliding, 0);
  if (mode != BenchMode::Elastic) {
    ASSERT_GT(m.n_type2, 0);
  }
  const Particles &a = fast.particles(), &b = slow.particles();
  const double tol = damped ? 1e-12 * a.radius[0] : 0.0;
  for (int i = 0; i < a.size(); ++i) {
    ASSERT_LE((a.pos[i] - b.pos[i]).norm(), tol) << "particle " << i;
    ASSERT_LE((a.vel[i] - b.vel[i]).norm(), tol / 2e-6) << "particle " << i;  // Δt = 2e-6 s
    ASSERT_LE((a.spin[i] - b.spin[i]).norm(), tol / 2e-6 / a.radius[i]) << "particle " << i;
  }
  const Contacts ca = fast.capture().c, cb = slow.capture().c;
  ASSERT_EQ(ca.a, cb.a);
  ASSERT_EQ(ca.b, cb.b);
  for (int k = 0; k < ca.size(); ++k) {
    const double scale = damped ? 1e-9 * (1 + std::abs(ca.state[k].fn_agg)) : 0.0;
    ASSERT_LE(std::abs(ca.state[k].fn_agg - cb.state[k].fn_agg), scale) << "contact " << k;
    ASSERT_LE((ca.state[k].fs_agg - cb.state[k].fs_agg).norm(), scale) << "contact " << k;
    ASSERT_LE(std::abs(ca.state[k].fn_bind - cb.state[k].fn_bind), scale) << "contact " << k;
    ASSERT_LE((ca.state[k].fs_bind - cb.state[k].fs_bind).norm(), scale) << "contact " << k;
    ASSERT_LE((ca.state[k].uk_s - cb.state[k].uk_s).norm(), scale) << "contact " << k;
    ASSERT_EQ(ca.type[k], cb.type[k]);
    ASSERT_EQ(ca.sliding[k], cb.sliding[k]);
  }
  if (damped) {
    EXPECT_NEAR(m.s0, slow.measure().s0, 1e-9 * std::abs(m.s0));
  } else {
    EXPECT_EQ(m.s0, slow.measure().s0);
  }
}

TEST(Lanes, DryMatchTheGeneralLawBitwise) { compare(BenchMode::Elastic, false); }
TEST(Lanes, DryMatchTheGeneralLawWithStiffnessDamping) { compare(BenchMode::Elastic, true); }
TEST(Lanes, ExactBinderMatchTheGeneralLawBitwise) { compare(BenchMode::Binder, false); }
TEST(Lanes, Asbal1995BinderMatchTheGeneralLawBitwise) { compare(BenchMode::Asbal1995, false); }
TEST(Lanes, ExactBinderMatchTheGeneralLawWithStiffnessDamping) { compare(BenchMode::Binder, true); }
TEST(Lanes, CohesiveDryMatchTheGeneralLawBitwise) { compare(BenchMode::Elastic, false, true); }
TEST(Lanes, CohesiveBinderMatchTheGeneralLawBitwise) { compare(BenchMode::Binder, false, true); }

// Every other switch of the law, each against the general law as above.
TEST(Lanes, Asbal1995BinderMatchTheGeneralLawWithStiffnessDamping) { compare(BenchMode::Asbal1995, true); }
TEST(Lanes, BinderTensionMatchTheGeneralLawBitwise) {
  compare(BenchMode::Binder, false, false, [](Engine& e) { e.set_binder_tension(true); });
}
TEST(Lanes, Asbal1995BinderTensionMatchTheGeneralLawBitwise) {
  compare(BenchMode::Asbal1995, false, false, [](Engine& e) { e.set_binder_tension(true); });
}
// Binder film constants: the bench's contact constants given as moduli (× Lmin/A_pap), so that the
// constants the engine derives are about the same.
TEST(Lanes, FilmConstantsMatchTheGeneralLawBitwise) {
  compare(BenchMode::Binder, false, false, [](Engine& e) {
    const double r = dense().radius[0], lmin = 4e-4, f = lmin / binder_area(r, r, lmin);  // m, m, 1/m
    const BenchMaterial m;
    e.set_constants_mode(ConstantsMode::FromBinderFilm);
    e.set_normal(1, 1, m.kn, Burgers{m.Km * f, m.Cm * f, m.Kk * f, m.Ck * f});
    e.set_shear(1, 1, m.ks, Burgers{1.5 * m.Km * f, 1.5 * m.Cm * f, 1.5 * m.Kk * f, 1.5 * m.Ck * f});  // (E/3)
  });
}
TEST(Lanes, TwoDimensionalMatchTheGeneralLawBitwise) {
  compare(BenchMode::Binder, false, false, [](Engine& e) { e.set_2d(true); });
}
// Hertz–Mindlin is not a lane law: the engine's direct scalar path against the general law.
TEST(Lanes, HertzDirectPathMatchesTheGeneralLawBitwise) {
  compare(BenchMode::Binder, false, false, [](Engine& e) { e.set_hertz(1, 5e8, 0.25); });  // Pa
}

// A contact whose centre line turns over within one step (b passes through a): the stored shear has no
// unique rotation, and the vector loop hands the pair back to the general law.
TEST(Lanes, ReversedNormalIsRedoneByTheGeneralLaw) {
  std::vector<EngineState> ends;
  for (bool general : {false, true}) {
    Engine e = bench_engine(testing::overlapping_pair(), BenchMode::Binder);
    e.set_damping(0, 0, false, false);  // (bitwise: see above)
    if (general) e.set_contact_law(std::make_shared<GeneralPath>());
    e.set_velocity(1, Vec3(0, 0.2, 0.1), Vec3::Zero());  // m/s: a shear history forms
    e.cycle(3);
    EngineState st = e.capture();
    ASSERT_EQ(st.c.size(), 1);
    ASSERT_GT(st.c.state[0].fs_agg.norm(), 0);
    testing::reverse_pair(st);
    e.restore(st);
    e.cycle(2);
    ends.push_back(e.capture());
  }
  const EngineState &fast = ends[0], &slow = ends[1];
  ASSERT_EQ(fast.c.size(), 1);
  ASSERT_EQ(slow.c.size(), 1);
  EXPECT_LT(fast.c.state[0].last_normal.x(), 0);  // the contact went on with the reversed normal
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(fast.p.pos[i], slow.p.pos[i]) << "particle " << i;
    EXPECT_EQ(fast.p.vel[i], slow.p.vel[i]) << "particle " << i;
    EXPECT_EQ(fast.p.spin[i], slow.p.spin[i]) << "particle " << i;
  }
  EXPECT_EQ(fast.c.state[0].fn_agg, slow.c.state[0].fn_agg);
  EXPECT_EQ(fast.c.state[0].fs_agg, slow.c.state[0].fs_agg);
  EXPECT_EQ(fast.c.state[0].fs_bind, slow.c.state[0].fs_bind);
  EXPECT_EQ(fast.c.state[0].uk_s, slow.c.state[0].uk_s);
  EXPECT_TRUE(std::isfinite(fast.c.state[0].fs_agg.norm()));
}

// The motion step in the vector units (no fixed particle, 3-D) against its general loop: bitwise,
// with gravity, a sheared and compressed cell (affine field, wrap through the shear step) and damping.
TEST(Lanes, VectorMotionMatchesTheGeneralLoopBitwise) {
  std::vector<EngineState> ends;
  for (bool general : {false, true}) {
    Engine e = sample(BenchMode::Binder, true, false, false);
    e.set_damping(0.5, 200, true, true);  // mass- and stiffness-proportional
    e.set_gravity(Vec3(0.3, -9.81, 0.1));
    EngineTesting::set_general_motion(e, general);
    e.cycle(testing::kSanitized ? 40 : 400);
    ends.push_back(e.capture());
  }
  const Particles &a = ends[0].p, &b = ends[1].p;
  double moved = 0;
  for (int i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.pos[i], b.pos[i]) << "particle " << i;
    ASSERT_EQ(a.vel[i], b.vel[i]) << "particle " << i;
    ASSERT_EQ(a.spin[i], b.spin[i]) << "particle " << i;
    ASSERT_EQ(a.disp_since_save[i], b.disp_since_save[i]) << "particle " << i;
    ASSERT_EQ(a.rot_since_save[i], b.rot_since_save[i]) << "particle " << i;
    ASSERT_EQ(a.rotation[i], b.rotation[i]) << "particle " << i;
    moved = std::max(moved, a.disp_since_save[i].norm());
  }
  EXPECT_GT(moved, 1e-3 * a.radius[0]);  // the particles did move
  EXPECT_EQ(ends[0].cell, ends[1].cell);
}

}  // namespace
}  // namespace asbal::dem
