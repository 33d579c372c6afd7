// BOND in a deck: two bonded spheres pulled apart by the cell; the CSV counts the bridge intact, then
// softening or broken; a strength without TENSION ON is refused at its line.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "deck/post.hpp"
#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::scratch_dir;
using testing::write_text;

// Radius 10 spheres 0.1 apart along x (Lmin 0.4) with Example 1's binder, pulled at ed11 = 2e-2 /s.
std::string pulled(const std::string& bond) {
  return "START 100 100 100 8 2 0\ntwo bonded spheres\nRAD 10 1\nDENS 1000 1\nCREATE 40 50 50 1 1\n"
         "CREATE 60.1 50 50 1 1\nNO 2E8 1 1 2E6 2E5 2E4 2E2\nSH 1E8 1 1 2E6 2E5 2E4 2E2\nFRIC 0.5 1 1 0\n"
         "COHE 0 1 1 1E5 0.4\nDAMP .5 .25 0 1\nFRAC 0.05\nTENSION ON\n" +
         bond + "\nGRID 2E-2 0 0 0 0 0\nSERIES 1\nC 400\nSTOP\n";
}

RunSummary run_text(const std::string& text, const std::string& dir) { return testing::run_deck_text(text, dir, "b"); }

TEST(DeckBond, TheCsvCountsTheBridgeIntactThenBroken) {
  const std::string dir = scratch_dir("bond");
  run_text(pulled("BOND 100 0.05"), dir);
  Series s = read_csv_series(dir + "/b.csv");
  const auto& intact = s.at("bonds_intact", "b.csv");
  const auto& softening = s.at("bonds_softening", "b.csv");
  const auto& broken = s.at("bonds_broken", "b.csv");
  ASSERT_GT(s.rows(), 10u);
  EXPECT_EQ(intact.front(), 1);
  EXPECT_EQ(intact.back(), 0);
  bool passed_softening = false, passed_broken = false;
  for (std::size_t i = 0; i < s.rows(); ++i) {
    EXPECT_LE(intact[i] + softening[i] + broken[i], 1) << "row " << i;  // one bridge
    passed_softening = passed_softening || softening[i] == 1;
    passed_broken = passed_broken || broken[i] == 1;
    if (i > 0 && intact[i - 1] == 0) {
      EXPECT_EQ(intact[i], 0) << "row " << i;  // it never heals
    }
  }
  EXPECT_TRUE(passed_softening);
  EXPECT_TRUE(passed_broken);
  // the pair separates once the bridge is gone: the cell pulls it past Lmin
  const double tension_end = s.at("s11", "b.csv").back();
  EXPECT_EQ(tension_end, 0.0);
}

TEST(DeckBond, WithoutBondTheCountsAreZero) {
  const std::string dir = scratch_dir("nobond");
  run_text(pulled("BOND 0 0"), dir);
  Series s = read_csv_series(dir + "/b.csv");
  for (const char* c : {"bonds_intact", "bonds_softening", "bonds_broken"}) {
    const auto& v = s.at(c, "b.csv");
    EXPECT_EQ(*std::max_element(v.begin(), v.end()), 0) << c;
  }
}

TEST(DeckBond, AStrengthWithoutTensionIsRefusedAtItsLine) {
  const std::string dir = scratch_dir("bondtension");
  std::string deck = pulled("BOND 1E4 0.02");
  deck.replace(deck.find("TENSION ON\n"), 11, "");
  try {
    run_text(deck, dir);
    FAIL() << "ran";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("b.dat:13"), std::string::npos) << m;
    EXPECT_NE(m.find("TENSION ON"), std::string::npos) << m;
  }
  deck = pulled("BOND 1E4 0.02\nTENSION OFF");
  try {
    run_text(deck, dir);
    FAIL() << "ran";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("b.dat:15"), std::string::npos) << m;
    EXPECT_NE(m.find("TENSION OFF"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace asbal::deck
