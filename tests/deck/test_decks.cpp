// The dissertation's two decks (examples/) run to the end through the interpreter; the numbers
// checked are the dissertation's numbers that asbal reproduces exactly (docs/validation.md). About 2 s + 10 s in a release build;
// skipped under the sanitizers, where they take minutes (scripts/test.sh runs the release build too).
#include <gtest/gtest.h>

#include <cmath>

#include "deck/post.hpp"
#include "test_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define ASBAL_SLOW_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ASBAL_SLOW_BUILD 1
#endif
#endif

namespace asbal::deck {
namespace {

using testing::scratch_dir;

Series run_shipped(const std::string& deck_name, const std::string& dir) {
  RunOptions o;
  o.out_dir = dir;
  Deck d = parse_deck_file(std::string(ASBAL_SOURCE_DIR) + "/examples/" + deck_name + ".dat");
  Interpreter in(d, o);
  in.run();
  return read_csv_series(dir + "/" + deck_name + ".csv");
}

std::size_t row_at(const Series& s, double cycle) {
  const auto& c = s.at("cycle", "csv");
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i] == cycle) return i;
  ADD_FAILURE() << "no row at cycle " << cycle;
  return 0;
}

TEST(DeckShipped, Example1RunsToTheEnd) {
#ifdef ASBAL_SLOW_BUILD
  GTEST_SKIP() << "sanitizer build: the shipped decks are run by the release build's tests";
#endif
  Series s = run_shipped("example1_150", scratch_dir("ex1"));
  ASSERT_EQ(s.rows(), 86u);  // 85 PRINT rows and the end row
  EXPECT_EQ(s.at("cycle", "")[85], 18600);
  std::size_t r = row_at(s, 5000);  // after compaction: a 118.78 mm cube (§3.4.1.3), to the printed digits
  for (const char* l : {"lx", "ly", "lz"}) EXPECT_NEAR(s.at(l, "")[r], 118.78, 0.005) << l;
  EXPECT_NEAR(s.at("dt", "")[r], 1.4472e-2, 0.00005e-2);  // §3.4.1.4, to the printed digits
  // Table 3.1 deviatoric strain (%) = (2/3) of the imposed axial strain; 0.01 % because the table
  // rounds some values and truncates others ((2/3)·13400·dt·1e-3 = 12.928 % is printed 12.92)
  const std::pair<double, double> table31[] = {{8000, 2.89}, {11000, 5.79}, {13000, 7.72}, {18400, 12.92}};
  for (auto [cycle, percent] : table31) EXPECT_NEAR(-100 * s.at("ed", "")[row_at(s, cycle)], percent, 0.01) << cycle;
  // the servo holds S0 = -200 kPa during the test (within 1 %)
  EXPECT_NEAR(s.at("s0", "")[85], -2.0e5, 2e3);
}

TEST(DeckShipped, Example2RunsToTheEnd) {
#ifdef ASBAL_SLOW_BUILD
  GTEST_SKIP() << "sanitizer build: the shipped decks are run by the release build's tests";
#endif
  Series s = run_shipped("example2_512", scratch_dir("ex2"));
  ASSERT_EQ(s.rows(), 106u);  // 105 PRINT rows and the end row
  EXPECT_EQ(s.at("cycle", "")[105], 21000);
  std::size_t r = row_at(s, 5000);  // after compaction: 35.05 x 35.05 x 76.07 mm (§3.4.1.3)
  EXPECT_NEAR(s.at("lx", "")[r], 35.05, 0.005);
  EXPECT_NEAR(s.at("ly", "")[r], 35.05, 0.005);
  EXPECT_NEAR(s.at("lz", "")[r], 76.07, 0.005);
  EXPECT_NEAR(s.at("dt", "")[r], 3.5511e-3, 0.00005e-3);    // compaction stiffness kn = 2e8
  EXPECT_NEAR(s.at("dt", "")[105], 3.1762e-3, 0.00005e-3);  // test stiffness kn = 2.5e8
}

}  // namespace
}  // namespace asbal::deck
