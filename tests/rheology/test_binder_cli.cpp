// The binder subcommands of the asbal program, run as a user would (needs the asbal_cli target built).
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

struct Run {
  int rc;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fmt_dir(int pid, const char* test, int n) {
  return "asbal_binder_cli_" + std::to_string(pid) + "_" + test + "_" + std::to_string(n);
}

// A scratch directory of this process and test.
fs::path scratch(const char* what) {
  const fs::path d = fs::path(testing::TempDir()) /
                     fmt_dir(::getpid(), testing::UnitTest::GetInstance()->current_test_info()->name(), 0) / what;
  fs::create_directories(d.parent_path());
  return d;
}

struct RemoveOnExit {
  fs::path dir;
  ~RemoveOnExit() { fs::remove_all(dir); }
};

Run asbal(const std::string& args) {
  EXPECT_TRUE(fs::exists(ASBAL_CLI)) << ASBAL_CLI << " not built: build the asbal_cli target first";
  // Per process and test: ctest runs tests in parallel, and other checkouts may run this suite too.
  static int calls = 0;
  const fs::path dir = fs::path(testing::TempDir()) /
                       fmt_dir(::getpid(), testing::UnitTest::GetInstance()->current_test_info()->name(), ++calls);
  fs::create_directories(dir);
  const std::string cmd = std::string(ASBAL_CLI) + " " + args + " >" + (dir / "out").string() + " 2>" +
                          (dir / "err").string();
  const int status = std::system(cmd.c_str());
  Run r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
  fs::remove_all(dir);
  return r;
}

const std::string kData = std::string(ASBAL_SOURCE_DIR) + "/data/aab1_frequency_sweep.csv";

// Burgers E* from the ODE coefficients (docs/model.md §2.2), independent of the library.
std::complex<double> burgers(double E1, double eta1, double E2, double eta2, double w) {
  const double p1 = eta1 / E1 + eta1 / E2 + eta2 / E2, p2 = eta1 * eta2 / (E1 * E2), q1 = eta1, q2 = eta1 * eta2 / E2;
  return std::complex<double>(-q2 * w * w, q1 * w) / std::complex<double>(1.0 - p2 * w * w, p1 * w);
}

TEST(BinderCli, BurgersJsonReproducesTheMeasuredModuli) {
  const auto r = asbal("rheology burgers --data " + kData + " --temperature 25 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double E1 = j.at("E1"), eta1 = j.at("eta1"), E2 = j.at("E2"), eta2 = j.at("eta2");
  // The exact2 fit matches E' and E'' at 10 and 5 Hz; the Burgers element has the same E*.
  // Data: 16286 psi, 21.3° and 13129 psi, 23.3°, ×3 ×6894.757 (1e-9 relative).
  const double G[2] = {16286, 13129}, d[2] = {21.3, 23.3}, f[2] = {10, 5};
  for (int k = 0; k < 2; ++k) {
    const double E = 3.0 * G[k] * 6894.757, ph = d[k] * std::numbers::pi / 180.0;
    const auto e = burgers(E1, eta1, E2, eta2, 2.0 * std::numbers::pi * f[k]);
    EXPECT_NEAR(e.real() / (E * std::cos(ph)), 1.0, 1e-9) << f[k];
    EXPECT_NEAR(e.imag() / (E * std::sin(ph)), 1.0, 1e-9) << f[k];
  }
  EXPECT_EQ(j.at("convention"), "strength");
  EXPECT_NEAR(E1 / 4.36e8, 1.0, 0.01);  // half of Table 4.2's 8.7e8

  const auto p = asbal("rheology burgers --data " + kData + " --temperature 25 --convention pace --json");
  ASSERT_EQ(p.rc, 0) << p.err;
  const auto jp = nlohmann::json::parse(p.out);
  EXPECT_NEAR(jp.at("E1").get<double>() / 8.7e8, 1.0, 0.02);  // Table 4.2, 25 °C (2 %)
  EXPECT_NEAR(jp.at("eta2").get<double>() / (2.0 * eta2), 1.0, 1e-12);
}

TEST(BinderCli, BurgersAtAnUnmeasuredTemperatureFromTheMasterCurve) {
  // 20 °C has no isotherm: the CA curve fitted to all four, shifted to 20 °C. Its E1 must fall
  // between the measured isotherms' (strength convention, exact2): 4.36e8 at 25 °C, 7.68e8 at 15 °C.
  const auto r = asbal("rheology burgers --data " + kData + " --temperature 20 --master-curve ca --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("E1").get<double>(), 4.36e8);
  EXPECT_LT(j.at("E1").get<double>(), 7.68e8);
  EXPECT_THAT(j.at("source").get<std::string>(), HasSubstr("master curve"));
}

TEST(BinderCli, BurgersConvertsGivenTwoMaxwellConstants) {
  // Appendix G's 25 °C E, V → the dissertation's printed values 8.72e8, 1.27e8, 1.04e9, 2.90e7 (0.5 %).
  const auto r = asbal("rheology burgers --two-maxwell 428.2e6 120.6e6 443.7e6 6.42e6 --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("E1").get<double>() / 8.72e8, 1.0, 5e-3);
  EXPECT_NEAR(j.at("eta1").get<double>() / 1.27e8, 1.0, 5e-3);
  EXPECT_NEAR(j.at("E2").get<double>() / 1.04e9, 1.0, 5e-3);
  EXPECT_NEAR(j.at("eta2").get<double>() / 2.90e7, 1.0, 5e-3);
}

TEST(BinderCli, BadInputExitsNonZeroWithFileAndLine) {
  const fs::path bad = scratch("bad_sweep.csv");
  const RemoveOnExit cleanup{bad.parent_path()};
  std::ofstream(bad) << "temperature_C,frequency_Hz,G_star_psi,phase_deg\n25,10,16286,21.3\n25,5,oops,23.3\n";
  const auto r = asbal("rheology burgers --data " + bad.string() + " --json");
  EXPECT_NE(r.rc, 0);
  EXPECT_THAT(r.err, HasSubstr("asbal: error: " + bad.string() + ":3: column G_star_psi: expected a number"));
  const auto missing = asbal("rheology prony --data /nonexistent.csv");
  EXPECT_NE(missing.rc, 0);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent.csv: cannot open"));
  const auto no_iso = asbal("rheology burgers --data " + kData + " --temperature 45");
  EXPECT_NE(no_iso.rc, 0);
  EXPECT_THAT(no_iso.err, HasSubstr("no isotherm at 45"));
  const auto terms = asbal("rheology prony --terms 3");
  EXPECT_NE(terms.rc, 0);
  EXPECT_THAT(terms.err, HasSubstr("use --method lsq"));
  EXPECT_NE(asbal("rheology prony --method newton").rc, 0);
  EXPECT_NE(asbal("rheology mastercurve --v 0.2").rc, 0);  // --v belongs to --model cam
}

TEST(BinderCli, ShiftAndMasterCurveJson) {
  const auto s = asbal("rheology shift -T 5 15 25 35 --json");
  ASSERT_EQ(s.rc, 0) << s.err;
  const auto js = nlohmann::json::parse(s.out);
  const double table41[4] = {2.50, 1.15, 0.0, -0.98};  // Table 4.1 to the printed digits (±0.005)
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(js["shifts"][i]["log_shift"].get<double>(), table41[i], 0.005);

  const auto m = asbal("rheology mastercurve -T 25 -f 10 --json");
  ASSERT_EQ(m.rc, 0) << m.err;
  const auto jm = nlohmann::json::parse(m.out);
  EXPECT_NEAR(jm["points"][0]["G_star_Pa"].get<double>(), 2.697857e8, 1e3);  // hand value, see master-curve test
  EXPECT_NEAR(jm["points"][0]["phase_deg"].get<double>(), 16.6336, 1e-4);

  const auto f = asbal("rheology mastercurve --fit --data " + kData + " --json");
  ASSERT_EQ(f.rc, 0) << f.err;
  const auto jf = nlohmann::json::parse(f.out);
  EXPECT_LT(jf["fitted_misfit"]["rms_log10_G"].get<double>(), jf["given_misfit"]["rms_log10_G"].get<double>() / 4);
}

TEST(BinderCli, TablesWritesItsFilesAndReportsTheDiscrepancies) {
  const fs::path dir = scratch("tables_out");
  const RemoveOnExit cleanup{dir.parent_path()};
  fs::remove_all(dir);
  const auto r = asbal("rheology tables --data " + kData + " --out " + dir.string());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Table 4.1"));
  EXPECT_THAT(r.out, HasSubstr("66.65 MPa"));
  EXPECT_THAT(r.out, HasSubstr("do not"));
  for (const char* name : {"table_4_1.csv", "table_4_2.csv", "appendix_g_fit.csv", "rheology_tables.md"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_FALSE(fs::exists(dir / "rheology_tables.json.tmp"));
  const auto j = nlohmann::json::parse(slurp(dir / "rheology_tables.json"));
  const auto& rows = j["table_4_1"]["rows"];
  EXPECT_NEAR(rows[0]["log_a_rel_25C"].get<double>(), 2.50, 0.005);
  EXPECT_NEAR(rows[3]["log_a_rel_25C"].get<double>(), -0.98, 0.005);
  bool found = false;
  for (const auto& row : j["table_4_2"])
    if (row["temperature_C"] == 25.0 && row["source"] == "asbal_appendix_g_pace") {
      found = true;
      EXPECT_NEAR(row["burgers"]["E1_Pa"].get<double>() / 8.72e8, 1.0, 5e-3);  // the dissertation's printed values
    }
  EXPECT_TRUE(found);
  EXPECT_THAT(slurp(dir / "table_4_1.csv"), HasSubstr("temperature_C,law,log_a_rel_Td,log_a_rel_25C,printed_rel_25C\n5,WLF,"));
}

}  // namespace
