// A binder removed from a pair (a later NORMAL/SHEAR with zero binder constants) leaves nothing
// behind in the contacts that had it: their stored binder forces go, and a Type II contact stops
// carrying force.
#include <gtest/gtest.h>

#include "dem/contact_law.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

TEST(ContactBinderRemoved, StoredBinderForcesAreDroppedWhenTheBinderIsRemoved) {
  PairConstants c;
  c.lmin = 0.4;
  c.mu_a = 0.5;  // binder friction: the Mohr–Coulomb limit lets the shear force build
  c.binder_n = {2e6, 2e5, 2e4, 2e2};
  c.binder_s = {2e6, 2e5, 2e4, 2e2};
  ContactState s;
  const double dt = 1e-2;
  // Type II, approaching along n and sliding along x: both binder directions load up.
  const ContactGeometry g = testing::geometry(Vec3::UnitZ(), 0.2, 10, 10, Vec3(1e-3, 0, -1e-3));
  ContactResult r;
  for (int i = 0; i < 10; ++i) r = asbal_update(g, c, dt, s);
  ASSERT_EQ(r.type, ContactType::TypeII);
  ASSERT_GT(r.fn, 0);
  ASSERT_GT(r.fs.norm(), 0);

  c.binder_n = {};
  c.binder_s = {};
  const ContactGeometry still = testing::geometry(Vec3::UnitZ(), 0.2, 10, 10);
  r = asbal_update(still, c, dt, s);
  EXPECT_EQ(r.type, ContactType::TypeII);
  EXPECT_EQ(r.fn, 0.0);
  EXPECT_EQ(r.fs.norm(), 0.0);
  EXPECT_FALSE(r.carries_force());
}

}  // namespace
}  // namespace asbal::dem
