// `asbal specimen` as a user runs it: a specimen from the shipped 12.5 mm gradation, its summary, and a
// deck that continues from the saved state; bad input is refused naming the file and line or the option.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using asbal::testing::run_cli;
using asbal::testing::slurp;

fs::path dir() { return asbal::testing::scratch("specimen"); }
const std::string kDense = std::string(ASBAL_SOURCE_DIR) + "/data/gradations/dense_12.5mm.csv";
}  // namespace

TEST(SpecimenCli, BuildsSavesAndADeckRestartsFromIt) {
  const auto d = dir();
  const auto r = run_cli("specimen " + kDense + " -n 700 --seed 3 --strain-per-cycle 2e-4 --rest-cycles 200 --out " + d.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "specimen.json"));
  EXPECT_NEAR(j["specimen"]["Va_pct"].get<double>(), 4.0, 0.2);
  EXPECT_NEAR(j["design"]["VMA_pct"].get<double>(), 14.4802, 1e-3);
  EXPECT_NEAR(j["specimen"]["particles"].get<double>(), 700, 7);
  {
    std::ofstream deck(d / "go.dat");
    deck << "RESTART specimen.sav\nCYCLE 10\nPRINT G I S\nSTOP\n";
  }
  const auto run = run_cli("run " + (d / "go.dat").string() + " --quiet --out " + d.string());
  ASSERT_EQ(run.rc, 0) << run.err;
  const auto csv = slurp(d / "go.csv");
  EXPECT_THAT(csv, HasSubstr("cycle,time"));
  fs::remove_all(d);
}

TEST(SpecimenCli, BadInputNamesTheFileLineOrOption) {
  const auto d = dir();
  {
    std::ofstream g(d / "bad.csv");
    g << "sieve_mm,percent_passing\n19,100\n12.5,101\n";
  }
  auto r = run_cli("specimen " + (d / "bad.csv").string() + " --out " + d.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr((d / "bad.csv").string() + ":3: percent passing 101 at 12.5 mm: expected a value in 0-100"));
  r = run_cli("specimen " + kDense + " --binder-content 20 --out " + d.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("binder content Pb (% of mix) = 20: expected a value in (0, 15]"));
  r = run_cli("specimen " + kDense + " --rest-stress 1e5 --out " + d.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--rest-stress requires --skeleton"));
  EXPECT_FALSE(fs::exists(d / "specimen.sav"));
  fs::remove_all(d);
}
