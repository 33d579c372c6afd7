// Commands reach the engine: the extensions, PRINT items, WINDOW, LOG, PROBE, SERIES.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

struct DeckRunResult {
  std::unique_ptr<Interpreter> in;
  RunSummary summary;
  std::string dir;
  std::unique_ptr<Deck> deck;
};

DeckRunResult run(const std::string& text, const std::string& dir) {
  write_text(dir + "/b.dat", text);
  DeckRunResult r;
  r.dir = dir;
  r.deck = std::make_unique<Deck>(parse_deck_file(dir + "/b.dat"));
  RunOptions o;
  o.out_dir = dir;
  r.in = std::make_unique<Interpreter>(*r.deck, o);
  r.summary = r.in->run();
  return r;
}

const std::string kStart = "START 40 40 40 8 20 0\nt\nRAD 5 1\n";

TEST(DeckBindings, ExtensionsSetTheEngine) {
  DeckRunResult r = run(kStart + "BINDER ASBAL1995\nCONS FILM\nTENSION ON\nSTOP\n", scratch_dir("ext"));
  auto st = r.in->engine()->capture();
  EXPECT_EQ(st.set.integration, dem::BinderIntegration::Asbal1995);
  EXPECT_EQ(st.set.constants_mode, dem::ConstantsMode::FromBinderFilm);
  EXPECT_TRUE(st.set.binder_tension);
  DeckRunResult d = run(kStart + "STOP\n", scratch_dir("defaults"));
  auto sd = d.in->engine()->capture();
  EXPECT_EQ(sd.set.integration, dem::BinderIntegration::Exact);
  EXPECT_FALSE(sd.set.binder_tension);
}

TEST(DeckBindings, SeedMakesThePackingAndGenSeedDiscards) {
  auto positions = [](const std::string& text, const std::string& dir) {
    DeckRunResult r = run(text, dir);
    return r.in->engine()->particles().pos;
  };
  auto a = positions(kStart + "SEED 7\nGEN 5 1 1\nSTOP\n", scratch_dir("a"));
  auto b = positions(kStart + "SEED 7\nGEN 5 1 1\nSTOP\n", scratch_dir("b"));
  auto c = positions(kStart + "SEED 8\nGEN 5 1 1\nSTOP\n", scratch_dir("c"));
  auto d = positions(kStart + "GEN 5 1 1\nSTOP\n", scratch_dir("d"));
  auto e = positions(kStart + "SEED 1995\nGEN 5 1 1\nSTOP\n", scratch_dir("e"));
  auto f = positions(kStart + "GEN SEED 3\nGEN 5 1 1\nSTOP\n", scratch_dir("f"));
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(d, e);  // the default seed is kDefaultSeed = 1995
  EXPECT_NE(d, f);
  // GEN SEED 3 discards three draws = one candidate's x, y, z: f's first sphere is d's second
  EXPECT_EQ(f[0], d[1]);
}

TEST(DeckBindings, SeriesAddsRowsAtItsInterval) {
  DeckRunResult r = run(small_deck_head() + "SERIES 10\nC 35\nPR G\nSTOP\n", scratch_dir("series"));
  // rows at 10, 20, 30 (SERIES), 35 (PRINT), 35 (end)
  EXPECT_EQ(r.summary.csv_rows, 5);
  std::string csv = read_text(r.dir + "/b.csv");
  EXPECT_NE(csv.find("\n30,"), std::string::npos);
}

TEST(DeckBindings, PrintItemsWindowLogAndProbe) {
  DeckRunResult r = run(small_deck_head() +
                  "C 30\nLOG ON\nPR B CH CO ALL E G I M P S\nLOG OFF\nPR CO GAP\nWINDOW 0 20 0 40 0 40\nPR BALLS\n"
                  "PROBE E33\nSTOP\n",
              scratch_dir("print"));
  std::string out = read_text(r.dir + "/b.out");
  for (const char* block : {" BALLS\n", " CHIST", " CONTACTS (all)", " ENTRIES", " GRID\n", " INFO\n", " MAP\n",
                            " PARTITIONS", " STRESS", " CONTACTS (gap)", " PROBE E33 at cycle 30: modulus "})
    EXPECT_NE(out.find(block), std::string::npos) << block;
  EXPECT_NE(out.find("   15: PR B CH CO ALL E G I M P S"), std::string::npos);  // echoed while LOG is on
  EXPECT_EQ(out.find("   17: PR CO GAP"), std::string::npos);                // not after LOG OFF
  // WINDOW x in [0, 20]: the listing counts the particles whose centre is there
  const auto& p = r.in->engine()->particles();
  int inside = 0;
  for (const auto& x : p.pos) inside += x.x() <= 20;
  EXPECT_NE(out.find(fmt::format("  {} of {} particles listed", inside, p.size())), std::string::npos);
  EXPECT_EQ(r.summary.final.cycle, 30);  // PROBE restores the state
}

}  // namespace
}  // namespace asbal::deck
