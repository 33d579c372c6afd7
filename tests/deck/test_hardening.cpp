// Issue 21: a hostile user's decks and options. Each is refused with FILE:LINE (or the option) and
// what was expected, a non-zero exit, in bounded time, and leaves whole outputs behind.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace asbal::deck {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer build runs the placement about 200 times slower (GEN 1000 at its jam: 0.24 s
// in release, 53 s there): a bound that still catches the hang (54 s in release before the fix).
constexpr double kRefusal = 120;
#else
constexpr double kRefusal = 2;   // s: the bound of a refusal (issue 21)
#endif

struct Result {
  int rc = -1;
  std::string out;  // stdout and stderr
  double seconds = 0;
};

Result sh(const std::string& cmd, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((cmd + " > " + dir + "/console.txt 2>&1").c_str());
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.rc = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(dir + "/console.txt");
  return r;
}

// Runs `deck` as DIR/d.dat with its outputs in DIR.
Result run_deck(const std::string& dir, const std::string& deck) {
  write_text(dir + "/d.dat", deck);
  return sh(std::string(ASBAL_CLI) + " run -q " + dir + "/d.dat --out " + dir, dir);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Every row of a CSV has the header's number of fields and the file ends with a newline.
void expect_whole_rows(const std::string& path) {
  const std::string t = read_text(path);
  ASSERT_FALSE(t.empty()) << path;
  EXPECT_EQ(t.back(), '\n') << path;
  std::size_t fields = 0, line = 0, pos = 0;
  while (pos < t.size()) {
    const std::size_t end = t.find('\n', pos);
    const std::string row = t.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    const std::size_t n = static_cast<std::size_t>(std::count(row.begin(), row.end(), ',')) + 1;
    if (line++ == 0) fields = n;
    EXPECT_EQ(n, fields) << path << " row " << line;
    if (end == std::string::npos) break;
    pos = end + 1;
  }
}

// 1: a cell that expands without bound is stopped, with the rate or the edge named.
TEST(Hardening, CellGrowthStops) {
  std::string dir = scratch_dir("grid");
  for (const char* grid : {"GRID 100 0 0 0 0 0", "GRID 1E308 0 0 0 0 0"}) {
    Result r = run_deck(dir, small_deck_head() + grid + "\nC 1000\nSTOP\n");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r.out, dir + "/d.dat:14: C 1000: CYCLE: the strain rate ed11")) << r.out;
    EXPECT_TRUE(has(r.out, "expected at most 0.01")) << r.out;
    EXPECT_LT(r.seconds, kRefusal);
  }
  // 0.5 % a cycle is allowed, but the edge may not grow a thousand times (e^(0.005 n) = 1000 at n ≈ 1380)
  Result r = run_deck(dir, small_deck_head() + "GRID 1 0 0 0 0 0\nC 100000\nSTOP\n");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r.out, "d.dat:14: C 100000: the cell edge lx")) << r.out;
  EXPECT_TRUE(has(r.out, "without bound")) << r.out;
  EXPECT_LT(r.seconds, kRefusal);
  expect_whole_rows(dir + "/d.csv");
}

// 2: overfilling GENERATE fails fast, from the volumes or from candidates rejected in a row.
TEST(Hardening, OverfullGenerateFailsFast) {
  std::string dir = scratch_dir("gen");
  for (const char* n : {"2000", "100000", "1000"}) {
    Result r = run_deck(dir, std::string("START 200 200 200 27 100000 0\nfull\nRAD 10 1\nGEN ") + n + " 1 1\nSTOP\n");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r.out, dir + "/d.dat:4: GEN " + n + " 1 1: GENERATE:")) << r.out;
    EXPECT_TRUE(has(r.out, std::string(n) == "1000" ? "in a row overlapped" : "densest packing")) << r.out;
    EXPECT_LT(r.seconds, kRefusal) << n;
  }
}

// 3: a full disk (here a file size limit) leaves the CSV with whole rows and names the reason.
TEST(Hardening, FullDiskLeavesWholeRows) {
  std::string dir = scratch_dir("full");
  write_text(dir + "/d.dat", small_deck_head() + "SERIES 1\nC 200\nSTOP\n");
  // 16 blocks of 1 kB: the CSV (about 400 bytes a row) fills it within the first 50 rows
  Result r = sh("sh -c \"trap '' XFSZ; ulimit -f 16; exec " + std::string(ASBAL_CLI) + " run -q " + dir +
                    "/d.dat --out " + dir + "\"",
                dir);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r.out, "d.csv: write failed: File too large")) << r.out;
  expect_whole_rows(dir + "/d.csv");
  Result post = sh(std::string(ASBAL_CLI) + " post " + dir + "/d.csv --out " + dir + "/post", dir);
  EXPECT_EQ(post.rc, 0) << post.out;
}

// 4: nball beyond what memory holds (and beyond 32 bits) is refused at the line.
TEST(Hardening, HugeNballRefused) {
  std::string dir = scratch_dir("nball");
  for (const char* n : {"2147483648", "4294967297", "4294967306", "10000001"}) {
    Result r = run_deck(dir, std::string("START 200 200 200 27 ") + n + " 0\nt\nSTOP\n");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r.out, dir + "/d.dat:1: START 200 200 200 27 " + n + " 0: nball (particles, about 1.1 kB of "
                           "memory each) = " + n + " is out of range (expected at most 10000000)"))
        << r.out;
  }
}

// 5: the rheology commands refuse NaN, infinities and temperatures out of range, with short bounds.
TEST(Hardening, RheologyRefusesNonFinite) {
  std::string dir = scratch_dir("rheo");
  const std::string a = std::string(ASBAL_CLI) + " rheology ";
  for (const char* args : {"mastercurve -f nan", "mastercurve -T nan", "shift -T nan", "shift --C2 nan",
                           "shift --Td nan", "shift -T 1e308", "mastercurve -T inf", "shift --C1 -inf"}) {
    Result r = sh(a + args, dir);
    EXPECT_NE(r.rc, 0) << args << ": " << r.out;
    EXPECT_FALSE(has(r.out, "nan\n") || has(r.out, " nan ")) << args << ": " << r.out;
    EXPECT_TRUE(has(r.out, "expected")) << args << ": " << r.out;
  }
  Result neg = sh(a + "mastercurve -f -1", dir);
  EXPECT_NE(neg.rc, 0);
  EXPECT_TRUE(has(neg.out, "expected a positive, finite number, got '-1'")) << neg.out;
  EXPECT_LT(neg.out.size(), 400u) << neg.out;  // no 310-digit bound
  Result hot = sh(a + "mastercurve -T 200", dir);
  EXPECT_EQ(hot.rc, 0) << hot.out;
  EXPECT_TRUE(has(hot.out, "warning: -T 200 C is outside the temperatures of the data")) << hot.out;
}

// 6: a schedule whose samples would not fit in memory is refused before any is made.
TEST(Hardening, ScheduleMemoryBounded) {
  std::string dir = scratch_dir("sched");
  write_text(dir + "/s.csv", "t_start_s,t_end_s,rate_per_s\n0,1e12,0.001\n");
  Result r = sh(std::string(ASBAL_CLI) + " rheology schedule --set burgers1 --schedule " + dir + "/s.csv --dt 1 --out " + dir +
                    "/o --no-plot",
                dir);
  EXPECT_NE(r.rc, 0) << r.out;
  EXPECT_TRUE(has(r.out, "expected at most 10000000")) << r.out;
  EXPECT_LT(r.seconds, kRefusal);
}

// 7: a title that is not UTF-8 is refused at its line (cairo would blank every page).
TEST(Hardening, Latin1TitleRefused) {
  std::string dir = scratch_dir("latin1");
  Result r = run_deck(dir, "START 40 40 40 8 20 0\ncaf\xE9\nRAD 5 1\nGEN 4 1 1\nPLOT DISKS\nSTOP\n");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r.out, dir + "/d.dat:2: caf\xE9: byte 0xE9 at column 4 is not UTF-8")) << r.out;
}

// 8: physically invalid parameters are refused by the engine, with the value and what was expected.
TEST(Hardening, InvalidParametersRefused) {
  std::string dir = scratch_dir("params");
  const std::string head = "START 200 200 200 27 20 0\nt\nRAD 10 1\nGEN 10 1 1\nNO 2E8 1 1 2E6 2E5 2E4 2E2\n"
                           "DENS 1000 1\n";
  struct Case {
    std::string line, expect;
  } cases[] = {
      {"FRIC -1 1 1 0", "FRICTION: amu (particle friction coefficient) = -1 is out of range (expected a finite value >= 0)"},
      {"DAMP -5 1 0 0", "DAMPING: frac = -5 is out of range"},
      {"COHE -1 1 1 0 0.4", "COHESION: coh (particle cohesion) = -1 is out of range"},
      {"COHE 0 1 1 0 -0.4", "COHESION: dmin (Lmin, the binder film's reach) = -0.4 is out of range"},
      {"RAD 150 1", "RADIUS: a sphere of radius 150 does not fit the cell 200 x 200 x 200"},
      {"NO -2E8 1 1 0 0 0 0", "NORMAL: akn = -2e+08 is out of range"},
      {"C 10 S0=-1 S11=0 S1MS2=0", "cannot be combined with S11, S22, S33 or S1MS2 (contradictory targets)"},
      {"FRAC 5", "FRACTION: f = 5 is out of range (expected 0 < f <= 1"},
  };
  for (const Case& c : cases) {
    Result r = run_deck(dir, head + c.line + "\nC 10\nSTOP\n");
    EXPECT_EQ(r.rc, 1) << c.line << ": " << r.out;
    EXPECT_TRUE(has(r.out, "asbal: error: " + dir + "/d.dat:7: " + c.line + ": ")) << c.line << ": " << r.out;
    EXPECT_TRUE(has(r.out, c.expect)) << c.line << ": " << r.out;
  }
  // spheres larger in volume than the cell: VMA would be negative
  std::string crowded = "START 10 10 10 8 20 0\nt\nRAD 2.4 1\n";  // 18 spheres of 57.9 in a cell of 1000
  for (int i = 0; i < 18; ++i) crowded += "CREATE " + std::to_string(i % 3 * 3 + 1) + " " + std::to_string(i / 3 % 3 * 3 + 1) +
                                          " " + std::to_string(i / 9 * 5 + 1) + " 1 1\n";
  Result v = run_deck(dir, crowded + "NO 2E8 1 1 2E6 2E5 2E4 2E2\nDENS 1000 1\nC 10\nSTOP\n");
  EXPECT_EQ(v.rc, 1) << v.out;
  EXPECT_TRUE(has(v.out, "d.dat:24: C 10: CYCLE: the spheres' volume 1042.31 exceeds the cell's 1000")) << v.out;
}

// 9: a deck with no command is an error, and writes nothing.
TEST(Hardening, EmptyDeckRefused) {
  std::string dir = scratch_dir("empty");
  for (const char* deck : {"", "* only a comment\n\n   \n* another\n"}) {
    Result r = run_deck(dir, deck);
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r.out, dir + "/d.dat: the deck has no commands: expected START or RESTART")) << r.out;
    EXPECT_FALSE(fs::exists(dir + "/d.csv"));
  }
}

// 10: a binary file gets one whole message; a UTF-8 byte-order mark is read past.
TEST(Hardening, NulByteAndBom) {
  std::string dir = scratch_dir("nul");
  Result r = run_deck(dir, std::string("START 40 40 40 8 20 0\nt\nRA\0D 5 1\nFOO\n", 38));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r.out, dir + "/d.dat:3: byte 0x00 at column 3: expected a text deck (is this a binary file?)\n"))
      << r.out;
  EXPECT_FALSE(has(r.out, "FOO"));  // nothing after it is read
  Result bom = run_deck(dir, "\xEF\xBB\xBF" + small_deck_head() + "C 5\nSTOP\n");
  EXPECT_EQ(bom.rc, 0) << bom.out;
}

// 11: a SAVE that cannot be renamed into place leaves no temporary file.
TEST(Hardening, FailedSaveLeavesNoTemporary) {
  std::string dir = scratch_dir("save");
  fs::create_directories(dir + "/state.sav/inside");
  Result r = run_deck(dir, small_deck_head() + "C 5\nSAVE state.sav\nSTOP\n");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r.out, "d.dat:14: SAVE state.sav: " + dir + "/state.sav: cannot rename")) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/state.sav.tmp"));
  expect_whole_rows(dir + "/d.csv");
}

// 12: SIGINT and SIGTERM end the run after the cycle in progress with the final row and a log line
// (exit 128 + the signal); CYCLE beyond 10^9 is refused.
TEST(Hardening, SignalsWriteTheFinalRow) {
  std::string dir = scratch_dir("signal");
  write_text(dir + "/d.dat", small_deck_head() + "GRID 0 0 0 0 0 0\nC 100000000\nSTOP\n");
  for (const auto& [sig, code] : {std::pair{"INT", 130}, {"TERM", 143}}) {
    const std::string cmd = std::string(ASBAL_CLI) + " run -q " + dir + "/d.dat --out " + dir + " & p=$!; sleep 1; kill -" +
                            sig + " $p; wait $p";
    Result r = sh("sh -c '" + cmd + "'", dir);
    EXPECT_EQ(r.rc, code) << r.out;
    EXPECT_TRUE(has(r.out, std::string("asbal: stopped by SIG") + sig + " at cycle")) << r.out;
    const std::string log = read_text(dir + "/d.log");
    EXPECT_TRUE(has(log, std::string("stopped by SIG") + sig + " at cycle")) << log;
    expect_whole_rows(dir + "/d.csv");
    const std::string csv = read_text(dir + "/d.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;  // the header and the final row
    EXPECT_FALSE(has(csv, "\n0,"));                                // the final row is not at cycle 0
  }
  Result big = run_deck(dir, small_deck_head() + "C 1000000000000\nSTOP\n");
  EXPECT_EQ(big.rc, 1) << big.out;
  EXPECT_TRUE(has(big.out, "n (cycles of one CYCLE command) = 1000000000000 is out of range (expected at most "
                           "1000000000)"))
      << big.out;
}

// 13: messages: a long line is cut, one bad START is one error, a tiny density is named as such,
// a RESTART from another deck's state file is noted.
TEST(Hardening, Messages) {
  std::string dir = scratch_dir("messages");
  Result lng = run_deck(dir, "START 40 40 40 8 20 0\nt\nRAD 5 1 " + std::string(10'000'000, 'x') + "\n");
  EXPECT_EQ(lng.rc, 1);
  EXPECT_LT(lng.out.size(), 1000u);
  EXPECT_TRUE(has(lng.out, "more bytes)")) << lng.out.substr(0, 1000);
  EXPECT_LT(lng.seconds, kRefusal);

  std::string many = "START 40 40 40 8 X 0\nRADIUS title words\n";
  for (int i = 0; i < 200; ++i) many += "RAD 5 1\n";
  Result bad = run_deck(dir, many);
  EXPECT_EQ(bad.rc, 1);
  EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1) << bad.out;
  EXPECT_TRUE(has(bad.out, "d.dat:1: START 40 40 40 8 X 0: argument 'nball'")) << bad.out;

  Result dens = run_deck(dir, "START 40 40 40 8 20 0\nt\nRAD 5 1\nGEN 4 1 1\nNO 2E8 1 1 0 0 0 0\nDENS 1E-320 1\nC 1\n");
  EXPECT_EQ(dens.rc, 1);
  EXPECT_TRUE(has(dens.out, "d.dat:7: C 1: CYCLE: the time step is undefined: the smallest mass")) << dens.out;
  EXPECT_FALSE(has(dens.out, "give NORMAL stiffness, RADIUS and DENSITY first"));

  ASSERT_EQ(run_deck(dir, small_deck_head() + "C 5\nSAVE other.sav\nSTOP\n").rc, 0);
  write_text(dir + "/e.dat", "RESTART other.sav\nC 5\nSTOP\n");
  Result re = sh(std::string(ASBAL_CLI) + " run " + dir + "/e.dat --out " + dir, dir);
  EXPECT_EQ(re.rc, 0) << re.out;
  EXPECT_TRUE(has(re.out, "asbal: note: " + dir + "/e.dat:1: " + dir + "/other.sav was saved by the deck d.dat"))
      << re.out;
}

}  // namespace
}  // namespace asbal::deck
