// Averaged quantities (docs/model.md §7): stress of a simple cubic lattice against the analytic tensor,
// a random assembly's stress against an independent contact sum, VMA, coordination number,
// displacements and rotations since PLOT SAVE.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <Eigen/Eigenvalues>

#include "dem/engine.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

TEST(MeasureStress, SimpleCubicLatticeUnderKnownOverlap) {
  // n³ spheres of radius R at spacing a = 2R − δ: every contact carries kn·δ, three per sphere.
  // σ_ii = −(1/V) Σ F (2R) = −kn δ 2R / a³, σ_ij = 0 (i ≠ j); coordination 6; VMA = 1 − (4/3)πR³/a³.
  const int n = 4;
  const double R = 1.0, delta = 0.01, a = 2 * R - delta, kn = 1000.0;
  Engine e(n * a, n * a, n * a, 0, n * n * n, 0);
  e.set_radius(1, R);
  e.set_density(1, 1);
  e.set_normal(1, 1, kn, {});
  e.set_contact_law(std::make_shared<testing::ElasticLaw>());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) e.create({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, 1, 1);
  e.cycle(1);
  const Measurement m = e.measure();
  const double s = -kn * delta * 2 * R / (a * a * a);
  for (double v : {m.s11, m.s22, m.s33, m.sp1, m.sp2, m.sp3, m.s0}) EXPECT_NEAR(v, s, 1e-12 * std::abs(s));
  for (double v : {m.s12, m.s23, m.s31, m.q}) EXPECT_NEAR(v, 0, 1e-12 * std::abs(s));
  EXPECT_EQ(m.n_contacts, 3 * n * n * n);
  EXPECT_EQ(m.n_type1, 3 * n * n * n);
  EXPECT_DOUBLE_EQ(m.coord, 6.0);
  EXPECT_NEAR(m.vma, 1 - (4.0 / 3.0) * M_PI * R * R * R / (a * a * a), 1e-14);
  EXPECT_NEAR(m.max_overlap_ratio, delta / R, 1e-12);
}

TEST(MeasureStress, RandomAssemblyEqualsIndependentContactSum) {
  // Two sizes, grown into overlap; the tensor measured after a cycle is compared with a sum over an
  // all-pairs search of the positions before it (27 images), with the volume before it. 1e-10 relative.
  Engine e(13, 13, 13, 0, 400, 3);
  e.set_radius(1, 1.0);
  e.set_radius(2, 0.6);
  e.generate(120, 1, 1);
  e.generate(150, 2, 1);
  e.set_radius(1, 1.08);
  e.set_radius(2, 0.65);
  e.set_density(1, 1);
  e.set_density(2, 1);
  const double kn = 500.0;
  e.set_normal(1, 1, kn, {});
  e.set_contact_law(std::make_shared<testing::ElasticLaw>());
  e.set_grid(-1e-3, 2e-3, 0, 0, 0, 0);
  e.cycle(20);
  const Particles& p = e.particles();
  const Vec3 L = e.cell();
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  int contacts = 0;
  for (int a = 0; a < p.size(); ++a)
    for (int b = a + 1; b < p.size(); ++b) {
      double bx = 0, by = 0, bz = 0, b2 = 1e300;  // plain doubles: quick in sanitizer builds too
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          for (int k = -1; k <= 1; ++k) {
            const double dx = p.pos[b][0] + i * L[0] - p.pos[a][0], dy = p.pos[b][1] + j * L[1] - p.pos[a][1],
                         dz = p.pos[b][2] + k * L[2] - p.pos[a][2];
            if (dx * dx + dy * dy + dz * dz < b2) {
              b2 = dx * dx + dy * dy + dz * dz;
              bx = dx, by = dy, bz = dz;
            }
          }
      const Vec3 best(bx, by, bz);
      const double ra = p.radius[a], rb = p.radius[b];
      const double overlap = ra + rb - best.norm();
      if (overlap < 0) continue;
      const Vec3 nrm = best.normalized();
      sum += (kn * overlap * nrm) * ((ra + rb) * nrm).transpose();
      ++contacts;
    }
  const Eigen::Matrix3d expected = -sum / (L.x() * L.y() * L.z());
  e.cycle(1);
  const Measurement m = e.measure();
  const double scale = expected.cwiseAbs().maxCoeff();
  ASSERT_GT(contacts, 50);
  EXPECT_EQ(m.n_type1, contacts);
  const Eigen::Matrix3d sym = 0.5 * (expected + expected.transpose());
  EXPECT_NEAR(m.s11, sym(0, 0), 1e-10 * scale);
  EXPECT_NEAR(m.s22, sym(1, 1), 1e-10 * scale);
  EXPECT_NEAR(m.s33, sym(2, 2), 1e-10 * scale);
  EXPECT_NEAR(m.s12, sym(0, 1), 1e-10 * scale);
  EXPECT_NEAR(m.s23, sym(1, 2), 1e-10 * scale);
  EXPECT_NEAR(m.s31, sym(2, 0), 1e-10 * scale);
  // principal stresses: invariants of the same tensor (trace, determinant)
  EXPECT_NEAR(m.sp1 + m.sp2 + m.sp3, sym.trace(), 1e-10 * scale);
  EXPECT_NEAR(m.sp1 * m.sp2 * m.sp3, sym.determinant(), 1e-9 * scale * scale * scale);
  EXPECT_LE(m.sp1, m.sp2);
  EXPECT_LE(m.sp2, m.sp3);
  EXPECT_NEAR(m.q, std::abs(m.s33 - 0.5 * (m.s11 + m.s22)), 1e-15 * scale);
  EXPECT_NEAR(m.coord, 2.0 * contacts / p.size(), 1e-12);
}

TEST(MeasureMotion, DisplacementAndRotationSincePlotSave) {
  // A free sphere with velocity v and spin w: after k cycles |Δx| = |v| k Δt, rotation |w| k Δt (in
  // degrees); a sphere under gravity g from rest moves g Δt² k(k+1)/2 (central differences). 1e-12.
  Engine e(100, 100, 100, 0, 2, 0);
  e.set_radius(1, 1);
  e.set_density(1, 1);
  e.set_normal(1, 1, 1, {});
  e.create({10, 10, 10}, 1, 1);
  e.create({50, 50, 50}, 1, 1);
  e.cycle(3);
  e.plot_save();
  e.set_velocity(0, {0.3, 0, 0.4}, {0, 0, 0.2});
  const double dt = e.time_step();
  const int k = 7;
  e.cycle(k);
  Measurement m = e.measure();
  EXPECT_NEAR(m.max_rel_disp, 0.5 * k * dt, 1e-12);
  EXPECT_NEAR(m.max_rotation_deg, 0.2 * k * dt * 180 / M_PI, 1e-10);
  EXPECT_NEAR(m.kinetic_energy, 0.5 * e.particles().mass[0] * 0.25 + 0.5 * e.particles().inertia[0] * 0.04, 1e-12);
  e.reset_rotations();
  EXPECT_EQ(e.particles().rotation[0], Vec3::Zero());
  EXPECT_NEAR(e.measure().max_rotation_deg, m.max_rotation_deg, 0);  // RESET keeps the PLOT SAVE reference
  e.plot_save();
  EXPECT_EQ(e.measure().max_rel_disp, 0);

  Engine f(100, 100, 100, 0, 1, 0);
  f.set_radius(1, 1);
  f.set_density(1, 1);
  f.set_normal(1, 1, 1, {});
  f.create({50, 50, 50}, 1, 1);
  const double g = 0.01;
  f.set_gravity({0, -g, 0});
  f.cycle(k);
  const double h = f.time_step();
  EXPECT_NEAR(f.particles().pos[0].y(), 50 - g * h * h * k * (k + 1) / 2, 1e-12);
}

TEST(MeasureStrain, RatesIntegrateAndDeviatoricStrainIsTwoThirds) {
  // e_ii = Σ ė_ii Δt; ed = (2/3)(e33 − e11); the cell edges compound as L(1 + ė Δt)^N. 1e-12 relative.
  Engine e(10, 10, 10, 0, 0, 0);
  e.set_radius(1, 1);
  e.set_density(1, 1);
  e.set_normal(1, 1, 1, {});
  e.set_grid(1e-3, 1e-3, -2e-3, 0, 0, 0);
  const int n = 250;
  e.cycle(n);
  const double dt = e.time_step();
  const Measurement m = e.measure();
  EXPECT_NEAR(m.e33, -2e-3 * n * dt, 1e-15);
  EXPECT_NEAR(m.ed, (2.0 / 3.0) * (-3e-3 * n * dt), 1e-15);
  EXPECT_NEAR(m.ev, 0, 1e-15);
  EXPECT_NEAR(m.lz, 10 * std::pow(1 - 2e-3 * dt, n), 1e-12);
  EXPECT_NEAR(m.time, n * dt, 1e-12);
}

}  // namespace
}  // namespace asbal::dem
