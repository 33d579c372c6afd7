// The asbal program: `run` and `post` as a user calls them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

int sh(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(DeckCli, RunQuietPrintsNothingAndPostMakesFigures) {
  std::string dir = scratch_dir("quiet");
  write_text(dir + "/q.dat", small_deck_head() + "C 10\nPR G I S\nSTOP\n");
  ASSERT_EQ(sh(std::string(ASBAL_CLI) + " run " + dir + "/q.dat --out " + dir + "/o --quiet > " + dir +
               "/stdout.txt 2> " + dir + "/stderr.txt"),
            0)
      << read_text(dir + "/stderr.txt");
  EXPECT_EQ(read_text(dir + "/stdout.txt"), "");
  EXPECT_EQ(read_text(dir + "/stderr.txt"), "");
  EXPECT_TRUE(std::filesystem::exists(dir + "/o/q.csv"));
  ASSERT_EQ(sh(std::string(ASBAL_CLI) + " post " + dir + "/o/q.csv > " + dir + "/post.txt 2>&1"), 0)
      << read_text(dir + "/post.txt");
  EXPECT_TRUE(std::filesystem::exists(dir + "/o/q_q.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/o/q_contacts.svg"));
}

TEST(DeckCli, SummaryAndBadDeckError) {
  std::string dir = scratch_dir("summary");
  write_text(dir + "/s.dat", small_deck_head() + "C 10\nSTOP\n");
  ASSERT_EQ(sh(std::string(ASBAL_CLI) + " run " + dir + "/s.dat --out " + dir + " > " + dir + "/out.txt 2>&1"), 0);
  std::string out = read_text(dir + "/out.txt");
  EXPECT_NE(out.find("cycle 10"), std::string::npos) << out;
  EXPECT_NE(out.find("VMA"), std::string::npos) << out;
  EXPECT_NE(out.find("coordination number"), std::string::npos) << out;
  EXPECT_NE(out.find("s.csv"), std::string::npos) << out;

  write_text(dir + "/bad.dat", small_deck_head() + "C 10\nFRIG 1 1 1 0\n");
  EXPECT_EQ(sh(std::string(ASBAL_CLI) + " run " + dir + "/bad.dat --out " + dir + " > " + dir + "/bad.txt 2>&1"), 1);
  std::string bad = read_text(dir + "/bad.txt");
  EXPECT_NE(bad.find("asbal: error: " + dir + "/bad.dat:14: FRIG 1 1 1 0: unknown command 'FRIG'"), std::string::npos)
      << bad;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.csv"));  // nothing ran
}

}  // namespace
}  // namespace asbal::deck
