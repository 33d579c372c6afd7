// The trends of the dissertation's experiments, on the reduced (--quick) runs of asbal validate:
// dilation in every constant-P test, peak deviatoric stress falling with temperature in both test
// types, compression peak above extension peak, and the Lee & Dass coordination number higher with
// binder than without. These are inequalities between runs of the real decks (validation/*.dat);
// the margins the Release build measured are in the comments (seed 1995).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "validation/validate.hpp"

namespace asbal::validation {
namespace {

namespace fs = std::filesystem;

double mean_peak(const Validation& v, double T, bool unconfined) {
  return over(v.select([&](const RunSpec& s) {
           return s.group == Group::Temperature && s.T_C == T && s.unconfined == unconfined && !s.exact;
         }),
              peak_q_kPa)
      .mean;
}

double coordination_after_1pct(const Run& r) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < r.test.size(); ++k)
    if (r.test.axial_strain_pct[k] >= 1.0) {
      sum += r.test.coord[k];
      ++n;
    }
  return n ? sum / n : 0;
}

TEST(ValidationTrends, QuickRunsShowTheDissertationsTrends) {
#ifndef NDEBUG
  // Under the sanitizers (Debug, -O0) the engine needs about 16 ms per cycle for 150 particles
  // (measured: 97 s for one 6000-cycle deck), so even one quick run of a dissertation deck (5000
  // compaction cycles) takes minutes; the 14 quick runs would take about half an hour. The trends are
  // asserted in the Release build; the validation library itself runs under the sanitizers in
  // test_validation_units.cpp.
  GTEST_SKIP() << "the quick validation runs take about 30 min under the sanitizers; run in the Release build";
#endif
  ValidateOptions o;
  o.source_dir = ASBAL_SOURCE_DIR;
  o.work_dir = (fs::temp_directory_path() / ("asbal_validation_trends_" + std::to_string(getpid()))).string();
  o.quick = true;
  o.workers = 2;
  o.groups = {Group::Example1, Group::Extension, Group::LeeDass, Group::Temperature, Group::Prony};
  const Validation v = run_validation(o);
  fs::remove_all(o.work_dir);

  // Dilation: volumetric strain at the end of the test above that at its start (measured 0.3–2.6 %).
  int constant_p = 0;
  for (const validation::Run& r : v.runs) {
    const bool cp = r.spec.group == Group::Example1 || r.spec.group == Group::Extension ||
                    (r.spec.group == Group::Temperature && !r.spec.unconfined);
    if (!cp) continue;
    ++constant_p;
    EXPECT_GT(final_dilation_pct(r), 0.0) << r.spec.id;
  }
  EXPECT_EQ(constant_p, 7);

  // Peak q falls from 5 to 35 °C at every step (measured unconfined 240 > 171 > 151 > 143 kPa,
  // constant P 618 > 463 > 417 > 402 kPa).
  for (bool unconfined : {true, false}) {
    const double q5 = mean_peak(v, 5, unconfined), q15 = mean_peak(v, 15, unconfined),
                 q25 = mean_peak(v, 25, unconfined), q35 = mean_peak(v, 35, unconfined);
    EXPECT_GT(q5, q15) << (unconfined ? "unconfined" : "constant P");
    EXPECT_GT(q15, q25) << (unconfined ? "unconfined" : "constant P");
    EXPECT_GT(q25, q35) << (unconfined ? "unconfined" : "constant P");
    EXPECT_GT(q35, 50.0) << "a peak at all";
  }

  // Compression peak above extension peak at the same constant P (measured 200 vs 154 kPa).
  const auto comp = v.select([](const RunSpec& s) { return s.group == Group::Example1 && !s.exact; });
  const auto ext = v.select([](const RunSpec& s) { return s.group == Group::Extension; });
  ASSERT_EQ(comp.size(), 1u);
  ASSERT_EQ(ext.size(), 1u);
  EXPECT_GT(peak_q_kPa(*comp[0]), peak_q_kPa(*ext[0]));

  // Lee & Dass: coordination number from 1 % axial strain on, with binder above without
  // (measured 6.26 vs 5.61).
  const auto wb = v.select([](const RunSpec& s) { return s.group == Group::LeeDass && s.with_binder; });
  const auto nb = v.select([](const RunSpec& s) { return s.group == Group::LeeDass && !s.with_binder; });
  ASSERT_EQ(wb.size(), 1u);
  ASSERT_EQ(nb.size(), 1u);
  EXPECT_GT(coordination_after_1pct(*wb[0]), coordination_after_1pct(*nb[0]));

  // The Prony binder with BOND and FILM: the unconfined peak (the transient of the residual stress's
  // release, docs/validation.md §5) falls with temperature (full runs, seed 1995: 131, 118, 114, 114 kPa)
  // and rises with the strain rate at every temperature (1e-3 → 1e-2 /s: 131 → 179 … 114 → 132 kPa).
  auto prony = [&](double T, double rate) {
    const auto r = v.select([&](const RunSpec& s) { return s.group == Group::Prony && s.T_C == T && s.rate == rate; });
    EXPECT_EQ(r.size(), 1u) << T << " C, " << rate << " /s";
    return r.empty() ? 0.0 : peak_q_kPa(*r[0]);
  };
  EXPECT_GT(prony(5, 1e-3), prony(15, 1e-3));
  EXPECT_GT(prony(15, 1e-3), prony(25, 1e-3));
  EXPECT_GT(prony(25, 1e-3), prony(35, 1e-3));
  for (double T : {5.0, 15.0, 25.0, 35.0}) EXPECT_GT(prony(T, 1e-2), prony(T, 1e-3)) << T << " C";
}

}  // namespace
}  // namespace asbal::validation
