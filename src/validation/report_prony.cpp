#include "validation/report_prony.hpp"

#include <cmath>
#include <map>

#include <fmt/core.h>

#include "validation/experiments.hpp"
#include "validation/report_util.hpp"

namespace asbal::validation::report {

namespace {

bool is_prony(const RunSpec& s, double T, double rate) { return s.group == Group::Prony && s.T_C == T && s.rate == rate; }

}  // namespace

PronyFindings prony_findings(const Validation& v) {
  PronyFindings f;
  if (v.select([](const RunSpec& s) { return s.group == Group::Prony; }).empty()) return f;
  std::string md;
  auto line = [&md](const std::string& s) { md += s + "\n"; };
  line("### The Prony binder, tension with a strength and film constants\n");
  line(fmt::format(
      "Deck `validation/prony_150.dat`: the same specimen and compaction; at the test `CONSTANTS FILM`, "
      "`BMODEL data/aab1_binder_model.json` (AAB-1's Prony series at 25 °C with its shift law: one binder, "
      "every temperature), `TENSION ON`, `BOND {:.0f} {:g}` (tensile strength {:g} MPa on A_pap, softening over "
      "{:g} mm), the cohesion law of the series, unconfined compression (S11 = S22 = 0) for {} cycles at "
      "1e-3 /s and at 1e-2 /s over the same strain (a tenth of the cycles). The film binder is far stiffer than kn (its glassy modulus "
      "times A_pap/Lmin), so the time step is about 14 times shorter than the other decks' and the test "
      "covers about 1 % axial strain.\n",
      kBondStrengthPa, kBondSofteningMm, kBondStrengthPa / 1e6, kBondSofteningMm, v.scale.prony_test));
  line("| T (°C) | peak q (kPa): asbal ASBAL1995 | asbal EXACT (Burgers) | Prony + BOND + FILM | axial strain at the Prony peak (%) | coordination start → end |");
  line("|---|---|---|---|---|---|");
  std::map<int, std::vector<double>> by_seed;  // seed → peak at each temperature
  std::string peaks;
  for (const auto& t : v.temperature) {
    const double T = t.T_C;
    const auto runs = v.select([T](const RunSpec& s) { return is_prony(s, T, 1e-3); });
    const Stat pr = over(runs, peak_q_kPa);
    const Stat at = over(runs, [](const Run& r) { return peak_of(r.test, r.test.q_kPa, r.test.axial_strain_pct).at; });
    const Stat u = over(v.select([T](const RunSpec& s) { return is_temperature(s, T, true, false); }), peak_q_kPa);
    const Stat ue = over(v.select([T](const RunSpec& s) { return is_temperature(s, T, true, true); }), peak_q_kPa);
    const Stat c0 = over(runs, [](const Run& r) { return r.test.coord.front(); });
    const Stat c1 = over(runs, [](const Run& r) { return r.test.coord.back(); });
    for (const Run* r : runs) by_seed[r->spec.seed].push_back(peak_q_kPa(*r));
    peaks += (peaks.empty() ? "" : ", ") + fmt_num(pr.n ? pr.mean : std::nan(""), 0);
    line(fmt::format("| {:.0f} | {} | {} | {} | {} | {} → {} |", T, fmt_stat(u, 0), fmt_stat(ue, 0), fmt_stat(pr, 0),
                     fmt_stat(at, 2), fmt_stat(c0, 2), fmt_stat(c1, 2)));
  }
  f.falling_every_seed = !by_seed.empty();
  for (const auto& [seed, p] : by_seed) {
    f.falling_every_seed = f.falling_every_seed && p.size() == v.temperature.size();
    for (std::size_t k = 1; k < p.size(); ++k) f.falling_every_seed = f.falling_every_seed && p[k] < p[k - 1];
  }
  line(fmt::format("\nProny peak q falling with temperature in every seed: {} (means {} kPa).\n",
                   f.falling_every_seed ? "yes" : "**no**", peaks));
  line("**What these peaks are.** The specimen enters the test carrying the compaction's residual stress "
       "(about 270 kPa, §6). The lateral servo releases it within about 50 cycles (`GAIN 5E-8 1E-1`); the "
       "bridges formed under that stress take the aggregate contacts' rebound in tension and most reach their "
       "strength within those cycles, so q peaks during the release, at a few hundredths of a per cent of axial "
       "strain (the table), and the specimen then comes apart (coordination near 0 at the end). The peaks are "
       "that transient, not a strength of the bonded skeleton; they follow the binder's stiffness at the "
       "release's time scale, hence the trends. With the other decks' `GAIN 5E-8 3E-3` the servo sat at its clip "
       "through the whole test and the lateral stress stayed about 90 kPa from zero (the run's warning, "
       "docs/deck.md `CYCLE`, now says so), which is what the earlier report's larger peaks measured. A bonded "
       "specimen that survives an unconfined test needs a residual stress near the dissertation's (about 25 kPa) "
       "or a stronger bond.\n");
  line("Rate: the same specimens at 1e-3 and 1e-2 /s over the same strain.\n");
  line("| T (°C) | peak q at 1e-3 /s (kPa) | peak q at 1e-2 /s (kPa) | by seed, 1e-3 → 1e-2 /s (kPa) | higher at the higher rate in every seed |");
  line("|---|---|---|---|---|");
  f.faster_higher_every_seed = true;
  for (const auto& t : v.temperature) {
    const double T = t.T_C;
    const auto slow = v.select([T](const RunSpec& s) { return is_prony(s, T, 1e-3); });
    const auto fast = v.select([T](const RunSpec& s) { return is_prony(s, T, 1e-2); });
    bool higher = !fast.empty() && fast.size() == slow.size();
    std::string pairs;
    for (std::size_t k = 0; k < std::min(slow.size(), fast.size()); ++k) {
      higher = higher && peak_q_kPa(*fast[k]) > peak_q_kPa(*slow[k]);
      pairs += fmt::format("{}{:.0f} → {:.0f}", pairs.empty() ? "" : ", ", peak_q_kPa(*slow[k]), peak_q_kPa(*fast[k]));
    }
    f.faster_higher_every_seed = f.faster_higher_every_seed && higher;
    line(fmt::format("| {:.0f} | {} | {} | {} | {} |", T, fmt_stat(over(slow, peak_q_kPa), 0),
                     fmt_stat(over(fast, peak_q_kPa), 0), pairs, higher ? "yes" : "**no**"));
  }
  line("");
  f.peaks = peaks;
  f.markdown = md;
  return f;
}

}  // namespace asbal::validation::report
