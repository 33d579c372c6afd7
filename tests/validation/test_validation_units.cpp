// The pieces of the validation driver: deck templates, the cut of a deck for --quick, the binder
// inputs of the temperature series against Table 4.2, and the curve analysis on a hand-made series.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "deck/commands.hpp"
#include "rheology/sweep_data.hpp"
#include "validation/analysis.hpp"
#include "validation/deck_template.hpp"
#include "validation/experiments.hpp"
#include "validation/temperature_inputs.hpp"

namespace asbal::validation {
namespace {

TEST(ValidationTemplate, FillsFieldsAndNamesWhatIsMissing) {
  EXPECT_EQ(fill_template("A {{X}} b {{Y_2}}\n{x}}", {{"X", "1"}, {"Y_2", "two"}}, "t.dat"), "A 1 b two\n{x}}");
  try {
    fill_template("a\nSEED {{SEED}}\n", {}, "t.dat");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("t.dat:2:"));
    EXPECT_THAT(e.what(), testing::HasSubstr("{{SEED}}"));
  }
  EXPECT_THROW(fill_template("a", {{"UNUSED", "1"}}, "t.dat"), std::runtime_error);
}

TEST(ValidationTemplate, CutAfterCyclesShortensTheLastCycle) {
  const std::string deck = "START 1 1 1 1 1 0\nt\nC 200\nPR G\nc 300 S0=-2E5 * comment\nC 100\nSTOP\n";
  EXPECT_EQ(cut_after_cycles(deck, 0), deck);
  EXPECT_EQ(cut_after_cycles(deck, 250), "START 1 1 1 1 1 0\nt\nC 200\nPR G\nc 50 S0=-2E5 * comment\nSTOP\n");
  EXPECT_EQ(cut_after_cycles(deck, 200), "START 1 1 1 1 1 0\nt\nC 200\nSTOP\n");
  EXPECT_EQ(cut_after_cycles(deck, 10000), deck);  // fewer cycles than the limit: unchanged
}

// Every planned deck parses: the templates and the fields the plan gives them agree.
TEST(ValidationPlan, EveryDeckParses) {
  const auto sweep = rheology::read_sweep_file(std::string(ASBAL_SOURCE_DIR) + "/data/aab1_frequency_sweep.csv");
  std::vector<TemperatureInputs> t;
  for (double T : {5.0, 15.0, 25.0, 35.0}) t.push_back(temperature_inputs(sweep, T));
  PlanOptions o;
  o.seeds = 1;
  const auto runs = plan_runs(o, t);
  EXPECT_EQ(runs.size(), 2u + 3 + 1 + 2 + 16 + 4 + 8);  // Prony: 4 temperatures × 2 rates
  for (const auto& r : runs) {
    const deck::Deck d = deck::parse_deck(make_deck(r, ASBAL_SOURCE_DIR), r.id + ".dat");
    long cycles = 0;
    for (const auto& c : d.commands)
      if (c.id == deck::CommandId::Cycle) cycles += c.integer(0);
    EXPECT_GT(cycles, r.test_start) << r.id;  // the test comes after the 5000 compaction cycles
  }
}

// Table 4.2 (the dissertation's printed values, exact rows): 2PM → Burgers from Appendix G at 15, 25, 35 °C, to the
// printed 3 digits of the printed values (1 %: the CSV sweep rounds |G*| and δ as Appendix G prints them).
TEST(ValidationTemperature, InputsReproduceTable42AndTheStatedCohesionAndExpansion) {
  const auto sweep = rheology::read_sweep_file(std::string(ASBAL_SOURCE_DIR) + "/data/aab1_frequency_sweep.csv");
  struct Want {
    double T, E1, l1, E2, l2;
  };
  const Want want[] = {{15, 1.53e9, 4.12e8, 2.69e9, 7.18e7},
                       {25, 8.72e8, 1.27e8, 1.04e9, 2.90e7},
                       {35, 4.41e8, 3.65e7, 3.76e8, 1.11e7},
                       {5, 2.51e9, 1.42e9, 7.41e9, 1.89e8}};  // 5 °C: with Appendix G's Eii = 666.5 MPa
  for (const auto& w : want) {
    const TemperatureInputs t = temperature_inputs(sweep, w.T);
    EXPECT_NEAR(t.burgers.E1 / w.E1, 1, 0.01) << w.T;
    EXPECT_NEAR(t.burgers.eta1 / w.l1, 1, 0.01) << w.T;
    EXPECT_NEAR(t.burgers.E2 / w.E2, 1, 0.01) << w.T;
    EXPECT_NEAR(t.burgers.eta2 / w.l2, 1, 0.01) << w.T;
    EXPECT_NEAR(t.cohesion_Pa, 1e5 * std::pow(10.0, (25 - w.T) / 10), 1e-6 * t.cohesion_Pa);
    EXPECT_NEAR(t.r1_mm, 10 * (1 + 14.4e-6 * (w.T - 25)), 1e-12);
    EXPECT_NEAR(t.r2_mm, 15 * (1 + 14.4e-6 * (w.T - 25)), 1e-12);
  }
}

deck::Series series(const std::vector<std::vector<double>>& rows) {
  deck::Series s;
  const char* names[] = {"cycle", "ed", "e33", "ev", "q", "s11", "s22", "s33", "vma", "coord",
                         "n_type1", "n_type2", "sliding", "max_disp", "max_rot"};
  for (const char* n : names) s.names.push_back(n);
  for (const auto& r : rows)
    for (std::size_t k = 0; k < s.names.size(); ++k) s.columns[s.names[k]].push_back(r[k]);
  return s;
}

TEST(ValidationAnalysis, CurveFromTheTestStartPeakAndSlope) {
  // cycle, ed, e33, ev, q, s11, s22, s33, vma, coord, t1, t2, sliding, disp, rot
  const auto s = series({{4800, 0, 0, -0.5, 1000, 0, 0, 0, 0.3, 7, 1, 1, 0, 0, 0},
                         {5000, 0, -0.1, -0.5, 2000, -1e5, -1e5, -2e5, 0.33, 7, 2, 2, 0, 0, 0},
                         {5200, -0.02, -0.13, -0.49, 150e3, -1e5, -1e5, -3e5, 0.34, 6, 3, 3, 0.1, 1, 2},
                         {5400, -0.04, -0.16, -0.48, 250e3, -1e5, -1e5, -4e5, 0.35, 5, 4, 4, 0.2, 2, 3},
                         {5400, -0.04, -0.16, -0.47, 240e3, -1e5, -1e5, -4e5, 0.35, 5, 4, 4, 0.2, 2, 3}});
  const Curve c = test_curve(s, 5000, "s.csv");
  ASSERT_EQ(c.size(), 3u);  // from cycle 5000; the repeated cycle 5400 keeps its last row
  EXPECT_DOUBLE_EQ(c.dev_strain_pct[2], 4.0);
  EXPECT_NEAR(c.axial_strain_pct[2], 6.0, 1e-12);
  EXPECT_NEAR(c.vol_strain_pct[2], 3.0, 1e-12);  // dilation positive
  EXPECT_DOUBLE_EQ(c.q_kPa[2], 240);
  EXPECT_DOUBLE_EQ(c.sz_kPa[1], 300);
  const Peak p = peak_of(c, c.q_kPa, c.dev_strain_pct);
  EXPECT_DOUBLE_EQ(p.value, 240);
  EXPECT_EQ(p.cycle, 5400);
  // q = 2 + 49.33 x exactly through (0, 2), (3, 150): slope over x ≤ 3.5 (two points).
  EXPECT_NEAR(initial_slope(c.axial_strain_pct, c.q_kPa, 3.5), 148.0 / 3.0, 1e-9);
  EXPECT_THROW(test_curve(s, 5100, "s.csv"), std::runtime_error);
  const Stat st = stat_of({1, 2, 6});
  EXPECT_DOUBLE_EQ(st.mean, 3);
  EXPECT_DOUBLE_EQ(st.min, 1);
  EXPECT_DOUBLE_EQ(st.max, 6);
  const Curve m = mean_curve({&c, &c});
  EXPECT_DOUBLE_EQ(m.q_kPa[1], c.q_kPa[1]);
}

}  // namespace
}  // namespace asbal::validation
