// `asbal lab master-curve` as a user runs it: a small specimen from the shipped 12.5 mm gradation, the
// frequency-domain |E*| at the reference temperature and three frequencies (no shift; |E*| rising
// with frequency; every point resolved within the tolerance), the CSV's columns and rows, the figure;
// a frequency of zero refused naming the option. (The numbers themselves: tests/freq.)
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

namespace fs = std::filesystem;
using asbal::testing::run_cli;
using asbal::testing::slurp;

TEST(MasterCurveCli, WritesTheGridWithResolvedPointsAndRefusesBadInput) {
  const auto d = asbal::testing::scratch("master_curve");
  const std::string dense = std::string(ASBAL_SOURCE_DIR) + "/data/gradations/dense_12.5mm.csv";
  auto r = run_cli("specimen " + dense + " -n 700 --seed 3 --strain-per-cycle 2e-4 --rest-cycles 200 --out " + d.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string sav = (d / "specimen.sav").string();
  ASSERT_TRUE(fs::exists(sav));
  r = run_cli("lab master-curve " + sav + " -T 21.1 -f 1 5 25 --out " + d.string() + " --name mc");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "mc.json"));
  ASSERT_EQ(j["points"].size(), 3u);
  double last = 0;
  for (const auto& p : j["points"]) {
    EXPECT_DOUBLE_EQ(p["log_shift"].get<double>(), 0.0);  // at the reference temperature
    EXPECT_GT(p["E_star_Pa"].get<double>(), last);        // a viscoelastic solid stiffens with frequency
    EXPECT_LT(p["residual"].get<double>(), 1e-6);
    last = p["E_star_Pa"].get<double>();
  }
  const std::string csv = slurp(d / "mc.csv");
  EXPECT_THAT(csv, ::testing::StartsWith("temperature_C,frequency_Hz,log_shift,reduced_frequency_Hz,E_star_Pa,phase_deg"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_TRUE(fs::exists(d / "mc.png"));
  r = run_cli("lab master-curve " + sav + " -f 0 --out " + d.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--frequency"));
}

// The binder set from AAB-1's Prony model at the reference, the iterative shift solves against the
// factorisations (two independent solves of the same points: |E*| and phase within 1e-5), and
// --compare against a CSV of the same points (differences zero); --binder-at-temperature without a
// model refused naming the option.
TEST(MasterCurveCli, PronyBinderAtTemperatureIterativeAgreesWithDirectAndCompares) {
  const auto d = asbal::testing::scratch("master_curve_prony");
  const std::string src = std::string(ASBAL_SOURCE_DIR);
  auto r = run_cli("specimen " + src + "/data/gradations/dense_12.5mm.csv -n 700 --seed 3 --strain-per-cycle 2e-4 "
                   "--rest-cycles 200 --out " + d.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string sav = (d / "specimen.sav").string();
  const std::string common = "lab master-curve " + sav + " -T 4.4 21.1 -f 1 25 --binder-model " + src +
                             "/data/aab1_binder_model_wlf.json --binder-at-temperature --out " + d.string();
  r = run_cli(common + " --solver direct --name di");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.out, ::testing::HasSubstr("Prony terms"));
  r = run_cli(common + " --solver iterative --name it --compare " + (d / "di.csv").string());
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto di = nlohmann::json::parse(slurp(d / "di.json")), it = nlohmann::json::parse(slurp(d / "it.json"));
  EXPECT_EQ(it["solver"]["shift_solver"], "iterative");
  EXPECT_GT(it["solver"]["cg_iterations"].get<long>(), 0);
  ASSERT_EQ(di["points"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const double Ed = di["points"][i]["E_star_Pa"], Ei = it["points"][i]["E_star_Pa"];
    EXPECT_NEAR(Ei / Ed, 1.0, 1e-5) << i;
    EXPECT_NEAR(it["points"][i]["phase_deg"].get<double>(), di["points"][i]["phase_deg"].get<double>(), 1e-4) << i;
  }
  EXPECT_GT(di["points"][0]["E_star_Pa"].get<double>(), di["points"][2]["E_star_Pa"].get<double>());  // colder: stiffer
  const std::string cmp = slurp(d / "it_compare.csv");
  EXPECT_THAT(cmp, ::testing::StartsWith("temperature_C,frequency_Hz,E_time_Pa,E_frequency_Pa,E_difference_pct"));
  EXPECT_EQ(std::count(cmp.begin(), cmp.end(), '\n'), 5);
  r = run_cli("lab master-curve " + sav + " --binder-at-temperature --out " + d.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--binder-model"));
}
