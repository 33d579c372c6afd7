// PROBE on a bonded simple cubic lattice: the modulus is analytic and the state comes back intact.
#include <gtest/gtest.h>

#include <memory>

#include "dem/engine.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

TEST(EngineProbe, SimpleCubicLatticeModulusAndStateRestored) {
  // Touching spheres (a = 2R) bonded by normal springs kn: straining ε11 stretches each x-contact by
  // a·ε, so Δσ11 = kn·(a ε)·2R / a³ = (2R kn / a²) ε; E1M2 gives the same number, E22 too by symmetry.
  // 1e-3 relative (the increment, 1e-4, changes the volume and spacing at that order).
  const int n = 3;
  const double R = 1.0, a = 2 * R, kn = 1000.0;
  Engine e(n * a, n * a, n * a, 0, n * n * n, 0);
  e.set_radius(1, R);
  e.set_density(1, 1);
  e.set_normal(1, 1, kn, {});
  e.set_cohesion(1, 1, 0, 0, 0.1);
  e.set_contact_law(std::make_shared<testing::BondedLaw>());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) e.create({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, 1, 1);
  e.cycle(2);
  const auto before = e.serialize();
  const double expected = 2 * R * kn / (a * a);
  const long cycles = testing::kSanitized ? 50 : 500;  // the lattice stays affine: no settling needed
  EXPECT_NEAR(e.probe(ProbeComponent::E11, 1e-4, cycles), expected, 1e-3 * expected);
  EXPECT_NEAR(e.probe(ProbeComponent::E22, 1e-4, cycles), expected, 1e-3 * expected);
  EXPECT_NEAR(e.probe(ProbeComponent::E1M2, 1e-4, cycles), expected, 1e-3 * expected);
  EXPECT_TRUE(e.serialize() == before);  // restored bitwise
  EXPECT_THROW(e.probe(ProbeComponent::E23), std::invalid_argument);
}

}  // namespace
}  // namespace asbal::dem
