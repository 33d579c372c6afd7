// The run's warnings. TIMESTEP: a Burgers binder given AS-GIVEN a hundred times stiffer than kn makes
// the 1995 step unsafe, and the run says so once with the numbers; TIMESTEP TOTAL takes the step from
// the binder (ten times shorter: sqrt(100)) and does not warn. A servo pinned at its clip: said once,
// with the stress still off its target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "deck/post.hpp"
#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;

std::string deck(const std::string& rule) {
  return "START 40 40 40 8 20 0\nstiff binder\nRAD 5 1\nGEN 12 1 1\nNO 2E8 1 1 2E10 2E5 2E4 2E2\n"
         "SH 1E8 1 1 2E6 2E5 2E4 2E2\nFRIC 0.5 1 1 0\nCOHE 0 1 1 1E5 0.4\nDAMP .5 .25 0 0\nDENS 1000 1\n"
         "FRAC 0.05\n" + rule + "GRID -2E-2 -2E-2 -2E-2 0 0 0\nC 20\nC 20\nSTOP\n";
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(DeckWarnings, UnsafeBinderWarnsOnceAndTotalRuleTakesItsStep) {
  const std::string dir = scratch_dir("timestep");
  const RunSummary kn = testing::run_deck_text(deck(""), dir, "kn");
  const std::string log = read_text(dir + "/kn.log");
  EXPECT_EQ(count(log, "warning: line 13: the binder's instantaneous stiffness 2e+10 is 100 times the step's "
                       "k_max 2e+08, so the step is 0.5 of its critical one (FRACTION 0.05), above the safe 0.144"),
            1u)
      << log;
  const RunSummary total = testing::run_deck_text(deck("TIMESTEP TOTAL\n"), dir, "total");
  EXPECT_EQ(count(read_text(dir + "/total.log"), "warning"), 0u);
  EXPECT_NEAR(total.final.time / kn.final.time, 0.1, 1e-12);  // 40 cycles each
}

// A 12-sphere cell asked for S11 = 0 at a rate clip far too small to get there: the warning names S11,
// the clip and the run of clipped cycles, and the error it reports is the last row's −s11.
TEST(DeckWarnings, ServoPinnedAtItsClipWarnsOnce) {
  const std::string dir = scratch_dir("servo");
  const std::string head = testing::small_deck_head() + "C 400\nGRID 0 0 0 0 0 0\nSERIES 100\n";
  testing::run_deck_text(head + "GAIN 5E-8 1E-6\nC 600 S11=0\nC 600 S11=0\nC 600 S11=0\nSTOP\n", dir, "pinned");
  const std::string log = read_text(dir + "/pinned.log");
  EXPECT_EQ(count(log, "servo has held"), 1u) << log;
  const std::string lead = "warning: line 18: the servo has held the rate for S11 at its clip (GAIN edmax 1e-06) for "
                           "the last ";
  const auto at = log.find(lead);
  ASSERT_NE(at, std::string::npos) << log;
  long run = 0;
  double error = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + at + lead.size(), "%ld cycles, so the stress is %lf", &run, &error), 2);
  EXPECT_GE(run, 1000);  // line 18 ends cycle 1600 of the servo's 1200
  EXPECT_LE(run, 1200);
  const Series pinned = read_csv_series(dir + "/pinned.csv");
  const auto& cycle = pinned.at("cycle", "pinned.csv");
  const auto row = std::find(cycle.begin(), cycle.end(), 1600.0) - cycle.begin();
  ASSERT_LT(row, static_cast<long>(cycle.size()));
  const double s11_at_1600 = pinned.at("s11", "pinned.csv")[static_cast<std::size_t>(row)];
  EXPECT_NEAR(error, -s11_at_1600, 1e-5 * std::abs(s11_at_1600));
  // the same servo within its clip does not warn
  testing::run_deck_text(head + "GAIN 5E-8 1E-1\nC 1800 S11=0\nSTOP\n", dir, "held");
  EXPECT_EQ(count(read_text(dir + "/held.log"), "warning"), 0u);
}

}  // namespace
}  // namespace asbal::deck
