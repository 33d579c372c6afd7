// The binder element of a contact driven directly (docs/model.md §4.2): exact integration against the
// closed forms of docs/model.md §2, relaxation, the stateless 1995 increment, the vector shear element and
// the rotation of the stored shear state with the normal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "dem/contact_law.hpp"
#include "test_contact_util.hpp"

namespace asbal::dem {
namespace {

using testing::BurgersForm;
using testing::BurgersStages;
using testing::geometry;

struct Stage {
  double duration, rate;  // element rate (compression rate for the normal binder)
};
// docs/model.md §2.1 schedule (rates in %/s, here used as 1e-3 length/time per %/s) and a short one.
const std::vector<Stage> kDissertationSchedule = {{60, 1e-3}, {30, 0}, {60, -1e-3}, {30, 0},
                                                  {20, 2e-3}, {20, -2e-3}, {30, 0}, {50, -1e-3}};
const std::vector<Stage> kShortSchedule = {{2, 1e-3}, {1, 0}, {2, -1e-3}, {1, 0}, {1, 2e-3}};

// Table 2.1 Burgers sets 1–3 (E1, λ1, E2, λ2), used as contact constants.
const BinderConstants kBurgers[] = {{1e12, 1e9, 1e8, 1e8}, {1e12, 1e10, 1e8, 1e8}, {1e12, 1e11, 1e8, 1e8}};

PairConstants binder_pair(const BinderConstants& b, bool normal, BinderIntegration integ) {
  PairConstants c;
  (normal ? c.binder_n : c.binder_s) = b;
  c.lmin = 0.4;
  c.coh_a = 1e30;            // no sliding
  c.binder_tension = true;   // the schedules pull as well as push
  c.integration = integ;
  return c;
}

// Runs a schedule through a Type II contact; returns the largest deviation from the staged closed form
// and the largest |F|. The binder force is read as fn (normal) or −fs·t (shear, t the sliding direction).
std::pair<double, double> run_schedule(const BinderConstants& b, bool normal, double dt, const std::vector<Stage>& stages,
                                       bool use_prepare) {
  PairConstants c = binder_pair(b, normal, BinderIntegration::Exact);
  if (use_prepare) prepare(c, dt);
  const Vec3 n = Vec3(2, -1, 2) / 3.0, t = Vec3(1, 2, 0) / std::sqrt(5.0);
  BurgersStages closed(BurgersForm(b.Km, b.Cm, b.Kk, b.Ck));
  ContactState s;
  double err = 0, fmax = 0;
  bool first = true;
  for (const Stage& st : stages) {
    const long steps = std::lround(st.duration / dt);
    const Vec3 v = normal ? Vec3(-st.rate * n) : Vec3(st.rate * t);
    for (long k = 1; k <= steps; ++k) {
      const ContactResult r = asbal_update(geometry(n, 0.2, 1, 1, v), c, dt, s);
      const double f = normal ? r.fn : -r.fs.dot(t);
      const double expected = closed.at(static_cast<double>(k) * dt, st.rate);
      if (first) {  // from rest the printed β, γ of docs/model.md §2.1 hold as they stand
        const double printed = closed.f.printed(static_cast<double>(k) * dt, 0, st.rate);
        EXPECT_NEAR(expected, printed, 1e-9 * std::abs(printed));
      }
      err = std::max(err, std::abs(f - expected));
      if (!normal) err = std::max(err, (r.fs + f * t).norm());  // stays along −t
      fmax = std::max(fmax, std::abs(expected));
    }
    closed.run(st.duration, st.rate);
    first = false;
  }
  return {err, fmax};
}

// Exact integration = stage-by-stage closed form, at any step size (tolerance 1e-9 of the largest force).
TEST(ContactBinder, ExactNormalMatchesStagedClosedFormAtAnyStep) {
  for (const BinderConstants& b : kBurgers) {
    const auto [err, fmax] = run_schedule(b, true, 10.0, kDissertationSchedule, false);
    EXPECT_LT(err, 1e-9 * fmax) << "Burgers lambda1 = " << b.Cm;
  }
  for (double dt : {1e-4, 0.5}) {
    const auto [err, fmax] = run_schedule(kBurgers[1], true, dt, kShortSchedule, true);
    EXPECT_LT(err, 1e-9 * fmax) << "dt " << dt;
  }
}

TEST(ContactBinder, ExactShearMatchesStagedClosedFormAtAnyStep) {
  for (const BinderConstants& b : kBurgers) {
    const auto [err, fmax] = run_schedule(b, false, 10.0, kDissertationSchedule, false);
    EXPECT_LT(err, 1e-9 * fmax) << "Burgers lambda1 = " << b.Cm;
  }
  for (double dt : {1e-4, 0.5}) {
    const auto [err, fmax] = run_schedule(kBurgers[0], false, dt, kShortSchedule, true);
    EXPECT_LT(err, 1e-9 * fmax) << "dt " << dt;
  }
}

// Held at constant displacement after a ramp, the force relaxes as (Δu/τ) ∫ E(s) ds over the last τ
// (docs/model.md §2 relaxation modulus); a one-step ramp is the instantaneous step limit, E(t)·Δu.
TEST(ContactBinder, ExactBinderRelaxesWithTheRelaxationModulus) {
  const BinderConstants b{1e6, 1e6, 1e5, 1e5};
  const BurgersForm f(b.Km, b.Cm, b.Kk, b.Ck);
  const double du = 1e-3;
  for (bool normal : {true, false}) {
    const PairConstants c = binder_pair(b, normal, BinderIntegration::Exact);
    const Vec3 n = Vec3::UnitX(), t = Vec3::UnitZ();
    // (a) ramp of τ = 1e-3 in 100 steps, then hold with 1e-2 steps: exact to 1e-9.
    {
      ContactState s;
      const double tau = 1e-3, v = du / tau;
      for (int k = 0; k < 100; ++k)
        asbal_update(geometry(n, 0.1, 1, 1, normal ? Vec3(-v * n) : Vec3(v * t)), c, tau / 100, s);
      for (int k = 1; k <= 500; ++k) {
        const ContactResult r = asbal_update(geometry(n, 0.1, 1, 1), c, 1e-2, s);
        const double time = tau + 1e-2 * k;
        const double expected = v * f.relaxation_integral(time - tau, time);
        const double force = normal ? r.fn : -r.fs.dot(t);
        ASSERT_NEAR(force, expected, 1e-9 * std::abs(expected)) << "t " << time;
      }
    }
    // (b) one-step ramp of 1e-9: the force is E(t)·Δu to within r1·τ ≈ 1e-8 relative.
    {
      ContactState s;
      const double tau = 1e-9, v = du / tau;
      asbal_update(geometry(n, 0.1, 1, 1, normal ? Vec3(-v * n) : Vec3(v * t)), c, tau, s);
      for (double hold : {1e-3, 0.1, 1.0, 10.0, 50.0}) {
        ContactState s2 = s;
        const ContactResult r = asbal_update(geometry(n, 0.1, 1, 1), c, hold, s2);
        const double expected = f.relaxation(hold + tau) * du;
        const double force = normal ? r.fn : -r.fs.dot(t);
        EXPECT_NEAR(force, expected, 1e-7 * b.Km * du) << "hold " << hold;
      }
    }
  }
}

// The 1995 increment: each step adds the zero-state response α + β e^(−r1 Δt) + γ e^(−r2 Δt) (σ(0) = 0,
// ε̇0 = current velocity); held still, the force never relaxes. The exact element does.
TEST(ContactBinder, Asbal1995IncrementAndNoRelaxation) {
  const BinderConstants b = kBurgers[1];
  const BurgersForm f(b.Km, b.Cm, b.Kk, b.Ck);
  const double dt = 0.05, v = 1e-3;
  for (bool normal : {true, false}) {
    const Vec3 n = Vec3(0, 0.8, -0.6), t = Vec3::UnitX();
    auto force = [&](const ContactResult& r) { return normal ? r.fn : -r.fs.dot(t); };
    const Vec3 push = normal ? Vec3(-v * n) : Vec3(v * t);
    const PairConstants c = binder_pair(b, normal, BinderIntegration::Asbal1995);
    const PairConstants ce = binder_pair(b, normal, BinderIntegration::Exact);
    ContactState s, se;
    const double inc = f.printed(dt, 0, v);
    ContactResult r = asbal_update(geometry(n, 0.1, 1, 1, push), c, dt, s);
    asbal_update(geometry(n, 0.1, 1, 1, push), ce, dt, se);
    EXPECT_NEAR(force(r), inc, 1e-12 * inc);  // tolerance: round-off
    const double held = force(r);
    ContactResult re;
    for (int k = 0; k < 1000; ++k) {
      r = asbal_update(geometry(n, 0.1, 1, 1), c, dt, s);
      re = asbal_update(geometry(n, 0.1, 1, 1), ce, dt, se);
    }
    EXPECT_EQ(force(r), held);                 // no relaxation at all
    EXPECT_LT(force(re), 0.1 * held);          // the exact element relaxes (to ≈ 0.029 of it here)
    EXPECT_GT(force(re), 0);
    for (int k = 0; k < 2; ++k) r = asbal_update(geometry(n, 0.1, 1, 1, push), c, dt, s);
    EXPECT_NEAR(force(r), 3 * inc, 3e-12 * inc);  // increments add, whatever the history
  }
}

// The stored shear forces (aggregate and binder) and the binder's Kelvin displacement rotate with the
// normal: turn n by 90° about z in N steps with no relative motion.
TEST(ContactBinder, StoredShearRotatesWithTheNormal) {
  for (int N : {1, 7, 1000}) {
    for (int variant = 0; variant < 3; ++variant) {  // 0: aggregate spring; 1: 1995 binder; 2: exact binder
      PairConstants c;
      c.ks = 1e6;
      c.mu_p = 1e6;
      c.lmin = 0.4;
      c.coh_a = 1e30;
      if (variant > 0) {
        c.binder_s = {1e6, 1e6, 1e5, 1e5};
        c.integration = variant == 1 ? BinderIntegration::Asbal1995 : BinderIntegration::Exact;
      }
      const double gap = variant == 0 ? -1e-3 : 0.1, dt = 1e-3;
      ContactState s, ref;
      const Vec3 n0 = Vec3::UnitX();
      const Vec3 w(0, 0.3, -0.5);  // tangential velocity
      asbal_update(geometry(n0, gap, 1, 1, w), c, dt, s);
      asbal_update(geometry(n0, gap, 1, 1, w), c, dt, ref);
      for (int k = 1; k <= N; ++k) {
        const double th = 0.5 * std::numbers::pi * k / N;
        const Vec3 n(std::cos(th), std::sin(th), 0);
        const ContactResult r = asbal_update(geometry(n, gap, 1, 1), c, dt, s);
        const ContactResult rr = asbal_update(geometry(n0, gap, 1, 1), c, dt, ref);
        const Vec3 a = rr.fs;  // the same history without rotation: (0, a_y, a_z)
        const Vec3 expected(-a.y() * std::sin(th), a.y() * std::cos(th), a.z());
        const double m = a.norm();
        ASSERT_GT(m, 0);
        EXPECT_NEAR(r.fs.norm(), m, 1e-12 * m) << "N " << N << " variant " << variant;  // magnitude kept
        EXPECT_LT(std::abs(r.fs.dot(n)), 1e-12 * m);                                       // stays tangent
        EXPECT_LT((r.fs - expected).norm(), 1e-12 * m);                                    // rotated about z
        if (variant == 2) {
          const Vec3 uk(-ref.uk_s.y() * std::sin(th), ref.uk_s.y() * std::cos(th), ref.uk_s.z());
          EXPECT_LT((s.uk_s - uk).norm(), 1e-12 * ref.uk_s.norm());
        }
      }
    }
  }
}

}  // namespace
}  // namespace asbal::dem
