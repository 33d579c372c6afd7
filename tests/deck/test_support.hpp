// Helpers for the deck tests: scratch directories and running a deck held in a string.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "deck/interpreter.hpp"

namespace asbal::deck::testing {

inline std::string scratch_dir(const std::string& name) {
  auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("asbal_deck_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs `text` as dir/NAME.dat, its outputs in dir, quietly.
inline RunSummary run_deck_text(const std::string& text, const std::string& dir, const std::string& name) {
  write_text(dir + "/" + name + ".dat", text);
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  return run_deck_file(dir + "/" + name + ".dat", o);
}

// A 12-sphere deck (radius 5 in a 40 mm cube), the material of Example 1.
inline std::string small_deck_head() {
  return "START 40 40 40 8 20 0\nsmall test\nRAD 5 1\nGEN 12 1 1\n"
         "NO 2E8 1 1 2E6 2E5 2E4 2E2\nSH 1E8 1 1 2E6 2E5 2E4 2E2\nFRIC 0.5 1 1 0\n"
         "COHE 0 1 1 1E5 0.4\nDAMP .5 .25 0 0\nDENS 1000 1\nFRAC 0.05\nGRID -2E-2 -2E-2 -2E-2 0 0 0\n";
}

}  // namespace asbal::deck::testing
