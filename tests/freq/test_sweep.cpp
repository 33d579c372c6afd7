// The reduced-basis sweep (freq/sweep.hpp) against the direct complex solve (freq::linear_response) on
// a random network, and the whole chain engine → linearisation → split → sweep on a lattice whose
// answer is known (E* = 2R K*(ω)/a² for binder bridges only); a network that lost its contacts refused.
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <omp.h>
#include <gtest/gtest.h>

#include "dem/engine.hpp"
#include "dem/law/prony_element.hpp"
#include "freq/split_network.hpp"
#include "freq/sweep.hpp"

using namespace asbal;
using freq::cplx;

namespace {
const rheology::Burgers kUnit{1.0, 0.1, 0.01, 1e-4};  // the binder model, Maxwell spring 1

// A perturbed simple cubic lattice of k³ spheres, each joined to its 6 neighbours and to 3 face
// diagonals; random aggregate springs on a third of the contacts (the rest binder only), a sixth
// sliding.
freq::SplitNetwork random_network(int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double a = 2.0;
  freq::SplitNetwork net;
  net.particles = k * k * k, net.volume = std::pow(k * a, 3), net.models = 1;
  std::vector<dem::Vec3> x(static_cast<std::size_t>(net.particles));
  for (auto& p : x) p = dem::Vec3(0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5));
  auto id = [k](int i, int j, int l) { return (((l + k) % k) * k + (j + k) % k) * k + (i + k) % k; };
  const int dirs[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  for (int l = 0; l < k; ++l)
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i)
        for (const auto& d : dirs) {
          freq::SplitContact c;
          c.a = id(i, j, l), c.b = id(i + d[0], j + d[1], l + d[2]);
          c.branch = a * dem::Vec3(d[0], d[1], d[2]) + x[static_cast<std::size_t>(c.b)] - x[static_cast<std::size_t>(c.a)];
          c.n = c.branch.normalized();
          c.Ra = c.Rb = 0.5 * c.branch.norm();
          if (u(rng) < 1.0 / 3) c.kn0 = 1e3 * (0.5 + u(rng)), c.kt0 = 0.5 * c.kn0;
          c.gn = 2e3 * (0.5 + u(rng)), c.mn = 0;
          if (u(rng) > 1.0 / 6) c.gt = 0.4 * c.gn, c.mt = 0;
          else c.kt0 = 0;  // sliding: no tangential stiffness
          net.contacts.push_back(c);
        }
  return net;
}

// T 342-like points: six frequencies at five shifts a(T) of the binder (10^4 … 10^-4).
std::vector<freq::SweepPoint> grid() {
  std::vector<freq::SweepPoint> pts;
  for (double log_a : {4.0, 2.0, 0.0, -2.0, -4.0})
    for (double f : {25.0, 10.0, 5.0, 1.0, 0.5, 0.1}) {
      const double w = 2 * std::numbers::pi * f;
      pts.push_back({w, {kUnit.complex_modulus(w * std::pow(10.0, log_a))}});
    }
  return pts;
}

double relative(const freq::Voigt& A, const freq::Voigt& B) { return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff(); }
}  // namespace

TEST(Sweep, MatchesTheDirectSolveOnARandomNetworkOverTheT342Grid) {
  const auto net = random_network(4, 7);
  const auto pts = grid();
  const auto r = freq::sweep(net, pts);
  ASSERT_EQ(r.C.size(), pts.size());
  double worst = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto d = freq::linear_response(freq::network_at(net, pts[i].z));
    worst = std::max(worst, relative(r.C[i], d.C));
    EXPECT_LT(r.residual[i], 1e-6) << i;
  }
  std::printf("sweep vs direct: largest relative difference of C %.2e; basis %d, %d factorisations, %d direct\n", worst,
              r.basis, r.factorisations, r.direct_solves);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(r.dofs, 6 * 64 - 3);
  EXPECT_EQ(r.direct_solves, 0);  // every point reached in the reduced space,
  EXPECT_LT(r.basis, r.dofs / 2);  // smaller than the full one
}

TEST(Sweep, TheInertiaTermLowersTheStiffnessAndEveryPointIsResolved) {
  auto net = random_network(3, 3);
  net.mass.assign(27, 1e-5), net.inertia.assign(27, 1e-6);
  freq::SweepOptions o;
  o.inertia = true;
  const auto all = grid();
  const std::vector<freq::SweepPoint> pts(all.begin() + 12, all.begin() + 18);  // a(T) = 1
  const auto with = freq::sweep(net, pts, o);
  const auto without = freq::sweep(net, pts);
  // −ω²M lowers the stiffness: a sphere of mass m on springs k gives C − δ with δ ∝ ω² m
  EXPECT_LT(std::abs(with.C[0](2, 2)), std::abs(without.C[0](2, 2)));
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_LT(with.residual[i], 1e-6) << i;
}

TEST(Sweep, ANetworkThatLostItsContactsSaysHowManyParticlesFloat) {
  auto net = random_network(3, 1);
  for (auto& c : net.contacts) c.kn0 = c.kt0 = c.gn = c.gt = 0;
  for (auto solver : {freq::SweepSolver::Direct, freq::SweepSolver::Iterative}) {
    freq::SweepOptions o;
    o.solver = solver;
    try {
      (void)freq::sweep(net, grid(), o);
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("all 27 particles float"));
    }
  }
}

// Two spheres joined only to each other float: held still and counted, the rest solved alike by both
// solvers; a network cut by a plane without contacts (the z-periodic bonds removed: a slab) has no
// stiffness across the cut and is refused by both, saying so.
TEST(Sweep, AFloatingClusterIsHeldAndACutNetworkRefusedByBothSolvers) {
  auto net = random_network(4, 7);
  for (auto& c : net.contacts)
    if ((c.a < 2 || c.b < 2) && !(c.a == 0 && c.b == 1)) c.kn0 = c.kt0 = c.gn = c.gt = 0;
  const auto all = grid();
  const std::vector<freq::SweepPoint> pts(all.begin() + 12, all.begin() + 18);  // a(T) = 1
  freq::SweepOptions o;
  o.solver = freq::SweepSolver::Direct;
  const auto d = freq::sweep(net, pts, o);
  o.solver = freq::SweepSolver::Iterative;
  const auto it = freq::sweep(net, pts, o);
  for (const auto* r : {&d, &it}) {
    EXPECT_EQ(r->held, 2);
    EXPECT_EQ(r->rattlers, 0);
    EXPECT_EQ(r->dofs, 6 * 62 - 3);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_LT(relative(it.C[i], d.C[i]), 1e-6) << i;

  auto slab = random_network(4, 7);
  for (auto& c : slab.contacts)
    if (c.a / 16 == 3 && c.b / 16 == 0) c.kn0 = c.kt0 = c.gn = c.gt = 0;
  for (auto solver : {freq::SweepSolver::Direct, freq::SweepSolver::Iterative}) {
    o.solver = solver;
    try {
      (void)freq::sweep(slab, pts, o);
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("spans the cell in 2 directions only"));
    }
  }
}

// The iterative sweep (parallel products, solves and sums) gives the same bits on one thread and on two.
TEST(Sweep, IterativeSweepIsBitwiseTheSameOnOneAndTwoThreads) {
  const auto net = random_network(3, 5);
  const auto all = grid();
  const std::vector<freq::SweepPoint> pts(all.begin() + 12, all.begin() + 13);
  freq::SweepOptions o;
  o.solver = freq::SweepSolver::Iterative;
  o.parallel_unknowns = 0;  // the parallel paths at any size
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = freq::sweep(net, pts, o);
  omp_set_num_threads(2);
  const auto two = freq::sweep(net, pts, o);
  omp_set_num_threads(before);
  EXPECT_EQ(one.iterations, two.iterations);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_TRUE(one.C[i] == two.C[i]) << i;
}

namespace {
constexpr double R = 1.0, gap = 0.05, a = 2 * R + gap;
const rheology::Burgers kBinder{1e6, 2e4, 5e5, 1e5};

// Binder bridges only (Type II), tension kept; a small compression so that every bridge carries.
// With `prony`, the bridges' binder is that series (normal; shear half of it) instead of kBinder.
dem::Engine bridges(int k, const dem::PronyBinder* prony = nullptr) {
  dem::Engine e(k * a, k * a, k * a, 1, k * k * k, 1);
  e.set_radius(1, R);
  e.set_density(1, 1.0);
  for (int z = 0; z < k; ++z)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x) e.create({(x + 0.5) * a, (y + 0.5) * a, (z + 0.5) * a}, 1, 1);
  e.set_normal(1, 1, 1e7, kBinder);
  e.set_shear(1, 1, 5e6, kBinder);
  e.set_friction(1, 1, 0.5, 10.0);
  e.set_cohesion(1, 1, 0, 1e12, 0.1);
  e.set_binder_tension(true);
  if (prony) e.set_binder_prony(1, 1, *prony, dem::scaled(*prony, 0.5));
  e.set_grid(-1e-6, -1e-6, -1e-6, 0, 0, 0);
  e.cycle(3);
  return e;
}
}  // namespace

TEST(Sweep, EngineLatticeThroughTheLinearisationGivesTheAnalyticModulus) {
  auto e = bridges(3);
  const auto lin = e.linearise(2 * std::numbers::pi);
  ASSERT_TRUE(lin.split);
  ASSERT_EQ(lin.binders.size(), 1u);
  ASSERT_EQ(lin.contacts.size(), 81u);
  EXPECT_DOUBLE_EQ(lin.contacts[0].gn, kBinder.E1);
  EXPECT_EQ(lin.contacts[0].kn_agg, 0.0);
  const auto net = freq::split_network(lin, false);
  std::vector<freq::SweepPoint> pts;
  for (double f : {0.5, 5.0, 25.0}) {
    const double w = 2 * std::numbers::pi * f;
    pts.push_back({w, {lin.binders[0].complex_modulus(w)}});
  }
  const auto r = freq::sweep(net, pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const cplx E = 2 * R * kBinder.complex_modulus(pts[i].omega) / (a * a);
    const auto u = freq::uniaxial(r.C[i]);
    EXPECT_LT(std::abs(u.E - E) / std::abs(E), 1e-6) << i;
    EXPECT_NEAR(u.phase_deg(), std::arg(E) * 180 / std::numbers::pi, 1e-6 * std::abs(std::arg(E) * 180 / std::numbers::pi)) << i;
  }
}

TEST(Sweep, IterativeShiftSolvesMatchTheDirectSolveOverTheT342Grid) {
  const auto net = random_network(4, 7);
  const auto pts = grid();
  freq::SweepOptions o;
  o.solver = freq::SweepSolver::Iterative;
  const auto r = freq::sweep(net, pts, o);
  ASSERT_TRUE(r.iterative);
  double worst = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto d = freq::linear_response(freq::network_at(net, pts[i].z));
    worst = std::max(worst, relative(r.C[i], d.C));
    EXPECT_LT(r.residual[i], 1e-6) << i;
  }
  std::printf("iterative sweep vs direct: largest relative difference of C %.2e; basis %d, %d shifts, %ld iterations\n",
              worst, r.basis, r.factorisations, r.iterations);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(r.direct_solves, 0);
  EXPECT_GT(r.iterations, 0);
}

// A Prony binder (four Maxwell branches and an equilibrium spring, contact units) in the split: the
// lattice of bridges gives E* = 2R k*(ω)/a², k* the series' k_inf + Σ k_j iωτ_j/(1 + iωτ_j).
TEST(Sweep, PronyBinderLatticeThroughTheLinearisationGivesTheAnalyticModulus) {
  dem::PronyBinder p;
  p.n = 4;
  p.k = {4e6, 3e6, 2e6, 1e6};
  p.tau = {1e-3, 1e-2, 1e-1, 1.0};
  p.k_inf = 1e4;
  auto e = bridges(3, &p);
  const auto lin = e.linearise(2 * std::numbers::pi);
  ASSERT_TRUE(lin.split);
  ASSERT_EQ(lin.binders.size(), 1u);  // the shear series is half the normal one: the same shape
  EXPECT_TRUE(lin.binders[0].prony);
  ASSERT_EQ(lin.contacts.size(), 81u);
  EXPECT_NEAR(lin.contacts[0].gn, p.instantaneous(), 1e-9 * p.instantaneous());
  const auto net = freq::split_network(lin, false);
  std::vector<freq::SweepPoint> pts;
  const double log_a = 1.3;  // a temperature: every τ_j times a(T)
  for (double f : {0.1, 1.0, 5.0, 25.0}) {
    const double w = 2 * std::numbers::pi * f;
    freq::SweepPoint q{w, {}};
    for (const auto& b : lin.binders) q.z.push_back(b.complex_modulus(w * std::pow(10.0, log_a)));
    pts.push_back(q);
  }
  const auto r = freq::sweep(net, pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const cplx E = 2 * R * dem::prony_stiffness(p, pts[i].omega * std::pow(10.0, log_a)) / (a * a);
    const auto u = freq::uniaxial(r.C[i]);
    EXPECT_LT(std::abs(u.E - E) / std::abs(E), 1e-6) << i;
    EXPECT_NEAR(u.phase_deg(), std::arg(E) * 180 / std::numbers::pi, 1e-6 * std::abs(std::arg(E) * 180 / std::numbers::pi)) << i;
  }
}
