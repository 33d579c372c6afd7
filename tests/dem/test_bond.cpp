// BOND: a binder bridge pulled apart carries tension up to its strength × A_pap, softens linearly to
// nothing over the softening separation, and is then broken for good; a pair that leaves contact
// range and meets again is a new contact with a new bridge.
#include <gtest/gtest.h>

#include <algorithm>

#include "dem/contact_law.hpp"
#include "dem/engine.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

PairConstants bonded(double strength, double softening) {
  PairConstants c;
  c.lmin = 0.4;
  c.binder_n = {2e6, 2e5, 2e4, 2e3};
  c.binder_s = {2e6, 2e5, 2e4, 2e3};
  c.binder_tension = true;
  c.bond_strength = strength;
  c.bond_softening = softening;
  return c;
}

// Pulls a Type II contact (radii 10) apart at speed v from gap L0 (staying within Lmin); returns the
// tension at each step.
struct Pull {
  std::vector<double> tension, gap;
};
Pull pull(const PairConstants& c, ContactState& s, double L0, double v, double dt, int steps) {
  Pull p;
  double L = L0;
  EXPECT_LT(L0 + v * dt * steps, c.lmin);
  for (int i = 0; i < steps; ++i) {
    L += v * dt;
    const ContactResult r = asbal_update(testing::geometry(Vec3::UnitZ(), L, 10, 10, Vec3(0, 0, v)), c, dt, s);
    p.tension.push_back(-r.fn);
    p.gap.push_back(L);
  }
  return p;
}

TEST(Bond, TensionPeaksAtTheStrengthThenSoftensToNothing) {
  // Ft = 10 × A_pap ≈ 64, well below the element's viscous force Cm·v = 200 at this speed
  const double strength = 10, ds = 0.05;
  const PairConstants c = bonded(strength, ds);
  const double ft = strength * binder_area(10, 10, c.lmin);
  ContactState s;
  const Pull p = pull(c, s, 0.05, 1e-3, 1e-2, 8000);
  const auto peak = std::max_element(p.tension.begin(), p.tension.end());
  EXPECT_NEAR(*peak / ft, 1.0, 0.01);  // the done-when tolerance; the cap makes it exact here
  const double gap0 = p.gap[peak - p.tension.begin()];
  for (std::size_t i = peak - p.tension.begin(); i < p.tension.size(); ++i) {
    const double d = (p.gap[i] - gap0) / ds;
    if (d < 1)
      EXPECT_LE(p.tension[i], ft * (1 - d) * (1 + 1e-12)) << "step " << i;  // under the softening line
    else
      EXPECT_EQ(p.tension[i], 0.0) << "step " << i;  // broken
  }
  EXPECT_EQ(s.bond.stage, law::kBondBroken);

  // Pushed back together within range, the broken bridge carries nothing; out of range and back
  // it is a new contact whose binder pushes again.
  ContactState back = s;
  const ContactResult r = asbal_update(testing::geometry(Vec3::UnitZ(), 0.1, 10, 10, Vec3(0, 0, -1e-2)), c, 1e-2, back);
  EXPECT_EQ(r.fn, 0.0);
  ContactState gone = s;
  asbal_update(testing::geometry(Vec3::UnitZ(), 0.5, 10, 10), c, 1e-2, gone);
  const ContactResult again = asbal_update(testing::geometry(Vec3::UnitZ(), 0.1, 10, 10, Vec3(0, 0, -1e-2)), c, 1e-2, gone);
  EXPECT_GT(again.fn, 0.0);
  EXPECT_EQ(gone.bond.stage, law::kBondIntact);
}

TEST(Bond, WithoutSofteningItBreaksAtTheStrength) {
  // Ft ≈ 64, reached in small steps
  const double strength = 10;
  const PairConstants c = bonded(strength, 0);
  const double ft = strength * binder_area(10, 10, c.lmin);
  ContactState s;
  const Pull p = pull(c, s, 0.05, 1e-3, 1e-4, 100000);
  const double peak = *std::max_element(p.tension.begin(), p.tension.end());
  // the last step below the strength: within the force one step adds (here far below 1 %)
  EXPECT_LE(peak, ft);
  EXPECT_GT(peak, 0.99 * ft);
  EXPECT_EQ(s.bond.stage, law::kBondBroken);
  EXPECT_EQ(p.tension.back(), 0.0);
}

TEST(Bond, NoStrengthKeepsTheTensionOfTheElement) {
  PairConstants with = bonded(0, 0), huge = bonded(1e30, 0);
  ContactState a, b;
  const Pull pa = pull(with, a, 0.05, 1e-3, 1e-2, 300);
  const Pull pb = pull(huge, b, 0.05, 1e-3, 1e-2, 300);
  EXPECT_EQ(pa.tension, pb.tension);  // an unreachable strength changes nothing, bit for bit
  EXPECT_GT(pa.tension.back(), 0.0);
}

TEST(Bond, TheEngineRefusesAStrengthWithoutTension) {
  Engine e(100, 100, 100, 0, 2, 1);
  EXPECT_THROW(e.set_bond(-1, 0), std::invalid_argument);
  EXPECT_THROW(e.set_bond(1, -1), std::invalid_argument);
  e.set_radius(1, 10);
  e.set_density(1, 1);
  e.set_normal(1, 1, 1e6, {2e6, 2e5, 2e4, 2e3});
  e.set_cohesion(1, 1, 0, 0, 0.4);
  e.create(Vec3(40, 50, 50), 1, 1);
  e.create(Vec3(60.1, 50, 50), 1, 1);
  e.set_bond(1e3, 0.05);
  try {
    e.cycle(1);
    FAIL() << "a strength without TENSION ran";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("TENSION ON"), std::string::npos) << x.what();
  }
}

}  // namespace
}  // namespace asbal::dem
