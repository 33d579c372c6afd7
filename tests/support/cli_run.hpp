// Running the asbal program from a test as a user would: a scratch directory of this process and test
// (removed at the end if the tests passed), and the program's exit status, standard output and
// standard error.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace asbal::testing {

// The scratch directories this process made, removed when its tests end if every one passed (kept
// after a failure, to be looked at).
class ScratchDirs : public ::testing::EmptyTestEventListener {
 public:
  static ScratchDirs& get() {
    static ScratchDirs* const dirs = [] {
      auto* d = new ScratchDirs;
      ::testing::UnitTest::GetInstance()->listeners().Append(d);  // (GoogleTest owns it from here)
      return d;
    }();
    return *dirs;
  }
  void add(const std::filesystem::path& d) { made_.push_back(d); }
  void OnTestProgramEnd(const ::testing::UnitTest& u) override {
    if (!u.Passed()) return;
    std::error_code e;  // (what cannot be removed stays)
    for (const auto& d : made_) std::filesystem::remove_all(d, e);
  }

 private:
  std::vector<std::filesystem::path> made_;
};

// <tmp>/asbal_<tag>_<pid>_<test>: per process and test, since ctest runs tests in parallel.
inline std::filesystem::path scratch(const std::string& tag) {
  const auto d = std::filesystem::path(::testing::TempDir()) /
                 ("asbal_" + tag + "_" + std::to_string(::getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  if (std::filesystem::create_directories(d)) ScratchDirs::get().add(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  int rc;
  std::string out, err;
};

// `asbal ARGS` (the build's program), its output captured in the scratch directory of `tag`.
inline Run run_cli(const std::string& args, const std::string& tag = "cli") {
  const auto d = scratch(tag);
  const std::string cmd = std::string(ASBAL_CLI) + " " + args + " >" + (d / "stdout").string() + " 2>" +
                          (d / "stderr").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(d / "stdout"), slurp(d / "stderr")};
}

// `asbal specimen` of the shipped 12.5 mm gradation, 700 spheres, compacted briskly, saved as
// DIR/s.sav: the lab commands' tests start from it. Returns the .sav path (empty on failure, with the
// program's error in a test failure).
inline std::string small_specimen(const std::filesystem::path& dir) {
  const Run r = run_cli("specimen " + std::string(ASBAL_SOURCE_DIR) +
                        "/data/gradations/dense_12.5mm.csv -n 700 --strain-per-cycle 2e-4 --rest-cycles 200 --out " +
                        dir.string() + " --name s");
  EXPECT_EQ(r.rc, 0) << r.err;
  return r.rc == 0 ? (dir / "s.sav").string() : std::string();
}

}  // namespace asbal::testing
