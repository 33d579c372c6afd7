// TIMESTEP in a deck: a Burgers binder given AS-GIVEN a hundred times stiffer than kn makes the 1995
// step unsafe, and the run says so once with the numbers; TIMESTEP TOTAL takes the step from the
// binder (ten times shorter: sqrt(100)) and does not warn.
#include <gtest/gtest.h>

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

TEST(DeckTimestep, UnsafeBinderWarnsOnceAndTotalRuleTakesItsStep) {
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

}  // namespace
}  // namespace asbal::deck
