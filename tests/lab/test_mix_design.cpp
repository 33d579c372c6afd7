// Mix-design volumetrics against a hand computation, the model's sphere fraction, the gradation's
// rules and the sizes and counts of a specimen.
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lab/mix_design.hpp"

using namespace asbal::lab;
using ::testing::HasSubstr;

namespace {
const std::string kDense = std::string(ASBAL_SOURCE_DIR) + "/data/gradations/dense_12.5mm.csv";

std::string error_of(const std::string& text) {
  try {
    (void)parse_gradation(text, "g.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(MixDesign, VolumetricsEqualTheHandComputation) {
  MixDesign m{read_gradation_file(kDense)};
  m.binder_pct = 5.0, m.Gsb = 2.65, m.Gb = 1.03, m.absorbed_pct = 0.5, m.air_voids_pct = 4.0;
  const auto v = volumetrics(m);
  // By hand (MS-2's worksheet): Gse = 2.65/(1 − 0.5·2.65/103) = 2.684534; Gmm = 100/(95/2.684534 + 5/1.03)
  // = 100/(35.38787 + 4.85437) = 2.484950; Gmb = 0.96·Gmm = 2.385552; VMA = 100 − 2.385552·95/2.65 = 14.4802;
  // VFA = 100·10.4802/14.4802 = 72.376; Pbe = 5 − 0.5·0.95 = 4.525.
  EXPECT_NEAR(v.Gse, 2.684534, 1e-6);
  EXPECT_NEAR(v.Gmm, 2.484950, 1e-6);
  EXPECT_NEAR(v.Gmb, 2.385552, 1e-6);
  EXPECT_NEAR(v.VMA, 14.4802, 1e-4);
  EXPECT_NEAR(v.VFA, 72.376, 1e-3);
  EXPECT_NEAR(v.Pbe, 4.525, 1e-12);
  // Hveem: 0.41 + (24.6 + 32.8 + 44.28 + 51.66 + 73.68 + 98.32 + 180.235)/100 = 5.46575 m²/kg;
  // film = 1000·4.525/(95·1.03·5.46575) = 8.4607 µm.
  EXPECT_NEAR(v.surface_area_m2_per_kg, 5.46575, 1e-9);
  EXPECT_NEAR(v.film_thickness_um, 8.4607, 1e-4);
  // Spheres: the 60 % retained on 2.36 mm, 2.385552·0.95·0.60/2.65 = 0.513119 of the volume.
  EXPECT_NEAR(v.coarse_pct, 60.0, 1e-12);
  EXPECT_NEAR(v.sphere_fraction, 0.513119, 1e-6);
  EXPECT_NEAR(v.model_vma, 1 - 0.513119, 1e-6);
}

TEST(MixDesign, SizeClassesFillTheSphereFractionAndCountAsTheirVolumes) {
  MixDesign m{read_gradation_file(kDense)};
  const auto v = volumetrics(m);
  const double edge = cell_edge_for(m, v, 10000);
  const auto cls = size_classes(m, v, edge * edge * edge);
  ASSERT_EQ(cls.size(), 4u);  // 19–12.5, 12.5–9.5, 9.5–4.75, 4.75–2.36 mm
  double frac = 0;
  long n = 0;
  for (const auto& c : cls) {
    frac += c.volume_fraction;
    n += c.count;
    EXPECT_NEAR(c.diameter_mm, std::sqrt(c.lo_mm * c.hi_mm), 1e-12);
    const double one = std::numbers::pi / 6 * std::pow(c.diameter_mm, 3);
    EXPECT_NEAR(static_cast<double>(c.count), c.volume_fraction * edge * edge * edge / one, 0.5);
  }
  EXPECT_NEAR(frac, v.sphere_fraction, 1e-12);
  EXPECT_NEAR(static_cast<double>(n), 10000, 3);
  EXPECT_NEAR(cls[0].volume_fraction, v.sphere_fraction * 5 / 60, 1e-12);  // 100 − 95 of 60 % coarse
}

TEST(MixDesign, DissertationGradationsGiveItsSizesAndCounts) {
  MixDesign m{read_gradation_file(std::string(ASBAL_SOURCE_DIR) + "/data/gradations/example1_dissertation.csv")};
  const auto v = volumetrics(m);
  const auto cls = size_classes(m, v, 1e6);
  ASSERT_EQ(cls.size(), 2u);
  EXPECT_NEAR(cls[0].diameter_mm, 30.0, 30.0 * 1e-4);
  EXPECT_NEAR(cls[1].diameter_mm, 20.0, 20.0 * 1e-4);
  // 50 of 30 mm for every 100 of 20 mm.
  EXPECT_NEAR(static_cast<double>(cls[1].count) / static_cast<double>(cls[0].count), 2.0, 0.02);
}

TEST(MixDesign, BadGradationsAndContentsAreRefusedNamingTheLine) {
  EXPECT_EQ(error_of("sieve_mm,percent_passing\n19,100\n12.5,80\n9.5,85\n"),
            "g.csv:3: percent passing decreases with size: 80 % at 12.5 mm but 85 % at the smaller 9.5 mm "
            "(expected a value >= 85)");
  EXPECT_THAT(error_of("sieve_mm,percent_passing\n19,100\n12.5,101\n"),
              HasSubstr("g.csv:3: percent passing 101 at 12.5 mm: expected a value in 0-100"));
  EXPECT_THAT(error_of("sieve_mm,percent_passing\n19,99\n12.5,90\n"), HasSubstr("g.csv:2: the largest sieve"));
  EXPECT_THAT(error_of("sieve_mm,percent_passing\n19,100\n12.5,x\n"), HasSubstr("g.csv:3: '12.5,x': expected two numbers"));
  EXPECT_THAT(error_of("mm\n"), HasSubstr("g.csv:1: expected the header"));
  MixDesign m{read_gradation_file(kDense)};
  m.binder_pct = 16;
  EXPECT_THROW(validate(m), std::invalid_argument);
  try {
    validate(m);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "binder content Pb (% of mix) = 16: expected a value in (0, 15]");
  }
  m.binder_pct = 5, m.air_voids_pct = std::nan("");
  EXPECT_THROW(validate(m), std::invalid_argument);
}

TEST(MixDesign, GradationReadsJsonAndGivesTheNominalMaximumSize) {
  const auto g = parse_gradation(R"({"sieves": [{"mm": 12.5, "passing": 95}, {"mm": 19, "passing": 100},
                                               {"mm": 9.5, "passing": 85}, {"mm": 2.36, "passing": 40}]})",
                                 "g.json");
  ASSERT_EQ(g.sieves.size(), 4u);
  EXPECT_EQ(g.sieves.front().size_mm, 2.36);
  EXPECT_EQ(g.nominal_max_mm(), 12.5);  // 9.5 mm retains 15 % > 10 %
  EXPECT_NEAR(g.passing(std::sqrt(9.5 * 12.5)), 90.0, 1e-12);  // linear in log d
}
