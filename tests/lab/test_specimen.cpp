// A specimen built from the 12.5 mm mix reaches the design's air voids, with its volumetrics computed
// as the standard does; an overfull design is refused before any cycle.
#include <chrono>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "lab/specimen.hpp"

using namespace asbal::lab;
using ::testing::HasSubstr;

namespace {
MixDesign dense() { return {read_gradation_file(std::string(ASBAL_SOURCE_DIR) + "/data/gradations/dense_12.5mm.csv")}; }
}  // namespace

TEST(Specimen, ReachesTheDesignAirVoidsAndReportsTheStandardsVolumetrics) {
  SpecimenOptions o;
#ifdef __SANITIZE_ADDRESS__  // unoptimised: a smaller, faster compaction
  o.particles = 700, o.strain_per_cycle = 2e-4, o.rest_cycles = 200;
#else
  o.particles = 1500;
#endif
  const auto s = build_specimen(dense(), o);
  const auto& r = s.report;
  EXPECT_NEAR(r.Va, 4.0, 0.2);                 // the target, within the stopping step
  EXPECT_NEAR(r.VMA, r.design.VMA, 0.2);
  EXPECT_NEAR(r.VFA, 100 * (r.VMA - r.Va) / r.VMA, 1e-9);
  EXPECT_LE(r.final.vma, r.target_model_vma + 1e-12);
  long n = 0;
  for (const auto& c : r.classes) n += c.count;
  EXPECT_EQ(s.engine.particle_count(), n);
  EXPECT_NEAR(static_cast<double>(n), static_cast<double>(o.particles), 0.01 * static_cast<double>(o.particles));
  EXPECT_GT(r.final.coord, 1.0);
}

TEST(Specimen, AnAirVoidsTargetTheGradationCannotReachIsRefusedAtOnce) {
  auto m = dense();
  m.cut_mm = 0.075, m.air_voids_pct = 0.5;  // nearly all the aggregate as spheres, almost no air
  const auto t0 = std::chrono::steady_clock::now();
  try {
    (void)build_specimen(m);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("more than random packing reaches"));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
}
