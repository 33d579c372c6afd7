// The Prony (generalised Maxwell) binder element (docs/model.md §4.2) through the engine: a Type II
// contact of two fixed spheres held at a step strain relaxes as δ Σ k_j exp(−t/(a τ_j)) at two
// time scales a (two temperatures); driven sinusoidally it gives the element's E*(ω); its complex
// stiffness against the closed form; its branches kept across Verlet list rebuilds, restores and
// SAVE/RESTART and for any thread count, bitwise; its shear frame of unit length and tangent; the
// time step sees its instantaneous stiffness; bad series refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/bench.hpp"
#include "dem/contact_law.hpp"
#include "dem/engine.hpp"
#include "dem/engine_testing.hpp"
#include "dem/law/prony_branches.hpp"
#include "test_contact_util.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

using cd = std::complex<double>;

// N terms, strengths falling from 1 to 0.1 over the series, times 1 … 1e4 (spaced evenly in log),
// all times a.
PronyBinder series(int n, double a, double k_inf = 0) {
  PronyBinder p;
  p.n = n;
  for (int j = 0; j < n; ++j) {
    const double x = n > 1 ? j / (n - 1.0) : 0.0;
    p.k[j] = std::pow(0.1, x);
    p.tau[j] = a * std::pow(1e4, x);
  }
  p.k_inf = k_inf;
  return p;
}

double total(const PronyBinder& p) { return p.instantaneous(); }

// Two unit spheres (density 1) at surface gap 0.2 < Lmin = 0.5 (a Type II contact), kn = Σ k of the
// normal series, both fixed: only the velocity we set moves sphere 2.
Engine pair_engine(const PronyBinder& normal, const PronyBinder& shear) {
  Engine e(20, 20, 20, 0, 2, 0);
  e.set_radius(1, 1);
  e.set_density(1, 1);
  e.set_normal(1, 1, total(normal), {});
  e.set_cohesion(1, 1, 0, 0, 0.5);
  e.set_binder_prony(1, 1, normal, shear);
  e.create({5, 5, 5}, 1, 1);
  e.create({7.2, 5, 5}, 1, 1);
  e.fix_all({true, true, true, true, true, true});
  return e;
}

// Step strain: one cycle of length t0 at approach speed δ/t0, then held. The reference is the ideal
// step at the middle of the ramp, δ Σ k_j exp(−(t − t0/2)/τ_j): the ramp's response differs from it
// by the factor 2 sinh(x/2)/x − 1 ≈ x²/24 (x = t0/τ_j ≤ 1e-4 here: 4e-10).
void expect_relaxation(double a) {
  const PronyBinder p = series(12, a);
  Engine e = pair_engine(p, {});
  const double delta = 1e-3;
  e.set_fraction(1e-4 * 1 / (2 * std::sqrt(4.0 / 3 * std::numbers::pi / total(p))));  // t0 = 1e-4
  const double t0 = e.time_step();
  ASSERT_NEAR(t0, 1e-4, 1e-12);
  e.set_velocity(1, {-delta / t0, 0, 0}, Vec3::Zero());
  e.cycle(1);
  ASSERT_EQ(e.contact_count(), 1);
  ASSERT_EQ(e.contact(0).type, ContactType::TypeII);
  e.set_velocity(1, Vec3::Zero(), Vec3::Zero());
  e.set_fraction(1.0);  // Δt ≈ 1.9 for the hold
  double worst = 0;
  for (int stage = 0; stage < 8; ++stage) {
    e.cycle(stage == 0 ? 1 : 3000);
    const double t = e.time();
    double ref = 0;
    for (int j = 0; j < p.n; ++j) ref += delta * p.k[j] * std::exp(-(t - t0 / 2) / p.tau[j]);
    worst = std::max(worst, std::abs(e.contact(0).fn - ref) / ref);
  }
  EXPECT_GT(e.time(), 3 * p.tau[p.n - 1] / a);  // well into the relaxation of the slowest term (a = 1)
  EXPECT_LE(worst, 1e-6) << "a = " << a;
  std::printf("a = %g: worst relative error of the relaxation %.3g\n", a, worst);
}

TEST(ContactProny, StepStrainRelaxesAsTheSeries) { expect_relaxation(1.0); }
TEST(ContactProny, StepStrainRelaxesAsTheShiftedSeries) { expect_relaxation(30.0); }

// Sinusoidal approach u = A sin ωt of the two spheres, 400 steps a period, binder tension kept (the
// force swings through zero); over the 8th period fn = A (E′ sin ωt + E″ cos ωt). Times 0.01/ω …
// 3/ω: the start's transients have decayed by e^−14 by then. The piecewise-linear drive errs by
// about (ωΔt)²/12 = 2e-5.
TEST(ContactProny, SinusoidalDriveGivesTheComplexModulus) {
  constexpr int kSteps = 400, kPeriods = 8;
  const double omega = 2 * std::numbers::pi;  // 1 Hz
  PronyBinder p;
  p.n = 12;
  for (int j = 0; j < p.n; ++j) {
    p.k[j] = 1.0 + 0.5 * std::sin(j);
    p.tau[j] = 0.01 / omega * std::pow(300.0, j / 11.0);
  }
  Engine e = pair_engine(p, {});
  e.set_binder_tension(true);
  const double dt = 1.0 / kSteps, amp = 0.01;
  e.set_fraction(dt / (2 * std::sqrt(4.0 / 3 * std::numbers::pi / total(p))));
  ASSERT_NEAR(e.time_step(), dt, 1e-15);
  double ps = 0, pc = 0;
  for (int i = 0; i < kSteps * kPeriods; ++i) {
    const double t0 = i * dt, t1 = (i + 1) * dt;
    const double v = amp * (std::sin(omega * t1) - std::sin(omega * t0)) / dt;  // the step's mean approach speed
    e.set_velocity(1, {-v, 0, 0}, Vec3::Zero());
    e.cycle(1);
    if (i >= kSteps * (kPeriods - 1)) {
      const double fn = e.contact(0).fn;
      ps += fn * std::sin(omega * t1);
      pc += fn * std::cos(omega * t1);
    }
  }
  const cd measured = cd(ps, pc) * (2.0 / kSteps) / amp;
  cd ref = 0;
  for (int j = 0; j < p.n; ++j) {
    const double wt = omega * p.tau[j];
    ref += p.k[j] * cd(wt * wt, wt) / (1 + wt * wt);
  }
  std::printf("|E*| measured/element %.6f, phase %.4f against %.4f degrees\n", std::abs(measured) / std::abs(ref),
              std::arg(measured) * 180 / std::numbers::pi, std::arg(ref) * 180 / std::numbers::pi);
  EXPECT_NEAR(std::abs(measured) / std::abs(ref), 1.0, 0.005);
  EXPECT_NEAR(std::arg(measured) * 180 / std::numbers::pi, std::arg(ref) * 180 / std::numbers::pi, 0.2);
  EXPECT_GT(std::arg(ref) * 180 / std::numbers::pi, 10);  // (a frequency where the binder is viscoelastic)
}

// asbal_complex_stiffness of a loaded Type II contact: k_inf + Σ k_j iωτ_j/(1 + iωτ_j), written as
// E′ = k_inf + Σ k ω²τ²/(1 + ω²τ²), E″ = Σ k ωτ/(1 + ω²τ²), from 1e-6 to 1e6 rad/s.
TEST(ContactProny, ComplexStiffnessIsTheClosedForm) {
  PairConstants c;
  c.prony_n = series(12, 1.0, 0.05);
  c.prony_s = series(7, 0.3, 0.01);
  c.lmin = 0.5;
  c.mu_a = 0.5;
  c.coh_a = 1e6;  // no sliding
  const double dt = 1e-3;
  prepare(c, dt);
  std::vector<double> h(static_cast<std::size_t>(prony_columns(c)), 0.0);
  ASSERT_EQ(h.size(), 13u + 4 + 2 * 8);  // the shear frame, the factor, two components a branch
  ContactState s;
  const ContactGeometry g = testing::geometry(Vec3(1, 2, 2), 0.2, 1, 1.5, Vec3(-0.03, -0.04, 0.01));
  for (int i = 0; i < 5; ++i) asbal_update(g, c, dt, s, h.data());
  ASSERT_GT(s.fn_bind, 0);
  const auto closed = [](const PronyBinder& p, double w) {
    double re = p.k_inf, im = 0;
    for (int j = 0; j < p.n; ++j) {
      const double wt = w * p.tau[j];
      re += p.k[j] * wt * wt / (1 + wt * wt);
      im += p.k[j] * wt / (1 + wt * wt);
    }
    return cd(re, im);
  };
  double worst = 0;
  for (int k = -24; k <= 24; ++k) {
    const double w = std::pow(10.0, k / 4.0);
    const ContactStiffness st = asbal_complex_stiffness(g, c, dt, s, false, w);
    worst = std::max({worst, std::abs(st.normal - closed(c.prony_n, w)) / std::abs(closed(c.prony_n, w)),
                      std::abs(st.tangential - closed(c.prony_s, w)) / std::abs(closed(c.prony_s, w))});
  }
  EXPECT_LE(worst, 1e-12);
  std::printf("complex stiffness: worst relative difference from the closed form %.3g\n", worst);
}

// The branch forces sum to the binder force the outputs see, and the step is the exact exponential:
// a contact approached at constant speed for n steps has f_j = k_j τ_j v (1 − a_j^n) (a_j = e^(−Δt/τ_j)).
TEST(ContactProny, BranchesAreTheExactStepsAndSumToTheBinderForce) {
  PairConstants c;
  c.prony_n = series(12, 1e-3, 0.2);
  c.lmin = 0.5;
  const double dt = 1e-4, v = 0.02;
  prepare(c, dt);
  std::vector<double> h(static_cast<std::size_t>(prony_columns(c)), 0.0);
  ContactState s;
  const ContactGeometry g = testing::geometry(Vec3::UnitX(), 0.2, 1, 1, Vec3(-v, 0, 0));
  constexpr int kN = 50;
  for (int i = 0; i < kN; ++i) asbal_update(g, c, dt, s, h.data());
  double sum = 0;
  for (int j = 0; j < c.prony_n.n; ++j) {
    const double tau = c.prony_n.tau[j];
    const double ref = c.prony_n.k[j] * tau * v * (1 - std::exp(-kN * dt / tau));
    EXPECT_NEAR(h[j], ref, 1e-12 * c.prony_n.k[j] * tau * v) << "term " << j + 1;
    sum += h[j];
  }
  EXPECT_NEAR(h[12], c.prony_n.k_inf * v * kN * dt, 1e-15);  // the equilibrium spring
  sum += h[12];
  EXPECT_NEAR(s.fn_bind, sum, 1e-15 * sum);
  // a pull that makes the total tensile: ASBAL's rule clears every branch
  const ContactGeometry pull = testing::geometry(Vec3::UnitX(), 0.2, 1, 1, Vec3(1e3, 0, 0));
  asbal_update(pull, c, dt, s, h.data());
  EXPECT_EQ(s.fn_bind, 0);
  EXPECT_EQ(std::accumulate(h.begin(), h.end(), 0.0, [](double x, double y) { return x + std::abs(y); }), 0.0);
}

// A dense packing compressed and sheared with a 12-term Prony binder (normal and shear): pairs come
// into range and the list is rebuilt.
Engine sheared() {
  static const Packing p = testing::dense_packing(200);
  Engine e = bench_engine(p, BenchMode::Prony);
  e.set_fraction(0.1);
  e.set_grid(-20, -20, -20, 30, 0, 0);  // 1/s
  return e;
}

constexpr long kCycles = 300;

// The same run straight and with capture/restore every 50 cycles (the restored contact list rebuilt
// into the store, and the Verlet rebuilds at other cycles): a history lost in either path would part
// the two.
TEST(ContactProny, BranchesSurviveListRebuildsAndRestoresBitwise) {
  Engine a = sheared();
  a.cycle(kCycles);
  ASSERT_GT(a.neighbour_stats().rebuilds, 2);
  Engine b = sheared();
  for (int k = 0; k < 6; ++k) {
    b.cycle(kCycles / 6);
    b.restore(b.capture());
  }
  EXPECT_TRUE(a.serialize() == b.serialize());
  const Contacts c = a.capture().c;
  ASSERT_EQ(static_cast<int>(c.history_names.size()), 40);  // 12 + 4 + 2·12 (no equilibrium spring)
  ASSERT_EQ(c.history.size(), 40 * c.state.size());
  int loaded = 0;
  for (int i = 0; i < c.size(); ++i) {
    double fn = 0, size = 0;
    for (int j = 0; j < 12; ++j) {
      fn += c.history[40 * i + j];
      size += std::abs(c.history[40 * i + j]);
    }
    EXPECT_NEAR(c.state[i].fn_bind, fn, 1e-14 * size);
    loaded += fn != 0;
  }
  EXPECT_GT(loaded, 100);
  EXPECT_EQ(c.history_names.front(), "prony_1");
}

TEST(ContactProny, BranchesContinueBitwiseThroughSaveAndRestart) {
  Engine a = sheared();
  a.cycle(kCycles / 2);
  const std::vector<std::uint8_t> saved = a.serialize();
  a.cycle(kCycles / 2);
  Engine b(1, 1, 1, 0, 0, 0);
  b.deserialize(saved);
  EXPECT_EQ(b.surface_pair(1, 1).pn, bench_prony());
  b.cycle(kCycles / 2);
  EXPECT_TRUE(a.serialize() == b.serialize());
  std::vector<std::uint8_t> old = saved;  // a state of the format before the Prony binder
  std::memcpy(old.data(), "ASBDEM03", 8);
  try {
    b.deserialize(old);
    ADD_FAILURE() << "format 03 read";
  } catch (const std::runtime_error& x) {
    EXPECT_NE(std::string(x.what()).find("format 03"), std::string::npos) << x.what();
  }
}

// ShearFrame::of: a settled e1 as it is, bitwise, with e2 = n × e1; one that has drifted beyond the
// tolerance, or none, settled by on(), bitwise.
TEST(ContactProny, ShearFrameIsSettledOnlyWhereItHasDrifted) {
  using law::ShearFrame;
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const ShearFrame u = ShearFrame::on(0.7, 0.2, -0.1, n.x(), n.y(), n.z());
  const Vec3 e1(u.ax, u.ay, u.az), e2(u.bx, u.by, u.bz);
  ASSERT_TRUE(ShearFrame::settled(u.ax, u.ay, u.az));
  const auto same = [](const ShearFrame& a, const ShearFrame& b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  const ShearFrame kept = ShearFrame::of(u.ax, u.ay, u.az, n.x(), n.y(), n.z());
  EXPECT_TRUE(same(kept, ShearFrame::along(u.ax, u.ay, u.az, n.x(), n.y(), n.z())));
  EXPECT_EQ(kept.ax, u.ax);
  EXPECT_NEAR((Vec3(kept.bx, kept.by, kept.bz) - n.cross(e1)).norm(), 0.0, 1e-16);
  EXPECT_NEAR((Vec3(kept.bx, kept.by, kept.bz) - e2).norm(), 0.0, 1e-15);  // on()'s e2, to round-off
  for (const double grown : {1 + 6e-11, 1 - 6e-11, 1 + 1e-6, 0.0}) {  // |e1|² off by 1.2e-10, 2e-6; none
    const Vec3 g = grown * e1;
    const ShearFrame f = ShearFrame::of(g.x(), g.y(), g.z(), n.x(), n.y(), n.z());
    EXPECT_EQ(ShearFrame::settled(g.x(), g.y(), g.z()), false) << grown;
    EXPECT_TRUE(same(f, ShearFrame::on(g.x(), g.y(), g.z(), n.x(), n.y(), n.z()))) << grown;
    EXPECT_NEAR(Vec3(f.ax, f.ay, f.az).norm(), 1.0, 1e-15) << grown;
    EXPECT_NEAR(Vec3(f.ax, f.ay, f.az).dot(n), 0.0, 1e-15) << grown;
  }
  EXPECT_TRUE(ShearFrame::settled(0, 0, 1 + 4e-11));  // |e1|² 1 + 8e-11: within
}

// Through a sheared run of both loops, every contact's stored e1 stays of unit length within the
// tolerance and tangent to the contact's normal, though the lanes settle it only where it drifted.
TEST(ContactProny, ShearFramesStayUnitAndTangentThroughARun) {
  for (const bool lanes : {true, false}) {
    Engine e = sheared();
    EngineTesting::set_vector_law(e, lanes);
    e.cycle(testing::kSanitized ? 100 : kCycles);
    const Contacts c = e.capture().c;
    int framed = 0, unframed = 0;  // (a contact in Lmin has a frame from its first step)
    double length = 0, normal = 0;
    for (int i = 0; i < c.size(); ++i) {
      const Vec3 e1(c.history[40 * i + 12], c.history[40 * i + 13], c.history[40 * i + 14]);
      if (e1.squaredNorm() == 0) {
        unframed += c.state[i].last_type != ContactType::None;
        continue;
      }
      ++framed;
      length = std::max(length, std::abs(1 - e1.squaredNorm()));
      normal = std::max(normal, std::abs(e1.dot(c.state[i].last_normal)));
    }
    EXPECT_GT(framed, 100) << lanes;
    EXPECT_EQ(unframed, 0) << lanes;
    EXPECT_LE(length, law::ShearFrame::kSettled) << lanes;
    EXPECT_LE(normal, 1e-14) << lanes;
    std::printf("%s: %d frames, |1 - |e1|²| at most %.2g, |e1·n| at most %.2g\n", lanes ? "lanes" : "scalar",
                framed, length, normal);
  }
}

// The vector lanes (one pair type: the bench's) against the scalar pair loop, both the built-in law:
// every particle and contact history, Prony branches included, bitwise; with binder tension and
// with cohesion (the slip scales the shear branches), and with stiffness damping.
void lanes_match(const std::function<void(Engine&)>& with) {
  const long cycles = testing::kSanitized ? 40 : 300;
  Engine fast = sheared(), slow = sheared();
  with(fast);
  with(slow);
  EngineTesting::set_vector_law(slow, false);
  fast.cycle(cycles);
  slow.cycle(cycles);
  ASSERT_GT(fast.measure().n_sliding, 0);
  ASSERT_GT(fast.measure().n_type2, 0);
  EXPECT_TRUE(fast.serialize() == slow.serialize());
}
TEST(ContactProny, LanesMatchTheScalarLoopBitwise) {
  lanes_match([](Engine& e) { e.set_damping(0, 0, false, false); });
}
TEST(ContactProny, LanesMatchTheScalarLoopWithTensionAndCohesion) {
  lanes_match([](Engine& e) {
    e.set_binder_tension(true);
    e.set_cohesion(1, 1, 2e3, 1e3, 4e-4);  // Pa, Pa, m
  });
}
TEST(ContactProny, LanesMatchTheScalarLoopWithStiffnessDamping) { lanes_match([](Engine&) {}); }

// A Burgers run leaves Kelvin displacements in its contacts; with the Prony binder set in its place
// the lanes leave them alone (prepare() zeroes them) and the scalar loop zeroes them at its first
// step: the two runs stay the same, bitwise.
TEST(ContactProny, LanesMatchTheScalarLoopAfterABurgersRun) {
  static const Packing p = testing::dense_packing(200);
  const auto burgers_then_prony = [](bool lanes) {
    Engine e = bench_engine(p, BenchMode::Binder);
    e.set_fraction(0.1);
    e.set_grid(-20, -20, -20, 30, 0, 0);  // 1/s
    e.cycle(testing::kSanitized ? 20 : 100);
    const PronyBinder pn = bench_prony();
    e.set_binder_prony(1, 1, pn, scaled(pn, 0.5));
    EngineTesting::set_vector_law(e, lanes);
    e.cycle(testing::kSanitized ? 20 : 100);
    EXPECT_EQ(EngineTesting::vector_law_ran(e), lanes);
    return e.serialize();
  };
  EXPECT_TRUE(burgers_then_prony(true) == burgers_then_prony(false));
}

// Two sizes with CONSTANTS FILM: pair types that differ only in their Prony factors (A_pap/Lmin of
// the two radii) run in the same lanes, each lane driven by its own factor; the bench's strengths
// given as moduli (× Lmin/A_pap of the larger spheres), against the scalar loop bitwise.
TEST(ContactProny, LanesOfSeveralSizesWithFilmConstantsMatchTheScalarLoop) {
  Packing p = testing::dense_packing(200);
  const double r = p.radius[0], lmin = BenchMaterial{}.lmin, f = lmin / binder_area(r, r, lmin);  // m, m, 1/m
  for (int i = 0; i < p.size(); i += 2) p.radius[i] *= 0.97;
  const long cycles = testing::kSanitized ? 40 : 300;
  std::vector<Engine> runs;
  for (bool lanes : {true, false}) {
    Engine e = bench_engine(p, BenchMode::Prony);
    const PronyBinder pn = bench_prony();
    e.set_constants_mode(ConstantsMode::FromBinderFilm);
    e.set_binder_prony(1, 1, scaled(pn, f), scaled(pn, 1.5 * f));  // Pa (shear: E/3 of the contact's)
    e.set_fraction(0.1);
    e.set_damping(0, 0, false, false);
    e.set_grid(-20, -20, -20, 30, 0, 0);  // 1/s
    EngineTesting::set_vector_law(e, lanes);
    e.cycle(cycles);
    EXPECT_EQ(EngineTesting::vector_law_ran(e), lanes);
    runs.push_back(std::move(e));
  }
  const Measurement m = runs[0].measure();
  ASSERT_GT(m.n_sliding, 0);
  ASSERT_GT(m.n_type2, 0);
  EXPECT_TRUE(runs[0].serialize() == runs[1].serialize());
  EXPECT_EQ(m.s0, runs[1].measure().s0);
}

// A contact whose centre line turns over within one step: the vector lanes leave its branches as they
// were and hand it to the general law, which projects them (docs/model.md §4.2); the same as the
// scalar loop, bitwise, and the branches still sum to the binder force.
TEST(ContactProny, ReversedNormalIsRedoneBitwise) {
  std::vector<EngineState> ends;
  for (bool lanes : {true, false}) {
    Engine e = bench_engine(testing::overlapping_pair(), BenchMode::Prony);
    e.set_damping(0, 0, false, false);
    EngineTesting::set_vector_law(e, lanes);
    e.set_velocity(1, Vec3(0, 0.2, 0.1), Vec3::Zero());  // m/s: the shear branches load
    e.cycle(3);
    EngineState st = e.capture();
    ASSERT_EQ(st.c.size(), 1);
    ASSERT_GT(st.c.state[0].fs_bind.norm(), 0);
    testing::reverse_pair(st);
    e.restore(st);
    e.cycle(2);
    ends.push_back(e.capture());
  }
  const Contacts &fast = ends[0].c, &slow = ends[1].c;
  ASSERT_EQ(fast.size(), 1);
  ASSERT_EQ(slow.size(), 1);
  EXPECT_LT(fast.state[0].last_normal.x(), 0);  // the contact went on with the reversed normal
  EXPECT_EQ(fast.state[0].fs_bind, slow.state[0].fs_bind);
  EXPECT_EQ(fast.state[0].fn_bind, slow.state[0].fn_bind);
  EXPECT_EQ(fast.history, slow.history);
  EXPECT_GT(fast.state[0].fs_bind.norm(), 0);
  EXPECT_EQ(ends[0].p.vel[1], ends[1].p.vel[1]);
}

// (each thread's pairs begin anywhere in a block of the history columns: its first run is part of one)
TEST(ContactProny, BitwiseForOneTwoAndThreeThreads) {
  const long cycles = testing::kSanitized ? 40 : 1000;
  static const Packing p = testing::dense_packing(200);
  Engine one = bench_engine(p, BenchMode::Prony);
  one.cycle(cycles);
  ASSERT_GT(one.measure().n_type2, 0);
  for (int threads : {2, 3}) {
    Engine more = bench_engine(p, BenchMode::Prony);
    more.set_threads(threads);
    more.cycle(cycles);
    EXPECT_TRUE(more.serialize() == one.serialize()) << threads << " threads";
  }
}

// Δt = f·2·sqrt(m_min/k_max), k_max the larger of kn and the binder's instantaneous contact stiffness
// (Prony k_inf + Σ k; × A_pap/Lmin with CONSTANTS FILM); a Burgers binder counts in FILM mode only.
TEST(ContactProny, TimeStepSeesTheInstantaneousStiffness) {
  const double m = 4.0 / 3 * std::numbers::pi, f = 0.05;
  PronyBinder p = series(12, 1.0, 0.5);
  Engine e = pair_engine(p, {});
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / total(p)), 1e-15);  // kn = Σ k + k_inf
  e.set_normal(1, 1, 10 * total(p), {});
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / (10 * total(p))), 1e-15);  // kn the larger
  e.set_normal(1, 1, 0.1 * total(p), {});
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / total(p)), 1e-15);  // the binder the larger
  e.set_constants_mode(ConstantsMode::FromBinderFilm);
  const double film = binder_area(1, 1, 0.5) / 0.5;
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / std::max(0.1, film) / total(p)), 1e-15);
  // Burgers (E1 = 100 kn): the 1995 rule AS-GIVEN, its Maxwell spring × A_pap/Lmin in FILM mode
  e.set_binder_prony(1, 1, {}, {});
  e.set_normal(1, 1, 1.0, {100, 10, 50, 20});
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / (100 * film)), 1e-15);
  e.set_constants_mode(ConstantsMode::AsGiven);
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / 1.0), 1e-15);
}

// TIMESTEP TOTAL counts a Burgers binder given AS-GIVEN too; the check gives the fraction the 1995
// step is of the total stiffness's, f·sqrt(k_total/kn), unsafe past 0.5/sqrt(12) (docs/model.md §6).
TEST(ContactProny, TotalRuleCountsEveryBinderAndTheCheckSaysTheFraction) {
  const double m = 4.0 / 3 * std::numbers::pi, f = 0.05;
  Engine e = pair_engine({}, {});
  e.set_normal(1, 1, 1.0, {100, 10, 50, 20});  // E1 = 100 kn
  e.set_shear(1, 1, 0.5, {400, 10, 50, 20});   // the shear binder the stiffest: 400 kn
  const Engine::TimeStepCheck c = e.time_step_check();
  EXPECT_NEAR(c.dt, f * 2 * std::sqrt(m / 1.0), 1e-15);
  EXPECT_EQ(c.k_max, 1.0);
  EXPECT_EQ(c.k_total, 400.0);
  EXPECT_NEAR(c.effective_fraction, f * 20, 1e-15);
  EXPECT_NEAR(c.safe_fraction, 0.5 / std::sqrt(12.0), 1e-15);
  EXPECT_TRUE(c.unsafe);
  e.set_time_step_rule(TimeStepRule::Total);
  EXPECT_NEAR(e.time_step(), f * 2 * std::sqrt(m / 400.0), 1e-15);
  EXPECT_NEAR(e.time_step_check().effective_fraction, f, 1e-15);
  EXPECT_FALSE(e.time_step_check().unsafe);
  // the rule is part of the state
  Engine back = pair_engine({}, {});
  back.deserialize(e.serialize());
  EXPECT_EQ(back.time_step(), e.time_step());
  e.set_time_step_rule(TimeStepRule::Asbal1995);
  e.set_shear(1, 1, 0.5, {2, 10, 50, 20});  // E1 = 2 kn: f·sqrt(100) = 0.5 > 0.144, still unsafe
  EXPECT_TRUE(e.time_step_check().unsafe);
  e.set_normal(1, 1, 1.0, {4, 10, 50, 20});  // every binder within 4 kn: f·2 = 0.1, safe
  e.set_shear(1, 1, 0.5, {4, 10, 50, 20});
  EXPECT_FALSE(e.time_step_check().unsafe);
}

// With CONSTANTS FILM the strengths are the binder's moduli: the contact's are k·A_pap/Lmin
// (normal) and k·A_pap/(3 Lmin) (shear), and the step response starts at δ Σ k_j A_pap/Lmin.
TEST(ContactProny, FilmConstantsScaleByAreaOverLmin) {
  const PronyBinder p = series(12, 1.0);
  Engine e = pair_engine(p, {});
  e.set_constants_mode(ConstantsMode::FromBinderFilm);
  const double film = binder_area(1, 1, 0.5) / 0.5, delta = 1e-6;
  e.set_fraction(1e-4 / (2 * std::sqrt(4.0 / 3 * std::numbers::pi / (film * total(p)))));
  const double t0 = e.time_step();
  e.set_velocity(1, {-delta / t0, 0, 0}, Vec3::Zero());
  e.cycle(1);
  double ref = 0;
  for (int j = 0; j < p.n; ++j) ref += film * p.k[j] * p.tau[j] * (delta / t0) * -std::expm1(-t0 / p.tau[j]);
  EXPECT_NEAR(e.contact(0).fn / ref, 1.0, 1e-12);
}

TEST(ContactProny, BadSeriesAreRefused) {
  Engine e(20, 20, 20, 0, 2, 0);
  const auto message = [&](const PronyBinder& n, const PronyBinder& s) -> std::string {
    try {
      e.set_binder_prony(1, 1, n, s);
    } catch (const std::invalid_argument& x) {
      return x.what();
    }
    return "";
  };
  PronyBinder negative = series(3, 1.0);
  negative.k[1] = -1;
  std::string m = message(negative, {});
  EXPECT_NE(m.find("PRONY"), std::string::npos) << m;
  EXPECT_NE(m.find("term 2"), std::string::npos) << m;
  EXPECT_NE(m.find("k = -1"), std::string::npos) << m;
  PronyBinder many = series(3, 1.0);
  many.n = kMaxBinderTerms + 1;
  m = message({}, many);
  EXPECT_NE(m.find("shear binder has 33 terms (expected 0..32)"), std::string::npos) << m;
  PronyBinder zero_time = series(3, 1.0);
  zero_time.tau[2] = 0;
  EXPECT_NE(message(zero_time, {}).find("tau = 0"), std::string::npos);
  PronyBinder pulls = series(3, 1.0, -1);
  EXPECT_NE(message(pulls, {}).find("k_inf = -1"), std::string::npos);
  EXPECT_THROW(e.set_binder_prony(0, 1, series(2, 1.0), {}), std::invalid_argument);  // surface type
  EXPECT_EQ(e.surface_pair(1, 1).pn, PronyBinder{});  // nothing set by a refused command
  // terms beyond n are dropped, so that equal series compare equal
  PronyBinder tail = series(3, 1.0);
  tail.k[5] = 7;
  e.set_binder_prony(1, 2, tail, {});
  EXPECT_EQ(e.surface_pair(2, 1).pn, series(3, 1.0));
}

// A Prony binder under a law other than the built-in one is refused when the cycles start.
TEST(ContactProny, RefusedUnderAnotherLaw) {
  Engine e = pair_engine(series(3, 1.0), {});
  e.set_contact_law(std::make_shared<testing::ElasticLaw>());
  try {
    e.cycle(1);
    ADD_FAILURE() << "ran";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find("built-in contact law"), std::string::npos) << x.what();
  }
}

}  // namespace
}  // namespace asbal::dem
