// Static creep on the lattice of binder bridges (lattice.hpp): D(t) = (a²/2R) J(t), J the Burgers
// element's creep compliance, from the stress control holding σ33 at σ0 from the first step (found:
// within 0.94 % at 63 ms, 0.05 % at 2 s; the stress within 0.01 Pa of 20 Pa).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "lab/creep.hpp"
#include "lattice.hpp"

using namespace asbal;

TEST(Creep, LatticeOfBinderBridgesGivesTheBurgersCreepCompliance) {
  const asbal::testing::Lattice L;
  auto e = L.build(3, 1e-3);
  lab::CreepOptions o;
  o.stress_Pa = 20;  // strain 0.43 % at 2 s: the gaps (2.4 %) stay open
  o.duration_s = 2;
  o.samples_per_decade = 5;
  o.control.beta = 1;
  const auto r = lab::creep(e, o);
  EXPECT_NEAR(r.dt, 1e-3, 1e-12);
  EXPECT_EQ(r.steps, 2000);
  int checked = 0;
  for (const auto& s : r.samples) {
    const double D = L.lattice_factor() * L.bridge_compliance(s.t_s);
    if (s.t_s < 0.05) continue;  // the first steps: the load is reached in a few (two steps' delay)
    ++checked;
    std::printf("t %.4f s: D %.6e, analytic %.6e (ratio %.5f); stress %.2f Pa, lateral strain %.2e\n", s.t_s,
                s.compliance_per_Pa, D, s.compliance_per_Pa / D, s.axial_stress_Pa, s.lateral_strain);
    // The load comes on over the first step: a lag of about one step, Δt dD/dt (0.9 % of D at 63 ms,
    // below 0.1 % from 1 s).
    EXPECT_NEAR(s.compliance_per_Pa / D, 1.0, s.t_s < 1 ? 1e-2 : 1e-3) << "t " << s.t_s;
    EXPECT_NEAR(s.axial_stress_Pa, o.stress_Pa, 1e-3 * o.stress_Pa);
    EXPECT_LT(std::abs(s.lateral_strain), 1e-3 * s.axial_strain);  // no Poisson coupling in the lattice
  }
  EXPECT_GE(checked, 7);
  EXPECT_NEAR(r.samples.back().t_s, 2.0, 1e-9);
}

TEST(Creep, RefusesInputOutOfRangeNamingTheOption) {
  const asbal::testing::Lattice L;
  auto e = L.build(3, 1e-3);
  auto refuses = [&](lab::CreepOptions o, const std::string& option) {
    asbal::testing::expect_refused([&] { (void)lab::creep(e, o); }, option);
  };
  lab::CreepOptions o;
  o.stress_Pa = 0;
  refuses(o, "--stress");
  o = {}, o.duration_s = -1;
  refuses(o, "--duration");
  o = {}, o.duration_s = 1e6;
  refuses(o, "--duration");
  o = {}, o.confinement_Pa = -5;
  refuses(o, "--confinement");
  o = {}, o.control.kappa = 1.5;
  refuses(o, "--kappa");
  o = {}, o.density_factor = 0;
  refuses(o, "--density-factor");
}
