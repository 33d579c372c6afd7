// `asbal lab flow-number` and `asbal lab creep` on a small specimen with the binder at 50 °C: the CSV's
// named columns and whole rows, the JSON summary with its units; bad input refused naming the option,
// and a file already written left as it was.
#include <filesystem>
#include <fstream>
#include <sstream>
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
const std::string kSrc = ASBAL_SOURCE_DIR;

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
}  // namespace

TEST(LabFlowNumberCli, PulsesAndCreepAt50CAndBadInput) {
  const auto d = asbal::testing::scratch("lab_fn");
  const std::string spec = asbal::testing::small_specimen(d);
  ASSERT_FALSE(spec.empty());
  asbal::testing::Run r;
  const std::string binder = " --binder-model " + kSrc + "/data/aab1_binder_model_wlf.json -T 50";
  const std::string out = " --out " + d.string();
  {
    std::ofstream f(d / "flow_number.csv");
    f << "an earlier result\n";
  }
  r = run_cli("lab flow-number " + spec + binder + out + " --deviator -1");
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--deviator -1: expected a finite stress >= 0 (Pa)"));
  r = run_cli("lab flow-number " + spec + binder + out + " --max-strain 0.6");
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--max-strain 0.6: expected a strain in (0, 0.5]"));
  r = run_cli("lab flow-number " + spec + binder + out + " --cycles 0");
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--cycles 0: expected 1 to 100000"));
  r = run_cli("lab flow-number " + spec + " --binder-model " + kSrc + "/data/aab1_binder_model.json -T 50" + out);
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--temperature 50 C: outside the shift law"));
  r = run_cli("lab creep " + spec + binder + out + " --duration 0");
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--duration 0 s: expected (0, 1e5] s"));
  EXPECT_EQ(slurp(d / "flow_number.csv"), "an earlier result\n");
  EXPECT_FALSE(fs::exists(d / "creep.csv"));

  r = run_cli("lab flow-number " + spec + binder + out + " --cycles 2 --steps-per-pulse 20 --deviator 100e3");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto csv = slurp(d / "flow_number.csv");
  EXPECT_THAT(csv, HasSubstr("cycle,time_s,permanent_strain,strain_rate_per_cycle,"));
  EXPECT_EQ(lines(csv), 3);  // header and two whole rows
  auto j = nlohmann::json::parse(slurp(d / "flow_number.json"));
  EXPECT_EQ(j["cycles"].get<int>(), 2);
  EXPECT_EQ(j["stop"].get<std::string>(), "cycles");
  EXPECT_EQ(j["steps_per_cycle"].get<int>(), 200);
  EXPECT_NEAR(j["dt_s"].get<double>(), 0.1 / 20, 1e-12);
  EXPECT_EQ(j["units"]["time_s"].get<std::string>(), "s");
  EXPECT_TRUE(fs::exists(d / "flow_number.png"));

  r = run_cli("lab creep " + spec + binder + out + " --stress 50e3 --duration 0.05 --samples-per-decade 4");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto c = slurp(d / "creep.csv");
  EXPECT_THAT(c, HasSubstr("t_s,axial_strain,lateral_strain,axial_stress_Pa,D_per_Pa\n"));
  j = nlohmann::json::parse(slurp(d / "creep.json"));
  EXPECT_GT(j["final_D_per_Pa"].get<double>(), 0);
  fs::remove_all(d);
}
