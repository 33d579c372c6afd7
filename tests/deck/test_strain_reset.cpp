// ZERO STRAIN: the test's strains count from it, the CSV marks it (zero_cycle), post starts there;
// the signed deviatoric stress column; the units beside the CSV (NAME.csv.json).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "deck/csv_writer.hpp"
#include "deck/post.hpp"
#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

RunSummary run_text(const std::string& text, const std::string& dir) { return testing::run_deck_text(text, dir, "z"); }

TEST(DeckStrainReset, ZeroStrainStartsTheTestAndPostFromIt) {
  std::string dir = scratch_dir("zero");
  // compaction (20 cycles), ZERO STRAIN (line 14), then an axial test of 30 cycles at ed33 = -1e-2 /s
  run_text(small_deck_head() + "C 20\nZERO STRAIN\nGRID 0 0 -1E-2 0 0 0\nSERIES 10\nC 30\nSTOP\n", dir);
  Series s = read_csv_series(dir + "/z.csv");
  const auto& cycle = s.at("cycle", "z.csv");
  const auto& e33 = s.at("e33", "z.csv");
  const auto& zero = s.at("zero_cycle", "z.csv");
  const auto& line = s.at("deck_line", "z.csv");
  ASSERT_EQ(s.rows(), 5u);  // the ZERO STRAIN row, SERIES at 30, 40, 50, the end (50 again)
  EXPECT_EQ(cycle[0], 20);
  EXPECT_EQ(line[0], 14);
  EXPECT_EQ(e33[0], 0);     // zeroed
  EXPECT_EQ(zero[0], 20);
  EXPECT_EQ(zero[4], 20);
  const double dt = s.at("dt", "z.csv")[4];
  EXPECT_NEAR(e33[4], -1e-2 * 30 * dt, 1e-12 * 30 * dt);  // the test's strain only: Σ ė Δt over 30 cycles
  PostOptions o;
  EXPECT_EQ(post_rows(s, o, "z.csv").front(), 0u);  // from the ZERO STRAIN row on
  o.from_cycle = 40;
  EXPECT_EQ(post_rows(s, o, "z.csv").front(), 2u);
  // the signed deviatoric stress: s33 - (s11 + s22)/2, q its magnitude
  const auto& qs = s.at("qs", "z.csv");
  for (std::size_t i = 0; i < s.rows(); ++i) {
    const double want = s.at("s33", "z.csv")[i] - 0.5 * (s.at("s11", "z.csv")[i] + s.at("s22", "z.csv")[i]);
    EXPECT_NEAR(qs[i], want, 1e-9 * (std::abs(want) + 1));
    EXPECT_NEAR(std::abs(qs[i]), s.at("q", "z.csv")[i], 1e-9 * (s.at("q", "z.csv")[i] + 1));
  }
  EXPECT_FALSE(post_figures(dir + "/z.csv", {}).empty());
}

TEST(DeckStrainReset, UnitsTravelWithTheCsv) {
  std::string dir = scratch_dir("units");
  run_text(small_deck_head() + "C 2\nSTOP\n", dir);
  const auto j = nlohmann::json::parse(read_text(dir + "/z.csv.json"));
  EXPECT_EQ(j.at("path"), "z.csv");
  const auto& fields = j.at("schema").at("fields");
  ASSERT_EQ(fields.size(), csv_columns().size());
  std::string header;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k) header += ',';
    header += fields[k].at("name").get<std::string>();
    EXPECT_EQ(fields[k].at("unit").get<std::string>(), csv_columns()[k].unit);
  }
  EXPECT_EQ(read_text(dir + "/z.csv").substr(0, header.size() + 1), header + "\n");  // the CSV's own header
  EXPECT_EQ(fields[10].at("name"), "s11");
  EXPECT_EQ(fields[10].at("unit"), "Pa");
}

}  // namespace
}  // namespace asbal::deck
