// A specimen built from the 12.5 mm mix reaches the design's air voids, with its volumetrics computed
// as the standard does; an overfull design is refused before any cycle.
#include <chrono>
#include <cmath>
#include <numbers>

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
#ifdef __SANITIZE_ADDRESS__  // sanitized: a smaller, faster compaction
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

// Skeleton mode: compacted at the pressure until the spheres jam, they fill more of the cell than the
// design's coarse aggregate, with several times the Type I contacts of the design-volume specimen; the
// share of the fines they hold follows from the cell and the spheres' volume.
TEST(Specimen, TheSkeletonModeJamsTheSpheresAndReportsTheFinesTheyHold) {
  SpecimenOptions o;  // a fast compaction
  o.particles = 700, o.strain_per_cycle = 5e-4, o.rest_cycles = 100, o.check_every = 10;
  const long plain_type1 = build_specimen(dense(), o).report.final.n_type1;
  o.skeleton = true;
  const auto s = build_specimen(dense(), o);
  const auto& r = s.report;
  double Vs = 0;
  for (const auto& c : r.classes) Vs += static_cast<double>(c.count) * std::numbers::pi / 6 * std::pow(c.diameter_mm, 3);
  const auto L = s.engine.cell();
  const double phi = Vs / (L.x() * L.y() * L.z());
  EXPECT_NEAR(r.sphere_fraction, phi, 1e-12);
  EXPECT_GT(phi, 0.60);  // a jammed random packing of these spheres (0.63-0.665 at 600 kPa)
  EXPECT_LT(phi, kMaxSphereFraction + 0.01);
  const double fines = 1 - r.design.VMA / 100 - r.design.sphere_fraction;
  EXPECT_NEAR(r.lumped_fines, (phi - r.design.sphere_fraction) / fines, 1e-12);
  EXPECT_DOUBLE_EQ(r.Va, r.design.Va);
  EXPECT_GT(static_cast<double>(r.final.n_type1), 1.5 * static_cast<double>(plain_type1));
}
