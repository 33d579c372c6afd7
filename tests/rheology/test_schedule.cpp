// Strain-rate schedules: the closed forms stage by stage against the stateful elements and an
// independent Runge–Kutta integration of each element's ODE, and the schedule file format.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rheology/element_sets.hpp"
#include "rheology/schedule.hpp"

namespace r = asbal::rheology;

namespace {

double peak(const std::vector<r::Sample>& v) {
  double p = 0;
  for (const auto& s : v) p = std::max(p, std::abs(s.stress));
  return p;
}

// Classical RK4 on the element's own ODE, written as y' = M y + c·rate with steps aligned to the
// stage boundaries; returns the stress at the end of each stage. State y: Maxwell (σ, –);
// Kelvin (ε, –); Burgers (σ, εk).
std::vector<double> rk4_stage_ends(const r::Element& e, const r::Schedule& sch, double h) {
  double m00 = 0, m01 = 0, m10 = 0, m11 = 0, c0 = 1;
  if (const auto* m = std::get_if<r::Maxwell>(&e)) {
    m00 = -m->E / m->eta, c0 = m->E;
  } else if (const auto* g = std::get_if<r::Burgers>(&e)) {
    m00 = -g->E1 / g->eta1 - g->E1 / g->eta2, m01 = g->E1 * g->E2 / g->eta2, c0 = g->E1;
    m10 = 1 / g->eta2, m11 = -g->E2 / g->eta2;
  }
  std::vector<double> out;
  double y0 = 0, y1 = 0;
  for (const auto& st : sch.stages) {
    const double f0 = c0 * st.rate;
    const auto n = static_cast<long long>(std::llround((st.t_end - st.t_start) / h));
    for (long long i = 0; i < n; ++i) {
      const double k1a = m00 * y0 + m01 * y1 + f0, k1b = m10 * y0 + m11 * y1;
      const double a2 = y0 + 0.5 * h * k1a, b2 = y1 + 0.5 * h * k1b;
      const double k2a = m00 * a2 + m01 * b2 + f0, k2b = m10 * a2 + m11 * b2;
      const double a3 = y0 + 0.5 * h * k2a, b3 = y1 + 0.5 * h * k2b;
      const double k3a = m00 * a3 + m01 * b3 + f0, k3b = m10 * a3 + m11 * b3;
      const double a4 = y0 + h * k3a, b4 = y1 + h * k3b;
      const double k4a = m00 * a4 + m01 * b4 + f0, k4b = m10 * a4 + m11 * b4;
      y0 += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
      y1 += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
    }
    if (const auto* k = std::get_if<r::Kelvin>(&e))
      out.push_back(k->E * y0 + k->eta * st.rate);
    else
      out.push_back(y0);
  }
  return out;
}

std::vector<double> stage_ends(const std::vector<r::Sample>& v, const r::Schedule& sch) {
  std::vector<double> out;
  std::size_t i = 0;
  for (const auto& st : sch.stages) {
    while (!(v[i].t == st.t_end && v[i].rate == st.rate)) ++i;
    out.push_back(v[i].stress);
  }
  return out;
}

}  // namespace

TEST(Schedule, DissertationScheduleInPerSecond) {
  const auto s = r::dissertation_schedule();
  ASSERT_EQ(s.stages.size(), 8u);
  EXPECT_EQ(s.t_begin(), 0);
  EXPECT_EQ(s.t_end(), 300);
  const double rates[] = {1e-3, 0, -1e-3, 0, 2e-3, -2e-3, 0, -1e-3};  // %/s ÷ 100
  const double ends[] = {60, 90, 150, 180, 200, 220, 250, 300};
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(s.stages[i].rate, rates[i]);
    EXPECT_EQ(s.stages[i].t_end, ends[i]);
  }
}

TEST(Schedule, ClosedFormsAgreeWithStatefulElementsForAllTable21Sets) {
  // Both are exact, so they agree to rounding: 1e-9 of the peak stress, at a fine (0.01 s) and a
  // coarse (7 s, off the stage grid) sampling interval.
  const auto sch = r::dissertation_schedule();
  for (const auto& set : r::table_2_1_sets()) {
    for (double dt : {0.01, 7.0}) {
      const auto closed = r::respond(set.element, sch, dt, r::Evaluation::ClosedForm);
      const auto stepped = r::respond(set.element, sch, dt, r::Evaluation::Stepping);
      ASSERT_EQ(closed.size(), stepped.size());
      const double tol = 1e-9 * peak(closed);
      double worst = 0;
      for (std::size_t i = 0; i < closed.size(); ++i) {
        ASSERT_EQ(closed[i].t, stepped[i].t);
        worst = std::max(worst, std::abs(closed[i].stress - stepped[i].stress));
      }
      EXPECT_LE(worst, tol) << set.name << " dt " << dt;
    }
  }
}

TEST(Schedule, ClosedFormsAgreeWithRungeKuttaForAllTable21Sets) {
  // RK4 of the ODE itself (h = 1e-3 s; Burgers h = 2e-4 s, r1 h ≈ 2.2, still stable, and the
  // fast mode has decayed by each stage end): stage-end stresses within 1e-8 of the peak stress.
  const auto sch = r::dissertation_schedule();
  for (const auto& set : r::table_2_1_sets()) {
    const double h = std::holds_alternative<r::Burgers>(set.element) ? 2e-4 : 1e-3;
    const auto closed = r::respond(set.element, sch, 0.5);
    const auto ends = stage_ends(closed, sch), rk = rk4_stage_ends(set.element, sch, h);
    for (std::size_t i = 0; i < ends.size(); ++i)
      EXPECT_NEAR(ends[i], rk[i], 1e-8 * peak(closed)) << set.name << " stage " << i;
  }
}

TEST(Schedule, MaxwellLoadingAndKelvinRateJump) {
  const auto sch = r::dissertation_schedule();
  // Maxwell (1), T = 10 s: σ(60) = λ ε̇ (1 − e^(−6)) = 1e6 (1 − e^(−6)) Pa (relative 1e-12).
  const auto m = r::respond(r::element_set("maxwell1").element, sch, 0.1);
  const auto it = std::find_if(m.begin(), m.end(), [](const r::Sample& s) { return s.t == 60; });
  ASSERT_NE(it, m.end());
  EXPECT_NEAR(it->stress, 1e6 * (1 - std::exp(-6.0)), 1e-12 * 1e6);
  EXPECT_DOUBLE_EQ(it->strain, 0.06);
  // Kelvin (2): the two rows at t = 60 s differ by λ Δε̇ = 1e10 × (0 − 1e-3) Pa (relative 1e-12).
  const auto k = r::respond(r::element_set("kelvin2").element, sch, 0.1);
  std::vector<r::Sample> at60;
  std::copy_if(k.begin(), k.end(), std::back_inserter(at60), [](const r::Sample& s) { return s.t == 60; });
  ASSERT_EQ(at60.size(), 2u);
  EXPECT_EQ(at60[0].rate, 1e-3);
  EXPECT_EQ(at60[1].rate, 0);
  EXPECT_NEAR(at60[1].stress - at60[0].stress, -1e7, 1e-12 * 1e7);
  EXPECT_NEAR(at60[1].stress, 1e8 * 0.06, 1e-6);
  // and the schedule opens with the jump from rest, 0 → λ ε̇ = 1e7 Pa.
  EXPECT_EQ(k[0].stress, 0);
  EXPECT_NEAR(k[1].stress, 1e7, 1e-12 * 1e7);
}

TEST(Schedule, SamplingGridAndBoundaryRows) {
  // dt = 0.1 s over 300 s: 3000 intervals, plus one extra row at each of the 7 inner boundaries
  // and the rest row before t = 0.
  const auto v = r::respond(r::element_set("burgers1").element, r::dissertation_schedule(), 0.1);
  EXPECT_EQ(v.size(), 3001u + 7u + 1u);
  EXPECT_EQ(v.front().t, 0);
  EXPECT_EQ(v.front().rate, 0);
  EXPECT_EQ(v[1].rate, 1e-3);
  EXPECT_EQ(v.back().t, 300);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_GE(v[i].t, v[i - 1].t);
  // Final strain: 0.06 − 0.06 + 0.04 − 0.04 − 0.05 = −0.05.
  EXPECT_NEAR(v.back().strain, -0.05, 1e-15);
}

TEST(Schedule, InitialStressRelaxes) {
  // Maxwell from σ0 at zero rate: σ0 e^(−t/T); Burgers closed form and stepping agree from σ0 too.
  const r::Schedule hold{{{0, 50, 0}}};
  const auto m = r::respond(r::Maxwell{1e8, 1e9}, hold, 1.0, r::Evaluation::ClosedForm, 2e5);
  EXPECT_NEAR(m.back().stress, 2e5 * std::exp(-5.0), 1e-9);
  const r::Burgers b{1e9, 1e7, 1e5, 1e5};
  const auto c = r::respond(b, r::dissertation_schedule(), 1.0, r::Evaluation::ClosedForm, 3e4);
  const auto s = r::respond(b, r::dissertation_schedule(), 1.0, r::Evaluation::Stepping, 3e4);
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c[i].stress, s[i].stress, 1e-9 * peak(c));
}

TEST(Schedule, ParsesPercentAndPerSecondFiles) {
  std::istringstream pct(
      "# the dissertation's schedule\n"
      "t_start_s,t_end_s,rate_percent_per_s\n"
      "0,60,0.1\n60,90,0\n90,150,-0.1\n150,180,0\n\n180,200,0.2\n200,220,-0.2\n220,250,0\n250,300,-0.1\n");
  const auto s = r::parse_schedule(pct, "pct.csv"), d = r::dissertation_schedule();
  ASSERT_EQ(s.stages.size(), d.stages.size());
  for (std::size_t i = 0; i < s.stages.size(); ++i) EXPECT_DOUBLE_EQ(s.stages[i].rate, d.stages[i].rate);
  std::istringstream per(" t_start_s , t_end_s , rate_per_s \r\n5,10,1e-3\r\n");
  const auto p = r::parse_schedule(per, "per.csv");
  ASSERT_EQ(p.stages.size(), 1u);
  EXPECT_EQ(p.t_begin(), 5);
  EXPECT_DOUBLE_EQ(p.stages[0].rate, 1e-3);
}

TEST(Schedule, BadFilesNameFileAndLine) {
  using testing::HasSubstr;
  auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      r::parse_schedule(in, "s.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("time,rate\n0,1\n"), HasSubstr("s.csv:1: expected the header"));
  EXPECT_THAT(error("t_start_s,t_end_s,rate_per_s\n0,60,1e-3\n60,x,0\n"), HasSubstr("s.csv:3: expected three numbers"));
  EXPECT_THAT(error("t_start_s,t_end_s,rate_per_s\n0,60\n"), HasSubstr("s.csv:2: expected three numbers"));
  EXPECT_THAT(error("t_start_s,t_end_s,rate_per_s\n0,60,0\n61,70,0\n"), HasSubstr("s.csv:3: stage starts at t = 61"));
  EXPECT_THAT(error("t_start_s,t_end_s,rate_per_s\n10,10,0\n"), HasSubstr("s.csv:2: t_end_s (10) must exceed"));
  EXPECT_THAT(error("t_start_s,t_end_s,rate_per_s\n"), HasSubstr("s.csv: the schedule has no stages"));
  EXPECT_THAT(error(""), HasSubstr("s.csv: empty schedule"));
  EXPECT_THROW(r::read_schedule("/nonexistent/schedule.csv"), std::runtime_error);
}

TEST(Schedule, DissertationChainingRestartsEachStageFromStressAlone) {
  // Independent chaining of docs/model.md §2.1 (σ̇(0+) = E1 ε̇0 at every stage): equal to 1e-9 of the
  // peak; it differs from the element's true response by more than 1 % of the peak for Burgers (1)
  // (about 10 %, the Kelvin state it forgets), and not at all for Maxwell (1e-9).
  const auto sch = r::dissertation_schedule();
  const auto& b = std::get<r::Burgers>(r::element_set("burgers1").element);
  const auto d = r::respond(b, sch, 0.5, r::Evaluation::Dissertation);
  const auto exact = r::respond(b, sch, 0.5);
  double s0 = 0, worst_chain = 0, worst_exact = 0;
  std::size_t i = 1;  // row 0: at rest
  for (const auto& st : sch.stages) {
    for (; i < d.size(); ++i) {
      if (d[i].rate != st.rate) continue;  // the previous stage's boundary row
      const double v = b.stress_at(d[i].t - st.t_start, s0, st.rate);
      worst_chain = std::max(worst_chain, std::abs(v - d[i].stress));
      worst_exact = std::max(worst_exact, std::abs(exact[i].stress - d[i].stress));
      if (d[i].t == st.t_end) {
        s0 = v;
        ++i;
        break;
      }
    }
  }
  EXPECT_LE(worst_chain, 1e-9 * peak(exact));
  EXPECT_GT(worst_exact, 0.01 * peak(exact));
  const auto m = r::element_set("maxwell1").element;
  const auto md = r::respond(m, sch, 0.5, r::Evaluation::Dissertation), me = r::respond(m, sch, 0.5);
  for (std::size_t k = 0; k < md.size(); ++k) EXPECT_NEAR(md[k].stress, me[k].stress, 1e-9 * peak(me));
}
