// `asbal rheology mastercurve --fit` and `binder-model` on a binder that is not AAB-1: a synthetic
// sweep made from a CAM curve and WLF constants of its own; the fit recovers them.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

using asbal::testing::slurp;
fs::path dir() { return asbal::testing::scratch("model_cli"); }
asbal::testing::Run cli(const std::string& args) { return asbal::testing::run_cli(args, "model_cli"); }

// CAM |G*| = Gg [1 + (wc/w)^v]^(-w/v), δ = 90 w / [1 + (w/wc)^v] at reduced ω = 2π f a(T), WLF about 20 °C
// with C1 = 14.5, C2 = 131 °C: the constants the fit must give back.
fs::path synthetic_sweep() {
  const fs::path p = dir() / "binder_b.csv";
  std::ofstream out(p);
  out << "# synthetic binder B\ntemperature_C,frequency_Hz,G_star_Pa,phase_deg\n";
  const double Gg = 1e9, wc = 3.0, v = 0.2, w = 0.85;
  for (double T : {-10.0, 5.0, 20.0, 35.0, 50.0})
    for (double f : {25.0, 10.0, 5.0, 1.0, 0.5, 0.1}) {
      const double la = -14.5 * (T - 20) / (131 + T - 20);
      const double om = 2 * std::numbers::pi * f * std::pow(10.0, la);
      const double G = Gg * std::pow(1 + std::pow(wc / om, v), -w / v);
      const double d = 90 * w / (1 + std::pow(om / wc, v));
      char line[128];
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", T, f, G, d);
      out << line;
    }
  return p;
}
}  // namespace

TEST(BinderModelCli, MastercurveFitRecoversTheWlfConstantsOfAnotherBinder) {
  const auto data = synthetic_sweep();
  const auto r = cli("rheology mastercurve --fit --model cam --free-shifts --fit-wlf --reference 20 -T 20 --data " +
                       data.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["fitted_wlf"]["C1"].get<double>(), 14.5, 14.5 * 0.01);
  EXPECT_NEAR(j["fitted_wlf"]["C2_C"].get<double>(), 131.0, 131.0 * 0.01);
  EXPECT_NEAR(j["fitted"]["Gg_Pa"].get<double>(), 1e9, 1e9 * 0.01);
}

TEST(BinderModelCli, OtherDataWithoutAShiftLawIsRefusedNamingTheFile) {
  const auto data = synthetic_sweep();
  const auto r = cli("rheology mastercurve --fit --data " + data.string());
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr(data.string() + ": give the binder's shift law"));
  const auto b = cli("rheology binder-model --data " + data.string());
  EXPECT_NE(b.rc, 0);
  EXPECT_THAT(b.err, HasSubstr("AAB-1's law is the default only for AAB-1's data"));
}

TEST(BinderModelCli, BinderModelFileFromAnotherBinderReproducesItsSweepAndReadsBack) {
  const auto data = synthetic_sweep();
  const auto out = dir() / "b.json";
  const auto r = cli("rheology binder-model --reference 20 --fit-shift wlf --data " + data.string() + " -o " +
                       out.string() + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["shift"]["C1"].get<double>(), 14.5, 14.5 * 0.02);
  for (const auto& m : j["misfit"]) {
    EXPECT_LT(m["rms_rel_E"].get<double>(), 0.02) << m.dump();
    EXPECT_LT(m["rms_phase_deg"].get<double>(), 0.5) << m.dump();
  }
  EXPECT_EQ(nlohmann::json::parse(slurp(out))["prony"], j["prony"]);
  fs::remove_all(dir());
}
