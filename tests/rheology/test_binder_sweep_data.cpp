// Reading frequency-sweep files (data/aab1_frequency_sweep.csv layout).
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rheology/aab1.hpp"
#include "rheology/sweep_data.hpp"

namespace asbal::rheology {
namespace {

using ::testing::HasSubstr;

TEST(BinderSweepData, ReadsTheRepositoryFile) {
  const auto d = read_sweep_file(std::string(ASBAL_SOURCE_DIR) + "/data/aab1_frequency_sweep.csv");
  ASSERT_EQ(d.isotherms.size(), 4u);
  for (const auto& iso : d.isotherms) EXPECT_EQ(iso.points.size(), 7u);
  const auto& t25 = d.at(25.0);
  EXPECT_EQ(t25.points[0].frequency_Hz, 10.0);
  EXPECT_EQ(t25.points[1].frequency_Hz, 5.0);
  EXPECT_EQ(t25.points[0].line, 19);  // 3 comment lines, the header, 7 rows each at 5 and 15 °C
  // psi → Pa ×6894.757; E* = 3G*: 25 °C, 10 Hz: 16286 psi → 336.86 MPa (Appendix G: 336.86).
  const auto e = t25.extensional();
  EXPECT_NEAR(std::hypot(e[0].storage_Pa, e[0].loss_Pa), 336.864e6, 1e3);
  EXPECT_NEAR(e[0].omega_rad_s, 62.8319, 1e-4);
  EXPECT_NEAR(std::atan2(e[0].loss_Pa, e[0].storage_Pa) * 180.0 / std::numbers::pi, 21.3, 1e-12);
  // The file and the built-in copy of Appendix G are the same numbers.
  const auto g = aab1::appendix_g_sweep();
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 7; ++j) {
      EXPECT_EQ(g.isotherms[i].points[j].G_star_Pa, d.isotherms[i].points[j].G_star_Pa);
      EXPECT_EQ(g.isotherms[i].points[j].phase_deg, d.isotherms[i].points[j].phase_deg);
    }
  EXPECT_THROW(static_cast<void>(d.at(45.0)), std::runtime_error);
}

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    static_cast<void>(read_sweep(in, "bad.csv"));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BinderSweepData, BadInputNamesFileLineAndWhatWasExpected) {
  const std::string header = "# comment\ntemperature_C,frequency_Hz,G_star_psi,phase_deg\n";
  EXPECT_THAT(error_of(header + "25,10,abc,21.3\n"), HasSubstr("bad.csv:3: column G_star_psi: expected a number"));
  EXPECT_THAT(error_of(header + "25,10,16286\n"), HasSubstr("bad.csv:3: expected 4 comma-separated fields"));
  EXPECT_THAT(error_of(header + "25,10,16286,21.3\n25,-5,13129,23.3\n"), HasSubstr("bad.csv:4: frequency_Hz must"));
  EXPECT_THAT(error_of(header + "25,10,16286,95\n"), HasSubstr("bad.csv:3: phase_deg must"));
  EXPECT_THAT(error_of("temp,f,G,d\n25,10,1,2\n"), HasSubstr("bad.csv:1: header row must name"));
  EXPECT_THAT(error_of("# only comments\n"), HasSubstr("bad.csv:1: no header row"));
  EXPECT_THAT(error_of(header), HasSubstr("no data rows"));
  EXPECT_THAT(error_of(header + "25,10,16286,21.3x\n"), HasSubstr("got '21.3x'"));
  try {
    static_cast<void>(read_sweep_file("/nonexistent/sweep.csv"));
    ADD_FAILURE() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/sweep.csv: cannot open"));
  }
}

TEST(BinderSweepData, ColumnsByNameAndPascalInput) {
  std::istringstream in("phase_deg,extra,G_star_Pa,frequency_Hz,temperature_C\r\n21.3,x,1.0e8,10,25\r\n\n30,y,2e7,1,35\n");
  const auto d = read_sweep(in, "s");
  ASSERT_EQ(d.isotherms.size(), 2u);
  EXPECT_EQ(d.isotherms[0].points[0].G_star_Pa, 1.0e8);
  EXPECT_EQ(d.isotherms[1].temperature_C, 35.0);
  EXPECT_EQ(d.isotherms[1].points[0].phase_deg, 30.0);
}

}  // namespace
}  // namespace asbal::rheology
