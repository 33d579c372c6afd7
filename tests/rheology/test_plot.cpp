// The cairo plot module: tick generation, and files written in each format.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "plot/figure.hpp"

namespace p = asbal::plot;
namespace fs = std::filesystem;

namespace {

// Each test writes into its own scratch folder, removed when the test ends.
fs::path scratch_dir() {
  return fs::temp_directory_path() / ("asbal_test_plot_" + std::to_string(::getpid()) + "_" +
                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
}
fs::path scratch(const std::string& name) {
  fs::create_directories(scratch_dir());
  return scratch_dir() / name;
}
struct Plot : ::testing::Test {
  void TearDown() override { fs::remove_all(scratch_dir()); }
};

std::string head(const fs::path& f, std::size_t n) {
  std::ifstream in(f, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

p::Figure sample_figure() {
  p::Figure fig;
  fig.title = "test figure";
  fig.width = 640;
  fig.height = 480;
  std::vector<double> t, a, b;
  for (int i = 0; i <= 300; ++i) {
    t.push_back(i);
    a.push_back(1e6 * std::sin(i / 30.0));
    b.push_back(5e5 * std::cos(i / 30.0));
  }
  auto& ax = fig.axes();
  ax.xlabel = "time (s)";
  ax.ylabel = "stress (Pa)";
  ax.add("sine", t, a);
  ax.add("cosine", t, b, p::Style::LineAndMarkers);
  auto& lg = fig.add_panel();
  lg.xscale = lg.yscale = p::Scale::Log;
  lg.add("power", {1e-3, 1e-1, 10, 1e3}, {1, 10, 100, 1000}, p::Style::Markers);
  return fig;
}

}  // namespace

TEST_F(Plot, LinearTicksAreNice) {
  // [0, 300] with ~6 ticks: a step of 50 → 0, 50, ..., 300 (exact).
  const auto t = p::linear_ticks(0, 300);
  ASSERT_EQ(t.size(), 7u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_DOUBLE_EQ(t[i], 50.0 * static_cast<double>(i));
  // [-0.013, 0.061]: step 0.01 (span/6 = 0.0123 → 1 × 10^-2), -0.01 .. 0.06; within 1e-15 of the multiples.
  const auto u = p::linear_ticks(-0.013, 0.061);
  ASSERT_EQ(u.size(), 8u);
  EXPECT_NEAR(u.front(), -0.01, 1e-15);
  EXPECT_NEAR(u.back(), 0.06, 1e-15);
  // A zero tick is exactly zero even when reached by adding steps.
  const auto z = p::linear_ticks(-0.3, 0.3);
  EXPECT_NE(std::find(z.begin(), z.end(), 0.0), z.end());
  EXPECT_TRUE(p::linear_ticks(1, 1).empty());
  // nice_range widens to whole steps: [3, 287] → [0, 300].
  const auto r = p::nice_range(3, 287, p::Scale::Linear);
  EXPECT_DOUBLE_EQ(r.first, 0);
  EXPECT_DOUBLE_EQ(r.second, 300);
}

TEST_F(Plot, LogTicksAreDecades) {
  // [1e-3, 1e3]: the seven decades 1e-3 .. 1e3, each within 1e-15 relative.
  const auto t = p::log_ticks(1e-3, 1e3);
  ASSERT_EQ(t.size(), 7u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i] / std::pow(10.0, static_cast<double>(i) - 3), 1.0, 1e-15);
  // 21 decades with at most 10 labels: every third decade, 1e-10, 1e-7, ..., 1e8.
  const auto w = p::log_ticks(1e-10, 1e10);
  ASSERT_EQ(w.size(), 7u);
  EXPECT_NEAR(w[1] / 1e-7, 1.0, 1e-15);
  // Data in [2e-3, 5e2] shows [1e-3, 1e3].
  const auto r = p::nice_range(2e-3, 5e2, p::Scale::Log);
  EXPECT_NEAR(r.first / 1e-3, 1.0, 1e-15);
  EXPECT_NEAR(r.second / 1e3, 1.0, 1e-15);
  EXPECT_TRUE(p::log_ticks(-1, 10).empty());
}

TEST_F(Plot, SavesPngWithDrawnSeries) {
  const auto path = scratch("figure.png");
  sample_figure().save(path.string());
  ASSERT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 1000u);
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> img(
      cairo_image_surface_create_from_png(path.c_str()), &cairo_surface_destroy);
  ASSERT_EQ(cairo_surface_status(img.get()), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(img.get()), 640);
  EXPECT_EQ(cairo_image_surface_get_height(img.get()), 480);
  // Count non-white pixels and pixels of the first series' colour (0.12, 0.47, 0.71 → 31, 120, 181).
  const unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  long non_white = 0, first_colour = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const auto* px = data + y * stride + 4 * x;  // B, G, R, X on little-endian
      if (px[0] != 255 || px[1] != 255 || px[2] != 255) ++non_white;
      if (std::abs(px[2] - 31) < 8 && std::abs(px[1] - 120) < 8 && std::abs(px[0] - 181) < 8) ++first_colour;
    }
  EXPECT_GT(non_white, 2000);           // frame, grid, text and curves
  EXPECT_LT(non_white, 640 * 480 / 2);  // but mostly white
  EXPECT_GT(first_colour, 200);         // the sine curve over ~500 px of frame width
  EXPECT_FALSE(fs::exists(path.string() + ".tmp" + std::to_string(::getpid())));
}

TEST_F(Plot, SavesVectorFormatsByExtension) {
  const auto fig = sample_figure();
  const std::pair<const char*, const char*> cases[] = {
      {"figure.svg", "<?xml"}, {"figure.pdf", "%PDF"}, {"figure.ps", "%!PS"}, {"figure.eps", "%!PS-Adobe-3.0 EPSF"}};
  for (auto [name, magic] : cases) {
    const auto path = scratch(name);
    fig.save(path.string());
    ASSERT_TRUE(fs::exists(path)) << name;
    EXPECT_GT(fs::file_size(path), 500u) << name;
    EXPECT_EQ(head(path, std::string(magic).size()), magic) << name;
  }
  std::ifstream svg(scratch("figure.svg"));
  std::stringstream ss;
  ss << svg.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
}

TEST_F(Plot, RejectsBadInput) {
  p::Figure fig;
  EXPECT_THROW(fig.save(scratch("figure.jpg").string()), std::runtime_error);
  EXPECT_THROW(fig.save("/nonexistent-dir/figure.png"), std::runtime_error);
  EXPECT_THROW(fig.axes().add("bad", {1, 2}, {1}), std::invalid_argument);
  EXPECT_NO_THROW(fig.save(scratch("empty.png").string()));  // no series: axes only
}
