// asbal post: the CSV is read back by column name and the four figures are written.
#include <gtest/gtest.h>

#include <filesystem>

#include "deck/csv_writer.hpp"
#include "deck/post.hpp"
#include "test_support.hpp"

namespace asbal::deck {
namespace {

using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

std::string synthetic_csv(int rows) {
  std::string s = csv_header() + "\n";
  for (int i = 0; i < rows; ++i) {
    dem::Measurement m;
    m.cycle = 200L * i;
    m.e33 = -1e-3 * i;
    m.ed = (2.0 / 3.0) * m.e33;
    m.ev = 2e-4 * i;
    m.q = 1e4 * i;
    m.vma = 0.33 + 0.001 * i;
    m.coord = 7 - 0.1 * i;
    m.n_type1 = 500 - i;
    m.n_type2 = 20 + i;
    s += csv_row(m, i + 1) + "\n";
  }
  return s;
}

TEST(DeckPost, CsvReadBackByName) {
  std::string dir = scratch_dir("read");
  write_text(dir + "/r.csv", synthetic_csv(5));
  Series s = read_csv_series(dir + "/r.csv");
  ASSERT_EQ(s.rows(), 5u);
  EXPECT_EQ(s.names.size(), csv_columns().size());
  EXPECT_EQ(s.at("cycle", "r.csv")[4], 800);
  EXPECT_DOUBLE_EQ(s.at("q", "r.csv")[3], 3e4);
  EXPECT_EQ(s.at("deck_line", "r.csv")[2], 3);
  EXPECT_THROW(s.at("nope", "r.csv"), std::runtime_error);
}

TEST(DeckPost, MalformedRowNamesFileAndLine) {
  std::string dir = scratch_dir("bad");
  std::string text = synthetic_csv(3);
  text += "1,2,3\n";
  write_text(dir + "/b.csv", text);
  try {
    read_csv_series(dir + "/b.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv:5: 3 fields, the header has"), std::string::npos) << e.what();
  }
}

TEST(DeckPost, FourFiguresAsPngAndSvg) {
  std::string dir = scratch_dir("fig");
  write_text(dir + "/run.csv", synthetic_csv(10));
  PostOptions o;
  o.out_dir = dir + "/figs";
  o.from_cycle = 400;
  auto files = post_figures(dir + "/run.csv", o);
  ASSERT_EQ(files.size(), 8u);
  for (const char* what : {"q", "ev", "vma_coord", "contacts"}) {
    std::string png = read_text(o.out_dir + "/run_" + std::string(what) + ".png");
    ASSERT_GT(png.size(), 100u) << what;
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_NE(read_text(o.out_dir + "/run_" + std::string(what) + ".svg").find("<svg"), std::string::npos);
  }
  o.from_cycle = 1e6;
  EXPECT_THROW(post_figures(dir + "/run.csv", o), std::runtime_error);
}

}  // namespace
}  // namespace asbal::deck
