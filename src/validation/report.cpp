// docs/validation.md: the tables (report_tables.cpp computes nothing the figures do not show; every
// number here is read off the runs' CSV files through analysis.hpp).
#include "validation/report.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "rheology/aab1.hpp"
#include "validation/deck_template.hpp"
#include "validation/report_prony.hpp"
#include "validation/report_util.hpp"

namespace asbal::validation {
namespace fs = std::filesystem;
using namespace report;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The value of a curve member at a cycle, NaN when the run has no such row (quick runs).
double at_cycle(const Run& r, long cycle, std::vector<double> Curve::*m) {
  for (std::size_t k = 0; k < r.test.size(); ++k)
    if (static_cast<long>(r.test.cycle[k]) == cycle) return (r.test.*m)[k];
  return kNaN;
}

Stat over_finite(const std::vector<const Run*>& runs, const std::function<double(const Run&)>& f) {
  std::vector<double> v;
  for (const Run* r : runs) {
    const double x = f(*r);
    if (std::isfinite(x)) v.push_back(x);
  }
  return stat_of(v);
}

// Lee & Dass: initial modulus (MPa) = least-squares slope of q against axial strain over the first 1 %.
double initial_modulus_MPa(const Run& r) {
  return initial_slope(r.test.axial_strain_pct, r.test.q_kPa, 1.0) / 10;  // kPa per % → MPa
}
double axial_at_peak(const Run& r) { return peak_of(r.test, r.test.q_kPa, r.test.axial_strain_pct).at; }
double dev_at_peak(const Run& r) { return peak_of(r.test, r.test.q_kPa, r.test.dev_strain_pct).at; }
// Mean, min and max of a member over rows with axial strain >= from_pct.
Stat window(const Curve& c, std::vector<double> Curve::*m, double from_pct) {
  std::vector<double> v;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.axial_strain_pct[k] >= from_pct) v.push_back((c.*m)[k]);
  return stat_of(v);
}

struct Row {
  std::string what, published;
  double published_value = kNaN;
  std::string asbal;
  double asbal_value = kNaN;
  std::string verdict;
};

class Md {
 public:
  std::string s;
  template <typename... A>
  void operator()(fmt::format_string<A...> f, A&&... a) {
    s += fmt::format(f, std::forward<A>(a)...);
    s += '\n';
  }
};

void write_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write", tmp));
  }
  fs::rename(tmp, path);
}

std::string img(const std::string& stem, const std::string& alt) {
  return fmt::format("![{}](validation/{}.png)", alt, stem);
}

const char* yes(bool b) { return b ? "yes" : "**no**"; }

}  // namespace

ReportFiles write_report(const Validation& v, double total_seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  ReportFiles files;
  fs::create_directories(v.options.out_dir);
  const std::string fig_dir = (fs::path(v.options.out_dir) / "validation").string();
  files.figures = write_figures(v, fig_dir);

  std::vector<Row> summary;
  Md md;
  Md body;  // the sections after the summary

  const std::string spread = v.seeds == 1 ? "one seed (1995)" : fmt::format("{} seeds (1995–{}), shown as mean (min–max)", v.seeds, 1994 + v.seeds);

  // ---------------------------------------------------------------- Example 1 and Table 3.1
  const auto ex95 = v.select([](const RunSpec& s) { return is_example1(s, false); });
  const auto exex = v.select([](const RunSpec& s) { return is_example1(s, true); });
  if (!ex95.empty()) {
    body("## 1. The 150-particle constant-P test (Example 1; Table 3.1, Figures 3.5–3.8)\n");
    body("Deck `validation/constant_p_150.dat` (Example 1's compaction line for line, then the test at "
         "S0 = −200 kPa, ed33 = −1e-3 /s), {}, once with `BINDER ASBAL1995` (the dissertation's law) and once "
         "with `BINDER EXACT`. Strains and stresses are measured from the start of the test (cycle 5000); stresses "
         "in kPa, compression positive.\n", spread);
    struct T31 {
      const char* what;
      std::vector<double> Curve::*m;
      double scale;
      int digits;
      double pub[5];
    };
    const T31 rows[] = {
        {"max relative displacement (mm / 200 cycles)", &Curve::disp_mm, 1, 4, {0.3425, 0.1328, 0.5438, 0.4928, 0.8363}},
        {"max incremental rotation (° / 200 cycles)", &Curve::rot_deg, 1, 3, {1.926, 2.416, 3.21, 2.506, 3.691}},
        {"VMA", &Curve::vma, 1, 3, {0.335, 0.337, 0.343, 0.345, 0.391}},
        {"coordination number", &Curve::coord, 1, 3, {6.987, 6.627, 6.28, 6.00, 5.747}},
        {"principal stress, z (kPa)", &Curve::sz_kPa, 1, 0, {207, 325, 365, 362, 354}},
        {"sliding fraction", &Curve::sliding, 1, 3, {0.021, 0.062, 0.100, 0.109, 0.118}},
        {"deviatoric stress (kPa)", &Curve::q_kPa, 1, 0, {1.8, 179, 248, 242, 234}},
        {"deviatoric strain (%)", &Curve::dev_strain_pct, 1, 2, {0, 2.89, 5.79, 7.72, 12.92}},
    };
    body("### Table 3.1: dissertation and asbal side by side\n");
    body("| quantity | stage (cycle) | dissertation | asbal ASBAL1995 | rel. diff. | asbal EXACT |");
    body("|---|---|---|---|---|---|");
    for (const auto& row : rows) {
      for (int k = 0; k < 5; ++k) {
        const long cyc = kStages[k];
        const Stat a = over_finite(ex95, [&](const Run& r) { return at_cycle(r, cyc, row.m) * row.scale; });
        const Stat e = over_finite(exex, [&](const Run& r) { return at_cycle(r, cyc, row.m) * row.scale; });
        body("| {} | {} ({}) | {} | {} | {} | {} |", k == 0 ? row.what : "", k + 1, cyc, fmt_num(row.pub[k], row.digits),
             fmt_stat(a, row.digits), a.n ? fmt_rel(a.mean, row.pub[k]) : "–", fmt_stat(e, row.digits));
        if (a.n && std::string(row.what) != "deviatoric strain (%)")
          summary.push_back({fmt::format("Table 3.1 {}, stage {}", row.what, k + 1), fmt_num(row.pub[k], row.digits),
                             row.pub[k], fmt_stat(a, row.digits), a.mean, ""});
      }
    }
    body("");
    body("The deviatoric strains are exact (2/3 of the imposed axial strain, the servo keeps the deviatoric "
         "rate); the other rows come from a random packing and are compared as bands. \"Max relative displacement\" "
         "and \"rotation\" are the largest particle displacement (relative to the affine field) and rotation over the "
         "200 cycles before the stage (`PLOT SAVE` 200 cycles earlier).\n");

    const Stat vma0 = over(ex95, [](const Run& r) { return r.test.vma.front(); });
    summary.push_back({"VMA after compaction (Example 1)", "0.33", 0.33, fmt_stat(vma0, 3), vma0.mean, ""});
    const Stat lx = over(ex95, [](const Run&) { return kNaN; });
    (void)lx;
    const Stat pk = over(ex95, peak_q_kPa);
    const Stat pkc = over(ex95, [](const Run& r) { return static_cast<double>(peak_of(r.test, r.test.q_kPa, r.test.dev_strain_pct).cycle); });
    summary.push_back({"Example 1: cycle of the peak deviatoric stress", "between stages 3 and 4 (11000–13000)", kNaN,
                       fmt_stat(pkc, 0), pkc.mean,
                       pkc.mean >= 11000 && pkc.mean <= 13000 ? "inside" : "outside"});
    const Stat dil = over(ex95, final_dilation_pct);
    summary.push_back({"Example 1: the specimen dilates (volumetric strain at the end of the test, %)", "dilates", kNaN,
                       fmt_stat(dil, 2), dil.mean, dil.min > 0 ? "dilates (every seed)" : "**not every seed**"});
    const Curve m95 = mean_of(v, [](const RunSpec& s) { return is_example1(s, false); });
    const Stat t2 = over(ex95, [](const Run& r) { return peak_of(r.test, r.test.type2, r.test.dev_strain_pct).at; });
    summary.push_back({"Example 1: deviatoric strain (%) where Type II contacts peak", "about 3 %, then fall", 3,
                       fmt_stat(t2, 1), t2.mean, ""});
    body("Peak deviatoric stress: ASBAL1995 {} kPa at cycle {}, EXACT {} kPa; volumetric strain at the end of the "
         "test (+ = dilation): ASBAL1995 {} %, EXACT {} %.\n",
         fmt_stat(pk, 0), fmt_stat(pkc, 0), fmt_stat(over(exex, peak_q_kPa), 0), fmt_stat(dil, 2),
         fmt_stat(over(exex, final_dilation_pct), 2));
    body("{}\n\n{}\n\n{}\n\n{}\n", img("fig3_5_q", "Figure 3.5"), img("fig3_6_ev", "Figure 3.6"),
         img("fig3_7_vma_coord", "Figure 3.7"), img("fig3_8_contacts", "Figure 3.8"));
    (void)m95;
  }

  // ---------------------------------------------------------------- thickness
  {
    const auto any = v.select([](const RunSpec& s) { return s.group == Group::Thickness; });
    if (!any.empty()) {
      body("## 2. Binder thickness (Figures 3.17–3.18)\n");
      body("The Example 1 test (ASBAL1995) with Lmin = 0.2, 0.4, 0.6, 0.8 mm (coating 0.1–0.4 mm); Lmin acts from "
           "the start (compaction included). The dissertation: \"nominal contribution to the strength\".\n");
      body("| Lmin (mm) | peak q (kPa) | volumetric strain at the end (%) | coordination number at the end |");
      body("|---|---|---|---|");
      std::vector<double> means;
      for (double lmin : {0.2, 0.4, 0.6, 0.8}) {
        const auto r = v.select([lmin](const RunSpec& s) { return is_constant_p_150(s, lmin, false); });
        const Stat p = over(r, peak_q_kPa);
        means.push_back(p.mean);
        body("| {:.1f} | {} | {} | {} |", lmin, fmt_stat(p, 0), fmt_stat(over(r, final_dilation_pct), 2),
             fmt_stat(over(r, [](const Run& x) { return x.test.coord.back(); }), 2));
      }
      const Stat m = stat_of(means);
      body("\nSpread of the mean peak over the four thicknesses: {:.0f}–{:.0f} kPa, {:.0f} % of their mean.\n", m.min,
           m.max, 100 * (m.max - m.min) / m.mean);
      summary.push_back({"binder thickness 0.1–0.4 mm: effect on peak q (spread / mean)", "nominal", kNaN,
                         fmt::format("{:.0f} %", 100 * (m.max - m.min) / m.mean), kNaN, ""});
      body("{}\n\n{}\n", img("fig3_17_thickness_q", "Figure 3.17"), img("fig3_18_thickness_ev", "Figure 3.18"));
    }
  }

  // ---------------------------------------------------------------- compression vs extension
  {
    const auto c = v.select([](const RunSpec& s) { return is_constant_p_150(s, 0.4, false); });
    const auto e = v.select([](const RunSpec& s) { return is_constant_p_150(s, 0.4, true); });
    if (!e.empty() && !c.empty()) {
      body("## 3. Compression vs extension at the same constant P (Figures 3.19–3.20)\n");
      body("Extension: the same deck with ed33 = +1e-3 /s and S0 = −200 kPa held (ASBAL1995).\n");
      const Stat pc = over(c, peak_q_kPa), pe = over(e, peak_q_kPa);
      std::vector<double> diff;
      for (std::size_t k = 0; k < std::min(c.size(), e.size()); ++k) diff.push_back(peak_q_kPa(*c[k]) - peak_q_kPa(*e[k]));
      const Stat d = stat_of(diff);
      body("| test | peak q (kPa) | deviatoric strain at the peak (%) | volumetric strain at the end (%) |");
      body("|---|---|---|---|");
      body("| compression | {} | {} | {} |", fmt_stat(pc, 0), fmt_stat(over(c, dev_at_peak), 2), fmt_stat(over(c, final_dilation_pct), 2));
      body("| extension | {} | {} | {} |", fmt_stat(pe, 0), fmt_stat(over(e, dev_at_peak), 2), fmt_stat(over(e, final_dilation_pct), 2));
      body("\nCompression peak − extension peak (same seed): {} kPa (dissertation: about 50 kPa). Compression peak "
           "above extension peak in every seed: {}.\n",
           fmt_stat(d, 0), yes(d.n > 0 && d.min > 0));
      summary.push_back({"compression peak − extension peak (kPa)", "about 50", 50, fmt_stat(d, 0), d.mean,
                         d.n > 0 && d.min > 0 ? "compression higher (every seed)" : "**not every seed**"});
      const Stat de = over(e, final_dilation_pct);
      summary.push_back({"extension at constant P dilates (volumetric strain at the end, %)", "dilates", kNaN, fmt_stat(de, 2),
                         de.mean, de.min > 0 ? "dilates (every seed)" : "**not every seed**"});
      body("{}\n\n{}\n", img("fig3_19_comp_ext_q", "Figure 3.19"), img("fig3_20_comp_ext_ev", "Figure 3.20"));
    }
  }

  // ---------------------------------------------------------------- Lee & Dass
  {
    const auto wb = v.select([](const RunSpec& s) { return is_lee_dass(s, true); });
    const auto nb = v.select([](const RunSpec& s) { return is_lee_dass(s, false); });
    if (!wb.empty()) {
      body("## 4. The 512-particle Lee & Dass simulation (Example 2; Figures 3.21–3.23)\n");
      body("Deck `validation/lee_dass_512.dat` = `examples/example2_512.dat` with a seed (ASBAL1995). Without binder: "
           "the binder constants are 0 0 0 0 (in compaction too, see the deck's header) and the binder cohesion 0. "
           "Axial strain from the start of the test (cycle 5000). Initial modulus: least-squares slope of q against "
           "axial strain over the first 1 % of axial strain; yield stress: the peak q.\n");
      body("| quantity | dissertation | with binder | rel. diff. | without binder |");
      body("|---|---|---|---|---|");
      auto line = [&](const char* what, const char* pub, double pubv, const std::function<double(const Run&)>& f, int dg,
                      bool sum) {
        const Stat a = over(wb, f), b = over(nb, f);
        body("| {} | {} | {} | {} | {} |", what, pub, fmt_stat(a, dg), std::isfinite(pubv) ? fmt_rel(a.mean, pubv) : "–",
             fmt_stat(b, dg));
        if (sum) summary.push_back({fmt::format("Lee & Dass: {}", what), pub, pubv, fmt_stat(a, dg), a.mean, ""});
      };
      line("residual axial stress after compaction (kPa)", "about 25", 25, [](const Run& r) { return r.test.sz_kPa.front(); }, 0, true);
      line("residual mean stress after compaction (kPa)", "–", kNaN,
           [](const Run& r) { return (r.test.sz_kPa.front() + 2 * r.test.lateral_kPa.front()) / 3; }, 0, false);
      line("initial modulus (MPa)", "about 4.2", 4.2, initial_modulus_MPa, 1, true);
      line("yield stress = peak q (kPa)", "about 350", 350, peak_q_kPa, 0, true);
      line("axial strain at the peak (%)", "failure after 8 (linear to 7.5)", 8, axial_at_peak, 1, true);
      line("peak axial stress −s33 (kPa)", "–", kNaN, [](const Run& r) { return *std::max_element(r.test.sz_kPa.begin(), r.test.sz_kPa.end()); }, 0, false);
      line("VMA at the start of the test", "0.38", 0.38, [](const Run& r) { return r.test.vma.front(); }, 3, true);
      line("VMA at the end of the test", "0.40 (laboratory 0.39)", 0.40, [](const Run& r) { return r.test.vma.back(); }, 3, true);
      const Stat cw = over(wb, [](const Run& r) { return window(r.test, &Curve::coord, 1.0).mean; });
      const Stat cn = over(nb, [](const Run& r) { return window(r.test, &Curve::coord, 1.0).mean; });
      const Curve mw = mean_of(v, [](const RunSpec& s) { return is_lee_dass(s, true); });
      const Curve mn = mean_of(v, [](const RunSpec& s) { return is_lee_dass(s, false); });
      const Stat ww = window(mw, &Curve::coord, 1.0), wn = window(mn, &Curve::coord, 1.0);
      const Stat dry = over(nb, [](const Run& r) {
        Stat s = window(r.test, &Curve::type1, 1.0);
        return 2 * s.mean / 512;
      });
      body("| coordination number from 1 % axial strain on: mean | 7–7.5 with, 3.6–4.8 without | {} | {} | {} |",
           fmt_stat(cw, 2), fmt_rel(cw.mean, 7.25), fmt_stat(cn, 2));
      body("| coordination number from 1 % axial strain on: range of the seed-mean curve | 7–7.5 with, 3.6–4.8 without | {:.2f}–{:.2f} | – | {:.2f}–{:.2f} |",
           ww.min, ww.max, wn.min, wn.max);
      body("| coordination number at the start of the test | – | {} | – | {} |",
           fmt_stat(over(wb, [](const Run& r) { return r.test.coord.front(); }), 2),
           fmt_stat(over(nb, [](const Run& r) { return r.test.coord.front(); }), 2));
      body("| without binder: 2 × Type I contacts / particles (dry contacts only) | 3.6–4.8 (Lee & Dass effective 4.8 → 4.28) | – | – | {} |",
           fmt_stat(dry, 2));
      body("");
      summary.push_back({"Lee & Dass: coordination number with binder", "7–7.5", 7.25,
                         fmt::format("{} (curve {:.2f}–{:.2f})", fmt_stat(cw, 2), ww.min, ww.max), cw.mean,
                         cw.mean >= 7 && cw.mean <= 7.5 ? "inside" : "outside"});
      summary.push_back({"Lee & Dass: coordination number without binder", "3.6–4.8", 4.2,
                         fmt::format("{} (curve {:.2f}–{:.2f})", fmt_stat(cn, 2), wn.min, wn.max), cn.mean,
                         cn.mean >= 3.6 && cn.mean <= 4.8 ? "inside" : "outside"});
      summary.push_back({"Lee & Dass: coordination with binder > without", "yes", kNaN,
                         fmt::format("{:.2f} vs {:.2f}", cw.mean, cn.mean), kNaN, yes(cw.mean > cn.mean)});
      body("{}\n\n{}\n\n{}\n", img("fig3_21_leedass_q", "Figure 3.21"), img("fig3_22_leedass_vma", "Figure 3.22"),
           img("fig3_23_leedass_coord", "Figure 3.23"));
    }
  }

  // ---------------------------------------------------------------- temperature
  if (!v.select([](const RunSpec& s) { return s.group == Group::Temperature; }).empty()) {
    body("## 5. Temperature series (Chapter 4; Tables 4.2, 4.3; Figures 4.4–4.13)\n");
    body("### Inputs, computed by asbal's rheology toolkit\n");
    body("At each temperature the driver reads `data/aab1_frequency_sweep.csv`, fits the isotherm's E' and E'' "
         "(E* = 3 G*) exactly at 10 and 5 Hz (`rheology::fit_prony_exact2`, PACE's fit), reports the two Maxwell "
         "units in PACE's convention (E = 2 × mode strength, Appendix G's E column, the one Table 4.2 converted) "
         "and converts them to the Burgers element (`rheology::to_burgers`, Appendix H). The decks compute the "
         "same four numbers themselves (`ISOTHERMS` of the sweep, then `TEMPERATURE T`: docs/deck.md, "
         "\"Temperature\") and set them as the binder of `NORMAL` and `SHEAR` (the moduli in Pa as contact "
         "constants, `LN=1 LS=1`, as ASBAL did; `DIGITS=6` as the decks printed them before). Cohesion by "
         "`COHLAW 1E5 1 1 25 10`: 1e7, 1e6, 1e5, 1e4 Pa at 5, 15, 25, 35 °C; Lmin 0.4 mm.\n");
    const auto& printed = rheology::aab1::printed_table_4_2();
    body("| T (°C) | Ei (Pa) | Vi (Pa·s) | Eii (Pa) | Vii (Pa·s) | E1 (Pa) | λ1 (Pa·s) | E2 (Pa) | λ2 (Pa·s) | rms misfit over the sweep |");
    body("|---|---|---|---|---|---|---|---|---|---|");
    for (const auto& t : v.temperature) {
      const auto& m = t.two_maxwell;
      const auto& b = t.burgers;
      body("| {:.0f} asbal | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.2f} |", t.T_C, m.Ei,
           m.Vi, m.Eii, m.Vii, b.E1, b.eta1, b.E2, b.eta2, t.rms_misfit);
      for (const auto& p : printed)
        if (p.T_C == t.T_C)
          body("| {:.0f} Table 4.2 | {:.2g} | {:.2g} | {:.2g} | {:.2g} | {:.2g} | {:.2g} | {:.2g} | {:.2g} | |", p.T_C,
               p.two_maxwell.Ei, p.two_maxwell.Vi, p.two_maxwell.Eii, p.two_maxwell.Vii, p.burgers.E1, p.burgers.eta1,
               p.burgers.E2, p.burgers.eta2);
    }
    body("\nThe 5 °C row used is the fitted one (E1 ≈ 2.5e9, E2 ≈ 7.4e9 Pa). The printed 5 °C Burgers row "
         "(E2 9.5e10, λ2 1.8e10) follows only from Eii = 6.7e7 Pa, a transcription slip for Appendix G's 666.5 MPa "
         "(which the data reproduce: Eii above), so it is not used. At 15–35 °C the fit agrees with the printed "
         "row to its two digits.\n");
    body("Radii: thermal expansion with one coefficient, the stated 14.4e-6 /°C of quartzite, about 25 °C "
         "(r = r25 (1 + α (T − 25)); `EXPANSION 14.4E-6 25`, then `TEMPERATURE T RADII` before the packing). "
         "Table 4.3's radii match no single coefficient (5 and 15 °C imply about 1.4e-6 /°C, 35 °C about "
         "5e-6 /°C); the effect on the results is far below the seed-to-seed spread.\n");
    body("| T (°C) | cohesion (Pa) | size 1 radius (mm) | size 2 radius (mm) | Table 4.3 radii (mm) |");
    body("|---|---|---|---|---|");
    const char* t43[] = {"9.99971 / 14.99971", "9.99986 / 14.99986", "10.00000 / 15.00000", "10.00050 / 15.00050"};
    for (std::size_t k = 0; k < v.temperature.size(); ++k) {
      const auto& t = v.temperature[k];
      body("| {:.0f} | {:.0e} | {:.5f} | {:.5f} | {} |", t.T_C, t.cohesion_Pa, t.r1_mm, t.r2_mm, k < 4 ? t43[k] : "");
    }
    body("\n### Results\n");
    body("Deck `validation/temperature_150.dat`: Example 1's compaction (its binder), then friction 0.7, kn 2e8, "
         "ks 1e8, the binder, cohesion and Lmin of the temperature, axial rate −1e-3 /s for {} cycles; unconfined "
         "compression holds S11 = S22 = 0, constant P holds S0 = −300 kPa. The peaks printed as \"165, 125, 100, "
         "90 MPa\" are read as kPa (every other stress of the work is in kPa).\n", v.scale.temperature_test);
    const double pub_u[] = {165, 125, 100, 90}, pub_p[] = {450, 340, 300, 280};
    body("| T (°C) | unconfined peak q: dissertation | asbal ASBAL1995 | rel. diff. | asbal EXACT | constant-P peak q: dissertation | asbal ASBAL1995 | rel. diff. | asbal EXACT | constant P: volumetric strain at the end (%) | constant P: coordination start → end |");
    body("|---|---|---|---|---|---|---|---|---|---|---|");
    std::vector<double> mu, mp, mue, mpe;
    bool dil_all = true, coord_falls = true;
    for (std::size_t k = 0; k < v.temperature.size(); ++k) {
      const double T = v.temperature[k].T_C;
      auto sel = [&](bool unc, bool ex) { return v.select([=](const RunSpec& s) { return is_temperature(s, T, unc, ex); }); };
      const Stat u = over(sel(true, false), peak_q_kPa), p = over(sel(false, false), peak_q_kPa);
      const Stat ue = over(sel(true, true), peak_q_kPa), pe = over(sel(false, true), peak_q_kPa);
      const Stat dv = over(sel(false, false), final_dilation_pct);
      const Stat c0 = over(sel(false, false), [](const Run& r) { return r.test.coord.front(); });
      const Stat c1 = over(sel(false, false), [](const Run& r) { return r.test.coord.back(); });
      for (const Run* r : sel(true, false)) coord_falls = coord_falls && r->test.coord.back() < r->test.coord.front();
      for (const Run* r : sel(false, false)) coord_falls = coord_falls && r->test.coord.back() < r->test.coord.front();
      dil_all = dil_all && dv.n > 0 && dv.min > 0;
      auto mean_or_nan = [](const Stat& x) { return x.n ? x.mean : kNaN; };
      mu.push_back(mean_or_nan(u));
      mp.push_back(mean_or_nan(p));
      mue.push_back(mean_or_nan(ue));
      mpe.push_back(mean_or_nan(pe));
      const double pu = k < 4 ? pub_u[k] : kNaN, pp = k < 4 ? pub_p[k] : kNaN;
      body("| {:.0f} | {:.0f} | {} | {} | {} | {:.0f} | {} | {} | {} | {} | {} → {} |", T, pu, fmt_stat(u, 0), fmt_rel(u.mean, pu),
           fmt_stat(ue, 0), pp, fmt_stat(p, 0), fmt_rel(p.mean, pp), fmt_stat(pe, 0), fmt_stat(dv, 2), fmt_stat(c0, 2),
           fmt_stat(c1, 2));
      summary.push_back({fmt::format("unconfined compression peak q at {:.0f} °C (kPa)", T), fmt_num(pu, 0), pu, fmt_stat(u, 0), u.mean, ""});
      summary.push_back({fmt::format("constant-P (300 kPa) peak q at {:.0f} °C (kPa)", T), fmt_num(pp, 0), pp, fmt_stat(p, 0), p.mean, ""});
    }
    auto falling = [](const std::vector<double>& m) {
      for (std::size_t k = 1; k < m.size(); ++k)
        if (!(m[k] < m[k - 1])) return false;
      return !m.empty() && std::isfinite(m[0]);
    };
    auto list = [](const std::vector<double>& m) {
      std::string s;
      for (double x : m) s += (s.empty() ? "" : ", ") + fmt_num(x, 0);
      return s;
    };
    body("\nPeak q falling with temperature (mean of the seeds, 5 → 35 °C): unconfined {} ({} kPa); constant P {} "
         "({} kPa). With BINDER EXACT: unconfined {} ({}), constant P {} ({}). Every constant-P run dilates: {}. "
         "Coordination number lower at the end than at the start in every run (ASBAL1995): {}.\n",
         yes(falling(mu)), list(mu), yes(falling(mp)), list(mp), mue.empty() || !std::isfinite(mue[0]) ? "–" : yes(falling(mue)),
         list(mue), mpe.empty() || !std::isfinite(mpe[0]) ? "–" : yes(falling(mpe)), list(mpe), yes(dil_all), yes(coord_falls));
    summary.push_back({"peak q falls with temperature, unconfined", "165 > 125 > 100 > 90", kNaN, list(mu), kNaN, yes(falling(mu))});
    summary.push_back({"peak q falls with temperature, constant P", "450 > 340 > 300 > 280", kNaN, list(mp), kNaN, yes(falling(mp))});
    summary.push_back({"constant-P temperature runs dilate", "dilate", kNaN, "see §5", kNaN, dil_all ? "every run" : "**not every run**"});
    summary.push_back({"coordination number falls at every temperature", "falls", kNaN, "see §5", kNaN, coord_falls ? "every run" : "**not every run**"});
    // Where the constant-P volumetric strains cross and which dilates faster afterwards.
    {
      std::vector<Curve> m;
      for (const auto& t : v.temperature) {
        const double T = t.T_C;
        m.push_back(mean_of(v, [T](const RunSpec& s) { return is_temperature(s, T, false, false); }));
      }
      std::string at3, end;
      for (std::size_t k = 0; k < m.size(); ++k) {
        double x3 = kNaN;
        for (std::size_t j = 0; j < m[k].size(); ++j)
          if (m[k].dev_strain_pct[j] >= 3) {
            x3 = m[k].vol_strain_pct[j];
            break;
          }
        at3 += (at3.empty() ? "" : ", ") + fmt_num(x3, 2);
        end += (end.empty() ? "" : ", ") + fmt_num(m[k].size() ? m[k].vol_strain_pct.back() : kNaN, 2);
      }
      body("Constant-P volumetric strain (%, 5/15/25/35 °C) at 3 % deviatoric strain: {}; at the end: {} "
           "(the dissertation: they cross at about 3 %, beyond it dilation is faster at lower temperature).\n", at3, end);
      summary.push_back({"constant P: volumetric strains at 3 % deviatoric strain (5/15/25/35 °C)", "about equal (cross-over)",
                         kNaN, at3, kNaN, ""});
      summary.push_back({"constant P: volumetric strain at the end (5/15/25/35 °C)", "larger at lower T", kNaN, end, kNaN, ""});
    }
    for (int k = 4; k <= 8; ++k) {
      const char* stem[] = {"q", "ev", "coord", "dry", "asphalt"};
      body("{}\n", img(fmt::format("fig4_{}_unconfined_{}", k, stem[k - 4]), fmt::format("Figure 4.{}", k)));
    }
    for (int k = 9; k <= 13; ++k) {
      const char* stem[] = {"q", "ev", "coord", "dry", "asphalt"};
      body("{}\n", img(fmt::format("fig4_{}_constp_{}", k, stem[k - 9]), fmt::format("Figure 4.{}", k)));
    }
    const PronyFindings pf = prony_findings(v);
    if (!pf.markdown.empty()) {
      body("{}", pf.markdown);
      summary.push_back({"Prony binder + BOND + FILM: unconfined peak q falls with temperature in every seed", "falls",
                         kNaN, pf.peaks, kNaN, yes(pf.falling_every_seed)});
      summary.push_back({"Prony binder + BOND + FILM: higher peak q at the higher strain rate at every temperature in every seed",
                         "higher", kNaN, "see §5", kNaN, yes(pf.faster_higher_every_seed)});
    }
  }

  // ---------------------------------------------------------------- rest period
  {
    const auto rest = v.select([](const RunSpec& s) { return s.group == Group::Rest; });
    if (!rest.empty()) {
      body("## 6. A rest period: the 1995 increment against the exact Burgers element\n");
      body("Deck `validation/rest_150.dat`: the specimen of the temperature series with the 5 °C or the 25 °C binder "
           "and cohesion (§5), loaded at constant P = 300 kPa for {} cycles ({:.2f} % deviatoric strain), then every "
           "strain rate zero and no servo (the strain is held) for {} cycles ({:.1f} s). Seed 1995. Time step "
           "{:.4g} s; the binder's Maxwell time λ1/E1 is {:.3f} s at 5 °C and {:.3f} s at 25 °C.\n",
           v.scale.rest_load, at_cycle(*rest.front(), rest.front()->spec.rest_start, &Curve::dev_strain_pct), v.scale.rest_hold,
           static_cast<double>(v.scale.rest_hold) * 1.4472e-2, 1.4472e-2, v.temperature[0].burgers.eta1 / v.temperature[0].burgers.E1,
           v.temperature[2].burgers.eta1 / v.temperature[2].burgers.E1);
      body("| binder | T (°C) | q at the end of loading (kPa) | q 10 cycles into the rest | q 100 cycles into the rest | q at the end of the rest | drop over the rest |");
      body("|---|---|---|---|---|---|---|");
      for (const Run* r : rest) {
        const long s = r->spec.rest_start;
        const double q0 = at_cycle(*r, s, &Curve::q_kPa), q10 = at_cycle(*r, s + 10, &Curve::q_kPa),
                     q100 = at_cycle(*r, s + 100, &Curve::q_kPa), q1 = r->test.q_kPa.back();
        body("| {} | {:.0f} | {} | {} | {} | {} | {:.1f} % |", r->spec.exact ? "EXACT" : "ASBAL1995", r->spec.T_C, fmt_num(q0, 1),
             fmt_num(q10, 1), fmt_num(q100, 1), fmt_num(q1, 1), 100 * (q0 - q1) / q0);
      }
      body("\n{}\n", img("rest_q", "rest period"));
    }
  }

  // ---------------------------------------------------------------- assemble
  md("# Validation: the dissertation's numerical experiments re-run with asbal\n");
  md("Generated by `asbal validate{}` (src/validation/) from the deck templates in `validation/`; the figures are in "
     "`validation/` beside this file (PNG and SVG). Every number below is read off the runs' time series; the only hand-written "
     "text is the discussion (`validation/discussion.md`, §7). Published values: the dissertation's Table 3.1, §3.5 and §4.4 "
     "(kept in src/validation/report.cpp).\n",
     v.options.quick ? " --quick" : "");
  const double report_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  md("- **Runs**: {} decks, {}; binder integration `ASBAL1995` (the dissertation's) unless `EXACT` is named.", v.runs.size(), spread);
  md("- **Time**: the whole validation took **{:.0f} s ({:.1f} min)** — {:.0f} s of runs ({} at a time, one engine thread "
     "each; the results do not depend on it) and {:.0f} s of figures and report — on this machine (2 cores), Release build.",
     total_seconds + report_seconds, (total_seconds + report_seconds) / 60, v.run_seconds, v.options.workers,
     total_seconds + report_seconds - v.run_seconds);
  md("- **Cycles**: {}.\n", v.options.quick ? "reduced (`--quick`): the tests are cut short; stage rows of Table 3.1 past the cut are absent"
                                          : "as the dissertation's decks (Example 1: 5000 compaction + 13600 test; Example 2: 5000 + 16000; temperature series: 5000 + 13600)");
  md("## Summary: every published band value\n");
  md("Relative difference = (asbal − published)/published, asbal = mean over the seeds. For a band the published "
     "midpoint is used.\n");
  md("| what | published | asbal | rel. diff. | note |");
  md("|---|---|---|---|---|");
  for (const auto& r : summary)
    md("| {} | {} | {} | {} | {} |", r.what, r.published, r.asbal,
       std::isfinite(r.published_value) && std::isfinite(r.asbal_value) ? fmt_rel(r.asbal_value, r.published_value) : "–", r.verdict);
  md("");
  md("{}", body.s);
  md("## 7. Discussion\n");
  const fs::path disc = fs::path(v.options.source_dir) / "validation" / "discussion.md";
  md("{}", fs::exists(disc) ? read_text_file(disc.string()) : std::string("(validation/discussion.md is missing)\n"));
  md("## Runs\n");
  md("Each run's deck, NAME.csv, .out and .log are in `{}/<run>/`.\n", v.options.work_dir);
  md("| run | seconds |");
  md("|---|---|");
  for (const Run& r : v.runs) md("| {} | {:.1f} |", r.spec.id, r.seconds);

  files.markdown = (fs::path(v.options.out_dir) / "validation.md").string();
  write_file(files.markdown, md.s);
  return files;
}

}  // namespace asbal::validation
