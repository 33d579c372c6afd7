// Running decks: outputs, SAVE/RESTART bitwise continuation, refused state files, run-time errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "deck/csv_writer.hpp"
#include "deck/state_file.hpp"
#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

struct Ran {
  RunSummary summary;
  std::vector<std::uint8_t> state;  // the engine's bytes at the end
};

Ran run_text(const std::string& text, const std::string& dir, const std::string& name) {
  write_text(dir + "/" + name + ".dat", text);
  Deck d = parse_deck_file(dir + "/" + name + ".dat");
  RunOptions o;
  o.out_dir = dir;
  Interpreter in(d, o);
  Ran r;
  r.summary = in.run();
  r.state = in.engine()->serialize();
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

TEST(DeckRun, CsvHasTheFixedHeaderAndOneRowPerPrintPlusTheEnd) {
  std::string dir = scratch_dir("csv");
  Ran r = run_text(small_deck_head() + "C 20\nPR G I S\nC 20\nPR G\nSTOP\n", dir, "s");
  auto rows = lines_of(read_text(dir + "/s.csv"));
  ASSERT_EQ(rows.size(), 4u);  // header, 2 PRINT rows, the end row
  EXPECT_EQ(rows[0].rfind("cycle,time,lx,ly,lz,e11,e22,e33,ev,ed,s11,s22,s33,s12,s23,s31,s0,q,sp1,sp2,sp3,vma,"
                          "coord,n_type1,n_type2,sliding,ke,dt",
                          0),
            0u);
  EXPECT_EQ(rows[1].substr(0, 3), "20,");
  EXPECT_EQ(rows[2].substr(0, 3), "40,");
  EXPECT_EQ(rows[3].substr(0, 3), "40,");
  EXPECT_EQ(r.summary.csv_rows, 3);
  // lx after 40 cycles of ed11 = -2e-2: 40 * (1 - 2e-2 dt)^40, dt from the row (compounding, docs/model.md §5)
  const auto& m = r.summary.final;
  EXPECT_NEAR(m.lx, 40 * std::pow(1 - 2e-2 * m.dt, 40), 1e-9 * 40);
  EXPECT_EQ(m.cycle, 40);
  // .out has the blocks
  std::string out = read_text(dir + "/s.out");
  EXPECT_NE(out.find(" GRID"), std::string::npos);
  EXPECT_NE(out.find(" INFO"), std::string::npos);
  EXPECT_NE(out.find(" STRESS"), std::string::npos);
  EXPECT_NE(read_text(dir + "/s.log").find("C 20"), std::string::npos);
}

TEST(DeckRun, SaveRestartContinuesBitwise) {
  std::string dir = scratch_dir("restart");
  // uninterrupted: 60 cycles; interrupted: save at 30, restart, 30 more
  Ran whole = run_text(small_deck_head() + "C 30\nC 30 S0=-1E3\nSTOP\n", dir, "whole");
  Ran first = run_text(small_deck_head() + "GAIN 5E-8 3E-3\nC 30\nSAVE half.sav\nSTOP\n", dir, "first");
  Ran whole2 = run_text(small_deck_head() + "GAIN 5E-8 3E-3\nC 30\nC 30 S0=-1E3\nSTOP\n", dir, "whole2");
  Ran second = run_text("RESTART half.sav\nC 30 S0=-1E3\nSTOP\n", dir, "second");
  EXPECT_EQ(second.summary.final.cycle, 60);
  EXPECT_EQ(whole2.summary.final.cycle, 60);
  EXPECT_TRUE(second.state == whole2.state) << "restarted run differs from the uninterrupted run";
  EXPECT_FALSE(whole.state == whole2.state);  // GAIN matters: the comparison can fail
}

TEST(DeckRun, StateFileRefusesTruncatedCorruptedAndWrongVersion) {
  SavedState s{{1, 2, 3, 4, 5, 6, 7, 8, 9}, "{}"};
  auto bytes = encode_state(s);
  SavedState back = decode_state(bytes, "f.sav");
  EXPECT_EQ(back.engine, s.engine);
  EXPECT_EQ(back.settings, "{}");
  auto message = [](const std::vector<std::uint8_t>& b) {
    try {
      decode_state(b, "f.sav");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  auto truncated = bytes;
  truncated.resize(bytes.size() - 3);
  EXPECT_NE(message(truncated).find("f.sav: not a usable asbal state file: truncated"), std::string::npos);
  auto corrupted = bytes;
  corrupted[40] ^= 0x10;
  EXPECT_NE(message(corrupted).find("checksum mismatch"), std::string::npos);
  auto version = bytes;
  version[8] = 7;
  EXPECT_NE(message(version).find("format version 7, this program reads version 1"), std::string::npos);
  auto other = bytes;
  other[0] = 'X';
  EXPECT_NE(message(other).find("does not begin with"), std::string::npos);
  EXPECT_NE(message({}).find("does not begin with"), std::string::npos);
  auto header_only = bytes;
  header_only.resize(20);
  EXPECT_NE(message(header_only).find("truncated header"), std::string::npos);
}

TEST(DeckRun, RestartOfACorruptedFileNamesDeckLineAndFile) {
  std::string dir = scratch_dir("badrestart");
  run_text(small_deck_head() + "C 5\nSAVE a.sav\nSTOP\n", dir, "a");
  auto bytes = read_text(dir + "/a.sav");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  write_text(dir + "/a.sav", bytes);
  try {
    run_text("* restart\nRESTART a.sav\nC 5\n", dir, "b");
    FAIL() << "corrupted file accepted";
  } catch (const std::runtime_error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("b.dat:2: RESTART a.sav: "), std::string::npos) << m;
    EXPECT_NE(m.find("checksum mismatch"), std::string::npos) << m;
  }
  EXPECT_NE(read_text(dir + "/b.log").find("checksum mismatch"), std::string::npos);
}

TEST(DeckRun, RunTimeErrorKeepsWhatWasWritten) {
  std::string dir = scratch_dir("runtime");
  // FIX of particle 15 of 12: the parser only knows the capacity (20)
  EXPECT_THROW(run_text(small_deck_head() + "C 5\nPR G\nFIX 1 1 1 0 0 0 15\nC 5\n", dir, "e"), std::runtime_error);
  auto rows = lines_of(read_text(dir + "/e.csv"));
  EXPECT_EQ(rows.size(), 2u);  // header and the PRINT row survive
  EXPECT_NE(read_text(dir + "/e.log").find("e.dat:15: FIX 1 1 1 0 0 0 15: particle address 15 does not exist"),
            std::string::npos);
}

TEST(DeckRun, PlotPagesArePostScriptSvgAndPng) {
  std::string dir = scratch_dir("plot");
  Ran r = run_text(small_deck_head() + "PLOT SAVE\nC 20\nPL BOUND DISKS FORCES\nPLOT BO RDIS ROTA VEL\nSTOP\n", dir, "p");
  EXPECT_EQ(r.summary.plot_pages, 2);
  std::string ps = read_text(dir + "/p.ps");
  EXPECT_EQ(ps.rfind("%!PS", 0), 0u);
  EXPECT_NE(ps.find("%%Pages: 2"), std::string::npos);
  EXPECT_EQ(read_text(dir + "/p_plot002.svg").find("<svg") != std::string::npos, true);
  std::string png = read_text(dir + "/p_plot001.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace asbal::deck
