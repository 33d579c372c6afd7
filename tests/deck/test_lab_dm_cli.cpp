// `asbal lab dynamic-modulus` with a binder model on a small specimen: the schedule's CSV (the
// master-curve command's columns first), the inertia check in its JSON; bad input refused naming the
// option before anything is written.
#include <cmath>
#include <filesystem>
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
}  // namespace

TEST(LabDynamicModulusCli, TwoTemperaturesWithTheInertiaCheckAndBadInput) {
  const auto d = asbal::testing::scratch("lab_dm");
  const std::string spec = asbal::testing::small_specimen(d);
  ASSERT_FALSE(spec.empty());
  asbal::testing::Run r;
  const std::string wlf = kSrc + "/data/aab1_binder_model_wlf.json";
  const std::string common = " --out " + d.string() + " --cycles 2 --fit-cycles 1 --inertia-check-cycles 2 -f 10";
  r = run_cli("lab dynamic-modulus " + spec + " --binder-model " + kSrc + "/data/aab1_binder_model.json -T -10" + common);
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--temperature -10 C: outside the shift law"));
  r = run_cli("lab dynamic-modulus " + spec + " --binder-model " + wlf + " -T 20 --out " + d.string() + " -f 0");
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--frequency 0 Hz"));
  r = run_cli("lab dynamic-modulus " + spec + " --binder-model " + wlf + " -T 20 --amplitude 0.01" + common);
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("--amplitude 0.01"));
  EXPECT_FALSE(fs::exists(d / "dynamic_modulus.csv"));
  r = run_cli("lab dynamic-modulus " + spec + " --binder-model " + wlf + " -T 4.4,37.8" + common);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto csv = slurp(d / "dynamic_modulus.csv");
  EXPECT_THAT(csv, HasSubstr("temperature_C,frequency_Hz,E_star_Pa,phase_deg,"));
  const auto j = nlohmann::json::parse(slurp(d / "dynamic_modulus.json"));
  ASSERT_EQ(j["points"].size(), 2u);
  // one check a temperature, more where a check above 1 % doubled the steps a period (at most 2 times)
  const auto& checks = j["inertia_checks"];
  ASSERT_GE(checks.size(), 2u);
  ASSERT_LE(checks.size(), 6u);
  EXPECT_EQ(checks.front()["temperature_C"].get<double>(), 4.4);
  EXPECT_EQ(checks.back()["temperature_C"].get<double>(), 37.8);
  for (std::size_t i = 1; i < checks.size(); ++i)
    if (checks[i]["temperature_C"] == checks[i - 1]["temperature_C"]) {
      EXPECT_GT(std::abs(checks[i - 1]["change"].get<double>()), 0.01);
      EXPECT_EQ(checks[i]["steps_per_period"].get<int>(), 2 * checks[i - 1]["steps_per_period"].get<int>());
    }
  // the binder softens with temperature: so does the mix
  EXPECT_GT(j["points"][0]["E_star_Pa"].get<double>(), j["points"][1]["E_star_Pa"].get<double>());
  EXPECT_LT(j["points"][0]["lateral_rms_Pa"].get<double>(), 0.02 * j["points"][0]["stress_amplitude_Pa"].get<double>());
  fs::remove_all(d);
}
