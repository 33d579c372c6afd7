// asbal rheology schedule | sweep, run as a program: files, columns, key numbers, errors, help.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using testing::HasSubstr;

namespace {

struct Result {
  int rc;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::vector<double>> read_csv(const fs::path& p, std::string& header) {
  std::ifstream in(p);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

struct Cli : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    ASSERT_TRUE(fs::exists(ASBAL_CLI)) << "build the asbal program first: " << ASBAL_CLI;
    dir = fs::temp_directory_path() /
          fmt::format("asbal_test_cli_{}_{}", ::getpid(), testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  Result run(const std::string& args) const {
    const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string cmd = fmt::format("'{}' {} >'{}' 2>'{}'", ASBAL_CLI, args, out.string(), err.string());
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  std::string at(const std::string& name) const { return fmt::format("'{}'", (dir / name).string()); }
};

}  // namespace

TEST_F(Cli, ScheduleKelvinWritesCsvAndPlots) {
  const auto r = run("rheology schedule --set kelvin2 --dt 1 --out " + at("k2"));
  ASSERT_EQ(r.rc, 0) << r.err;
  std::string header;
  const auto rows = read_csv(dir / "k2.csv", header);
  EXPECT_EQ(header, "t_s,strain,rate_per_s,stress_Pa");
  EXPECT_EQ(rows.size(), 301u + 7u + 1u);  // the grid, the 7 inner boundaries twice, the rest row
  // At t = 60 s: E ε + λ ε̇ = 1e8·0.06 + 1e10·1e-3 = 1.6e7 Pa, then 6e6 Pa at rate 0 (10 significant digits).
  std::vector<std::vector<double>> at60;
  for (const auto& row : rows)
    if (row[0] == 60) at60.push_back(row);
  ASSERT_EQ(at60.size(), 2u);
  EXPECT_NEAR(at60[0][3], 1.6e7, 1e-3);
  EXPECT_NEAR(at60[1][3], 6e6, 1e-3);
  EXPECT_EQ(at60[1][2], 0);
  for (const char* ext : {".png", ".svg"}) EXPECT_GT(fs::file_size(dir / (std::string("k2") + ext)), 1000u) << ext;
}

TEST_F(Cli, ScheduleFigureWritesThreeSets) {
  const auto r = run("rheology schedule --figure 2.4 --dt 0.5 --no-plot --out " + at("fig"));
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const char* f : {"fig_maxwell1.csv", "fig_maxwell2.csv", "fig_maxwell3.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // Maxwell (1) at the end of loading: 1e6 (1 − e^(−6)) Pa, to the 10 digits written.
  std::string header;
  int found = 0;
  for (const auto& row : read_csv(dir / "fig_maxwell1.csv", header)) {
    if (row[0] == 60 && row[2] != 0) {
      EXPECT_NEAR(row[3], 1e6 * (1 - std::exp(-6.0)), 1e-3);
      ++found;
    }
  }
  EXPECT_EQ(found, 1);
}

TEST_F(Cli, ScheduleFromFileAndElementParameters) {
  std::ofstream(dir / "s.csv") << "t_start_s,t_end_s,rate_per_s\n0,10,0.001\n";
  const auto r = run("rheology schedule --element maxwell --E1 1e8 --eta1 1e9 --schedule " + at("s.csv") +
                     " --no-plot --out " + at("m"));
  ASSERT_EQ(r.rc, 0) << r.err;
  std::string header;
  const auto rows = read_csv(dir / "m.csv", header);
  // σ(10) = λ ε̇ (1 − e^(−1)) with λ = 1e9, ε̇ = 1e-3 (10 digits).
  EXPECT_NEAR(rows.back()[3], 1e6 * (1 - std::exp(-1.0)), 1e-3);
  EXPECT_FALSE(fs::exists(dir / "m.png"));
}

TEST_F(Cli, SweepJsonMatchesMaxwellModulus) {
  const auto r = run("rheology sweep --set maxwell --fmin 1 --fmax 100 --points 3 --json --no-plot --out " + at("s"));
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 3u);
  const auto& mid = j["rows"][1];  // 10 Hz
  const double w = 2 * std::numbers::pi * 10, wT = w * 1e-2, E = 1e9;
  EXPECT_NEAR(mid["f_Hz"].get<double>(), 10, 1e-12);
  EXPECT_NEAR(mid["storage_Pa"].get<double>(), E * wT * wT / (1 + wT * wT), 1e-6 * E);
  EXPECT_NEAR(mid["loss_Pa"].get<double>(), E * wT / (1 + wT * wT), 1e-6 * E);
  EXPECT_NEAR(mid["phase_deg"].get<double>(), std::atan2(1, wT) * 180 / std::numbers::pi, 1e-9);
  std::string header;
  EXPECT_EQ(read_csv(dir / "s.csv", header).size(), 3u);
  EXPECT_EQ(header, "f_Hz,omega_rad_s,storage_Pa,loss_Pa,abs_Pa,phase_deg");
}

TEST_F(Cli, ErrorsNameTheProblem) {
  std::ofstream(dir / "bad.csv") << "t_start_s,t_end_s,rate_per_s\n0,10,1\n12,20,0\n";
  auto r = run("rheology schedule --set maxwell1 --no-plot --out " + at("x") + " --schedule " + at("bad.csv"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("bad.csv:3: stage starts at t = 12 s"));
  r = run("rheology schedule --element burgers --E1 1e9 --eta1 1e7 --no-plot --out " + at("x"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_THAT(r.err, HasSubstr("asbal: error: Burgers element: E2 must be positive"));
}

TEST_F(Cli, HelpDescribesEveryOption) {
  const auto s = run("rheology schedule --help"), w = run("rheology sweep --help");
  EXPECT_EQ(s.rc, 0);
  for (const char* opt : {"--set", "--figure", "--element", "--E1", "--eta1", "--E2", "--eta2", "--schedule", "--dt",
                          "--sigma0", "--method", "--out", "--no-plot"})
    EXPECT_THAT(s.out, HasSubstr(opt));
  EXPECT_THAT(s.out, HasSubstr("Sample interval"));
  for (const char* opt : {"--fmin", "--fmax", "--points", "--json"}) EXPECT_THAT(w.out, HasSubstr(opt));
}
