// The dissertation's figures (3.5–3.8, 3.17–3.23, 4.4–4.13) redrawn from asbal's runs, with the
// published numbers (Table 3.1, the text of §3.5 and §4.4) as markers where the seed gives them.
#include <filesystem>
#include <functional>

#include <fmt/core.h>

#include "plot/figure.hpp"
#include "validation/report.hpp"
#include "validation/report_util.hpp"

namespace asbal::validation {
namespace fs = std::filesystem;
using plot::Axes;
using plot::Corner;
using plot::Figure;
using plot::Style;
using namespace report;

namespace {

using Member = std::vector<double> Curve::*;

struct Saver {
  std::string dir;
  std::vector<std::string> files;
  void operator()(const Figure& f, const std::string& stem) {
    for (const char* ext : {".png", ".svg"}) {
      const std::string p = (fs::path(dir) / (stem + ext)).string();
      f.save(p);
      files.push_back(p);
    }
  }
};

void add(Axes& ax, const std::string& name, const Curve& c, Member x, Member y, Style st = Style::Line) {
  if (c.size() == 0) return;
  ax.add(name, c.*x, c.*y, st);
}

// The published Table 3.1 values against its deviatoric strains.
constexpr double kT31Strain[] = {0, 2.89, 5.79, 7.72, 12.92};
constexpr double kT31Q[] = {1.8, 179, 248, 242, 234};
constexpr double kT31Vma[] = {0.335, 0.337, 0.343, 0.345, 0.391};
constexpr double kT31Coord[] = {6.987, 6.627, 6.28, 6.00, 5.747};
std::vector<double> vec(const double (&a)[5]) { return {a, a + 5}; }

Figure figure(const std::string& title, const std::string& xl, const std::string& yl) {
  Figure f;
  f.title = title;
  f.axes().xlabel = xl;
  f.axes().ylabel = yl;
  return f;
}

const char* kDev = "deviatoric strain (%)";
const char* kAxial = "axial strain (%)";
const char* kQ = "deviatoric stress q (kPa)";
const char* kEv = "volumetric strain (%, + = dilation)";

}  // namespace

std::vector<std::string> write_figures(const Validation& v, const std::string& figure_dir) {
  fs::create_directories(figure_dir);
  Saver save{figure_dir, {}};
  const std::string seeds = v.seeds == 1 ? "1 seed" : fmt::format("mean of {} seeds", v.seeds);

  // Figures 3.5–3.8: Example 1.
  {
    const auto runs95 = v.select([](const RunSpec& s) { return is_example1(s, false); });
    const Curve m95 = mean_of(v, [](const RunSpec& s) { return is_example1(s, false); });
    const Curve mex = mean_of(v, [](const RunSpec& s) { return is_example1(s, true); });
    if (!runs95.empty()) {
      Figure f = figure("Fig. 3.5: 150 particles, constant P = 200 kPa", kDev, kQ);
      for (const Run* r : runs95) add(f.axes(), fmt::format("ASBAL1995, seed {}", r->spec.seed), r->test, &Curve::dev_strain_pct, &Curve::q_kPa);
      add(f.axes(), "EXACT, " + seeds, mex, &Curve::dev_strain_pct, &Curve::q_kPa);
      f.axes().add("dissertation, Table 3.1", vec(kT31Strain), vec(kT31Q), Style::Markers);
      f.axes().legend_corner = Corner::BottomRight;
      save(f, "fig3_5_q");

      Figure g = figure("Fig. 3.6: 150 particles, volumetric strain", kDev, kEv);
      for (const Run* r : runs95) add(g.axes(), fmt::format("ASBAL1995, seed {}", r->spec.seed), r->test, &Curve::dev_strain_pct, &Curve::vol_strain_pct);
      add(g.axes(), "EXACT, " + seeds, mex, &Curve::dev_strain_pct, &Curve::vol_strain_pct);
      g.axes().legend_corner = Corner::TopLeft;
      save(g, "fig3_6_ev");

      Figure h = figure("Fig. 3.7: VMA and coordination number", kDev, "VMA");
      add(h.axes(), "ASBAL1995, " + seeds, m95, &Curve::dev_strain_pct, &Curve::vma);
      add(h.axes(), "EXACT, " + seeds, mex, &Curve::dev_strain_pct, &Curve::vma);
      h.axes().add("dissertation, Table 3.1", vec(kT31Strain), vec(kT31Vma), Style::Markers);
      h.axes().legend_corner = Corner::TopLeft;
      auto& p2 = h.add_panel();
      p2.xlabel = kDev;
      p2.ylabel = "coordination number";
      add(p2, "ASBAL1995", m95, &Curve::dev_strain_pct, &Curve::coord);
      add(p2, "EXACT", mex, &Curve::dev_strain_pct, &Curve::coord);
      p2.add("dissertation, Table 3.1", vec(kT31Strain), vec(kT31Coord), Style::Markers);
      save(h, "fig3_7_vma_coord");

      Figure k = figure("Fig. 3.8: number of contacts (" + seeds + ")", kDev, "contacts");
      add(k.axes(), "Type I (dry), ASBAL1995", m95, &Curve::dev_strain_pct, &Curve::type1);
      add(k.axes(), "Type II (asphalt), ASBAL1995", m95, &Curve::dev_strain_pct, &Curve::type2);
      add(k.axes(), "Type I (dry), EXACT", mex, &Curve::dev_strain_pct, &Curve::type1);
      add(k.axes(), "Type II (asphalt), EXACT", mex, &Curve::dev_strain_pct, &Curve::type2);
      k.axes().legend_corner = Corner::TopRight;
      save(k, "fig3_8_contacts");
    }
  }

  // Figures 3.17–3.18: binder thickness; 3.19–3.20: compression and extension.
  {
    Figure f = figure("Fig. 3.17: binder thickness, constant P = 200 kPa (" + seeds + ")", kDev, kQ);
    Figure g = figure("Fig. 3.18: binder thickness, volumetric strain (" + seeds + ")", kDev, kEv);
    bool any = false;
    for (double lmin : {0.2, 0.4, 0.6, 0.8}) {
      const Curve m = mean_of(v, [lmin](const RunSpec& s) { return is_constant_p_150(s, lmin, false); });
      if (m.size() == 0) continue;
      any = any || lmin != 0.4;
      const std::string name = fmt::format("Lmin {:.1f} mm (coating {:.1f} mm)", lmin, lmin / 2);
      add(f.axes(), name, m, &Curve::dev_strain_pct, &Curve::q_kPa);
      add(g.axes(), name, m, &Curve::dev_strain_pct, &Curve::vol_strain_pct);
    }
    f.axes().legend_corner = Corner::BottomRight;
    g.axes().legend_corner = Corner::TopLeft;
    if (any) {
      save(f, "fig3_17_thickness_q");
      save(g, "fig3_18_thickness_ev");
    }
    const Curve c = mean_of(v, [](const RunSpec& s) { return is_constant_p_150(s, 0.4, false); });
    const Curve e = mean_of(v, [](const RunSpec& s) { return is_constant_p_150(s, 0.4, true); });
    if (e.size() > 0) {
      Figure a = figure("Fig. 3.19: compression vs extension, constant P = 200 kPa (" + seeds + ")", kDev, kQ);
      add(a.axes(), "compression (ed33 = -1e-3 /s)", c, &Curve::dev_strain_pct, &Curve::q_kPa);
      add(a.axes(), "extension (ed33 = +1e-3 /s)", e, &Curve::dev_strain_pct, &Curve::q_kPa);
      a.axes().legend_corner = Corner::BottomRight;
      save(a, "fig3_19_comp_ext_q");
      Figure b = figure("Fig. 3.20: compression vs extension, volumetric strain (" + seeds + ")", kDev, kEv);
      add(b.axes(), "compression", c, &Curve::dev_strain_pct, &Curve::vol_strain_pct);
      add(b.axes(), "extension", e, &Curve::dev_strain_pct, &Curve::vol_strain_pct);
      b.axes().legend_corner = Corner::TopLeft;
      save(b, "fig3_20_comp_ext_ev");
    }
  }

  // Figures 3.21–3.23: Lee & Dass.
  {
    const Curve wb = mean_of(v, [](const RunSpec& s) { return is_lee_dass(s, true); });
    const Curve nb = mean_of(v, [](const RunSpec& s) { return is_lee_dass(s, false); });
    if (wb.size() > 0) {
      Figure f = figure("Fig. 3.21: 512 particles, Lee & Dass specimen (" + seeds + ")", kAxial, kQ);
      add(f.axes(), "with binder", wb, &Curve::axial_strain_pct, &Curve::q_kPa);
      add(f.axes(), "without binder", nb, &Curve::axial_strain_pct, &Curve::q_kPa);
      f.axes().add("dissertation: 4.2 MPa to 350 kPa yield", {0, 350 / 42.0}, {0, 350}, Style::LineAndMarkers);
      f.axes().legend_corner = Corner::BottomRight;
      save(f, "fig3_21_leedass_q");
      Figure g = figure("Fig. 3.22: Lee & Dass specimen, VMA (" + seeds + ")", kAxial, "VMA");
      add(g.axes(), "with binder", wb, &Curve::axial_strain_pct, &Curve::vma);
      add(g.axes(), "without binder", nb, &Curve::axial_strain_pct, &Curve::vma);
      const double xe = wb.axial_strain_pct.back();
      g.axes().add("dissertation (simulated) 0.38 -> 0.40", {0, xe}, {0.38, 0.40}, Style::Markers);
      g.axes().add("Lee & Dass (laboratory) 0.38 -> 0.39", {0, xe}, {0.38, 0.39}, Style::Markers);
      g.axes().legend_corner = Corner::BottomRight;
      save(g, "fig3_22_leedass_vma");
      Figure h = figure("Fig. 3.23: Lee & Dass specimen, coordination number (" + seeds + ")", kAxial, "coordination number");
      add(h.axes(), "with binder", wb, &Curve::axial_strain_pct, &Curve::coord);
      add(h.axes(), "without binder", nb, &Curve::axial_strain_pct, &Curve::coord);
      std::vector<double> dry;
      for (double t : nb.type1) dry.push_back(2 * t / 512);
      if (nb.size() > 0) h.axes().add("without binder, Type I only (2 x Type I / 512)", nb.axial_strain_pct, dry);
      h.axes().add("dissertation with binder 7-7.5", {xe * 0.3, xe, xe, xe * 0.3}, {7, 7, 7.5, 7.5}, Style::Markers);
      h.axes().add("dissertation without binder 3.6-4.8", {xe * 0.3, xe, xe, xe * 0.3}, {3.6, 3.6, 4.8, 4.8}, Style::Markers);
      h.axes().legend_corner = Corner::BottomRight;
      save(h, "fig3_23_leedass_coord");
    }
  }

  // Figures 4.4–4.13: temperature series.
  for (bool unconfined : {true, false}) {
    const int first = unconfined ? 4 : 9;
    const std::string test = unconfined ? "unconfined compression" : "constant P = 300 kPa";
    struct Panel {
      const char* stem;
      const char* what;
      Member y;
      const char* ylabel;
      Corner corner;
    };
    const Panel panels[] = {{"q", "deviatoric stress", &Curve::q_kPa, kQ, Corner::TopRight},
                            {"ev", "volumetric strain", &Curve::vol_strain_pct, kEv, Corner::TopLeft},
                            {"coord", "coordination number", &Curve::coord, "coordination number", Corner::TopRight},
                            {"dry", "dry (Type I) contacts", &Curve::type1, "Type I contacts", Corner::TopRight},
                            {"asphalt", "asphalt (Type II) contacts", &Curve::type2, "Type II contacts", Corner::TopRight}};
    for (int k = 0; k < 5; ++k) {
      Figure f = figure(fmt::format("Fig. 4.{}: {}, {} (ASBAL1995, {})", first + k, test, panels[k].what, seeds), kDev,
                        panels[k].ylabel);
      bool any = false;
      for (const auto& t : v.temperature) {
        const double T = t.T_C;
        // Rows every 10 cycles where the unconfined peak is (the first 400 test cycles), every 50 after.
        const Curve m = keep_rows(mean_of(v, [T, unconfined](const RunSpec& s) { return is_temperature(s, T, unconfined, false); }),
                                  [](long cy) { return cy < 5400 || cy % 50 == 0; });
        if (m.size() == 0) continue;
        any = true;
        add(f.axes(), fmt::format("{:.0f} C", T), m, &Curve::dev_strain_pct, panels[k].y);
      }
      f.axes().legend_corner = panels[k].corner;
      // Unconfined specimens come apart after the peak and their lateral strain runs on; show the
      // range of the constant-P figures.
      f.axes().xrange = std::make_pair(0.0, 14.0);
      if (any) save(f, fmt::format("fig4_{}_{}_{}", first + k, unconfined ? "unconfined" : "constp", panels[k].stem));
    }
  }

  // The rest period.
  {
    Figure f = figure("Rest period: constant-P loading, then the strain held", "cycles from the start of the rest", kQ);
    bool any = false;
    for (const Run* r : v.select([](const RunSpec& s) { return s.group == Group::Rest; })) {
      const Curve c = slice(r->test, r->spec.rest_start - 400, -1);
      std::vector<double> x;
      for (double cy : c.cycle) x.push_back(cy - static_cast<double>(r->spec.rest_start));
      f.axes().add(fmt::format("{:.0f} C binder, {}", r->spec.T_C, r->spec.exact ? "EXACT" : "ASBAL1995"), x, c.q_kPa);
      any = true;
    }
    if (any) save(f, "rest_q");
  }
  return save.files;
}

}  // namespace asbal::validation
