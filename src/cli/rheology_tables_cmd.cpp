// asbal rheology tables: Tables 4.1 and 4.2 and Appendix G recomputed from the AAB-1 data, each
// value beside the dissertation's printed one (text report on stdout; CSV, JSON, Markdown files).
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/rheology_binder.hpp"
#include "rheology/aab1.hpp"
#include "rheology/conversion.hpp"
#include "rheology/master_curve.hpp"
#include "rheology/prony.hpp"

namespace asbal::cli {

namespace rh = asbal::rheology;
namespace aab1 = asbal::rheology::aab1;
using json = nlohmann::ordered_json;

namespace {

struct TablesOpts {
  std::string out, data = kDefaultSweep;
  bool json = false;
  CLI::Option* data_opt = nullptr;
};

json pm_json(const rh::TwoParallelMaxwell& m) {
  return {{"Ei_Pa", m.Ei}, {"Vi_Pa_s", m.Vi}, {"Eii_Pa", m.Eii}, {"Vii_Pa_s", m.Vii}};
}
json burgers_json(const rh::Burgers& b) {
  return {{"E1_Pa", b.E1}, {"eta1_Pa_s", b.eta1}, {"E2_Pa", b.E2}, {"eta2_Pa_s", b.eta2}};
}
json row_json(double T, const std::string& source, const rh::TwoParallelMaxwell& m, const rh::Burgers& b) {
  return {{"temperature_C", T}, {"source", source}, {"two_maxwell", pm_json(m)}, {"burgers", burgers_json(b)}};
}

// Everything the report shows, computed once.
struct Report {
  std::string data_note;
  json j;
};

Report compute(const TablesOpts& o) {
  Report r;
  const auto data = load_sweep(o.data, o.data_opt->count() > 0, r.data_note);
  const auto law = aab1::shift_law();
  json& j = r.j;
  j["binder"] = "SHRP AAB-1 (tank)";
  j["data"] = r.data_note;
  j["units"] = "moduli Pa, viscosities Pa s, times s, temperatures C (Appendix G columns: MPa, MPa s)";

  json t41 = json::array();
  std::vector<double> temps;
  for (const auto& p : aab1::printed_table_4_1()) temps.push_back(p.T_C);
  const auto rows41 = aab1::table_4_1(law, aab1::reference_C, temps);
  for (std::size_t i = 0; i < rows41.size(); ++i)
    t41.push_back({{"temperature_C", rows41[i].T_C}, {"law", std::string(rows41[i].law)},
                   {"log_a_rel_Td", rows41[i].log_a_Td}, {"log_a_rel_25C", rows41[i].log_a_ref},
                   {"printed_rel_25C", aab1::printed_table_4_1()[i].log_a}});
  j["table_4_1"] = {{"Td_C", law.Td_C}, {"C1", law.C1}, {"C2", law.C2}, {"rows", t41}};

  json t42 = json::array();
  const auto appg = aab1::table_4_2_from_appendix_g(rh::Convention::pace);
  for (std::size_t i = 0; i < appg.size(); ++i) {
    const auto& p = aab1::printed_table_4_2()[i];
    t42.push_back(row_json(p.T_C, "printed", p.two_maxwell, p.burgers));
    t42.push_back(row_json(appg[i].T_C, "asbal_appendix_g_pace", appg[i].two_maxwell, appg[i].burgers));
    if (p.T_C == 5.0) {
      const auto m = aab1::table_4_2_5C_as_printed();
      t42.push_back(row_json(5.0, "asbal_appendix_g_pace_Eii_66.65MPa", m, rh::to_burgers(m)));
    }
  }

  json fits = json::array();
  for (const auto& g : aab1::appendix_g()) {
    const rh::Isotherm* iso = nullptr;
    for (const auto& i : data.isotherms)
      if (std::abs(i.temperature_C - g.T_C) < 1e-9) iso = &i;
    if (!iso)
      throw std::runtime_error(fmt::format("{}: no isotherm at {:g} C; the tables need 5, 15, 25 and 35 C",
                                           data.source, g.T_C));
    const auto pts = iso->extensional();
    if (pts.size() < 2 || pts[0].omega_rad_s == pts[1].omega_rad_s)
      throw std::runtime_error(fmt::format("{}: the {:g} C isotherm needs two different first frequencies", data.source,
                                           g.T_C));
    const auto e2 = rh::fit_prony_exact2(pts);
    const auto lsq = rh::fit_prony_lsq(pts, 2);
    double self_err = 0.0;  // max |fit − data| of E', E'' at the two fitted frequencies (MPa)
    for (std::size_t k = 0; k < 2; ++k) {
      const auto e = e2.complex_modulus(pts[k].omega_rad_s);
      self_err = std::max({self_err, std::abs(e.real() - pts[k].storage_Pa) / 1e6, std::abs(e.imag() - pts[k].loss_Pa) / 1e6});
    }
    const auto printed_series = rh::to_prony(aab1::appendix_g_two_maxwell(g, rh::Convention::strength), rh::Convention::strength);
    json derived = json::array();
    for (std::size_t k = 0; k < 2; ++k) {
      const double f = pts[k].omega_rad_s / (2.0 * std::numbers::pi);
      const auto ef = e2.complex_modulus(pts[k].omega_rad_s), ep = printed_series.complex_modulus(pts[k].omega_rad_s);
      derived.push_back({{"frequency_Hz", f},
                         {"storage_MPa_sweep", pts[k].storage_Pa / 1e6}, {"loss_MPa_sweep", pts[k].loss_Pa / 1e6},
                         {"storage_MPa_exact2", ef.real() / 1e6}, {"loss_MPa_exact2", ef.imag() / 1e6},
                         {"storage_MPa_appendix_g_strengths", ep.real() / 1e6}, {"loss_MPa_appendix_g_strengths", ep.imag() / 1e6},
                         {"storage_MPa_printed", g.storage_MPa[k]}, {"loss_MPa_printed", g.loss_MPa[k]}});
    }
    json units = json::array();
    for (std::size_t k = 0; k < 2; ++k) {
      const auto& t = e2.terms[k];
      units.push_back({{"unit", k + 1},
                       {"strength_MPa", t.strength_Pa / 1e6}, {"strength_MPa_printed", g.strength_MPa[k]},
                       {"time_s", t.time_s}, {"time_s_printed", g.time_s[k]},
                       {"E_MPa", 2.0 * t.strength_Pa / 1e6}, {"E_MPa_printed", g.E_MPa[k]},
                       {"V_MPa_s", 2.0 * t.viscosity_Pa_s() / 1e6}, {"V_MPa_s_printed", g.V_MPa_s[k]}});
    }
    fits.push_back({{"temperature_C", g.T_C}, {"units", units}, {"derived_moduli", derived},
                    {"exact2_max_error_MPa", self_err},
                    {"rms_relative_exact2", rh::rms_relative_residual(e2, pts)},
                    {"rms_relative_lsq", lsq.rms_relative}});
    for (const auto c : {rh::Convention::pace, rh::Convention::strength}) {
      const auto m2 = rh::to_two_parallel_maxwell(e2, c);
      t42.push_back(row_json(g.T_C, fmt::format("asbal_sweep_exact2_{}", to_string(c)), m2, rh::to_burgers(m2)));
      const auto ml = rh::to_two_parallel_maxwell(lsq.series, c);
      t42.push_back(row_json(g.T_C, fmt::format("asbal_sweep_lsq_{}", to_string(c)), ml, rh::to_burgers(ml)));
    }
  }
  j["table_4_2"] = t42;
  j["appendix_g"] = fits;
  j["note_5C"] =
      "The printed 5 C Burgers row (1.9e9, 1.4e9, 9.5e10, 1.8e10) follows from Eii = 66.65 MPa (printed 6.7e7 Pa), "
      "a decimal slip for Appendix G's 666.5 MPa; with 666.5 MPa the row is E1 2.51e9, eta1 1.42e9, E2 7.41e9, "
      "eta2 1.89e8.";
  j["note_convention"] =
      "Appendix G's E column is twice its mode strength; the strengths (E/2) and times V/E reproduce the measured "
      "moduli. Table 4.2 converted the E column, so its Burgers constants are twice the ones that reproduce the "
      "measured E* (convention 'pace' vs 'strength').";

  const auto ca = aab1::printed_master_curve();
  const auto caf = rh::fit_master_curve(data, law, aab1::reference_C, rh::MasterCurveKind::christensen_anderson);
  const auto pts25 = rh::build_master_curve(data, law, aab1::reference_C);
  const auto mis = rh::misfit(ca, pts25);
  json mc{{"printed", {{"Gg_Pa", ca.Gg_Pa}, {"omega_c_rad_s", ca.omega_c_rad_s}, {"R", ca.R()},
                       {"rms_log10_G", mis.rms_log10_G}, {"rms_phase_deg", mis.rms_phase_deg},
                       {"G_star_MPa_25C_10Hz", ca.G_star(2.0 * std::numbers::pi * 10.0) / 1e6},
                       {"phase_deg_25C_10Hz", ca.phase_deg(2.0 * std::numbers::pi * 10.0)}}},
          {"fitted", {{"Gg_Pa", caf.curve.Gg_Pa}, {"omega_c_rad_s", caf.curve.omega_c_rad_s}, {"R", caf.curve.R()},
                      {"rms_log10_G", caf.rms_log10_G}, {"rms_phase_deg", caf.rms_phase_deg},
                      {"G_star_MPa_25C_10Hz", caf.curve.G_star(2.0 * std::numbers::pi * 10.0) / 1e6},
                      {"phase_deg_25C_10Hz", caf.curve.phase_deg(2.0 * std::numbers::pi * 10.0)}}}};
  for (const auto& p : pts25)
    if (p.temperature_C == 25.0 && p.frequency_Hz == 10.0)
      mc["data_25C_10Hz"] = {{"G_star_MPa", p.G_star_Pa / 1e6}, {"phase_deg", p.phase_deg}};
  j["master_curve_ca"] = mc;
  return r;
}

const json& find_row(const json& t42, double T, const std::string& source) {
  for (const auto& r : t42)
    if (r["temperature_C"].get<double>() == T && r["source"].get<std::string>() == source) return r;
  throw std::logic_error("table 4.2 row missing: " + source);
}

std::string pm_cells(const json& r, int sig) {
  const auto& m = r["two_maxwell"];
  const auto& b = r["burgers"];
  return fmt::format("{:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8}", sci(m["Ei_Pa"].get<double>(), sig),
                     sci(m["Vi_Pa_s"].get<double>(), sig), sci(m["Eii_Pa"].get<double>(), sig),
                     sci(m["Vii_Pa_s"].get<double>(), sig), sci(b["E1_Pa"].get<double>(), sig),
                     sci(b["eta1_Pa_s"].get<double>(), sig), sci(b["E2_Pa"].get<double>(), sig),
                     sci(b["eta2_Pa_s"].get<double>(), sig));
}

std::string text_report(const Report& rep) {
  const json& j = rep.j;
  std::string s;
  auto out = [&s](const std::string& line) { s += line + "\n"; };
  out("asbal rheology tables: SHRP binder AAB-1 (tank), Chang (1995) Chapter 4 and Appendix G, recomputed");
  out(fmt::format("data: {}", rep.data_note));
  out("");
  const auto& t41 = j["table_4_1"];
  out(fmt::format("Table 4.1  log a(T) relative to 25 C (WLF above Td = {:g} C, C1 {:g}, C2 {:g}; Arrhenius below)",
                  t41["Td_C"].get<double>(), t41["C1"].get<double>(), t41["C2"].get<double>()));
  out(fmt::format("  {:>6} {:>5} {:>9} {:>11} {:>8}", "T (C)", "law", "rel. Td", "rel. 25 C", "printed"));
  for (const auto& r : t41["rows"])
    out(fmt::format("  {:>6g} {:>5} {:>9.3f} {:>11.2f} {:>8.1f}", r["temperature_C"].get<double>(),
                    r["law"].get<std::string>(), r["log_a_rel_Td"].get<double>(), r["log_a_rel_25C"].get<double>(),
                    r["printed_rel_25C"].get<double>()));
  out("");
  out("Table 4.2  two-parallel-Maxwell -> Burgers (Pa, Pa s), from Appendix G's E and V as the dissertation did");
  out(fmt::format("  {:>5} {:<8} {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8}", "T (C)", "", "Ei", "Vi", "Eii",
                  "Vii", "E1", "eta1", "E2", "eta2"));
  const auto& t42 = j["table_4_2"];
  for (const auto& g : aab1::appendix_g()) {
    out(fmt::format("  {:>5g} {:<8} {}", g.T_C, "asbal", pm_cells(find_row(t42, g.T_C, "asbal_appendix_g_pace"), 3)));
    out(fmt::format("  {:>5} {:<8} {}", "", "printed", pm_cells(find_row(t42, g.T_C, "printed"), 2)));
    if (g.T_C == 5.0)
      out(fmt::format("  {:>5} {:<8} {}", "", "Eii/10",
                      pm_cells(find_row(t42, g.T_C, "asbal_appendix_g_pace_Eii_66.65MPa"), 3)));
  }
  out("  5 C: the printed row follows from Eii = 66.65 MPa (printed 6.7e7 Pa), a decimal slip for Appendix G's");
  out("       666.5 MPa (row 'Eii/10'); with 666.5 MPa (row 'asbal'): E1 2.51e9, eta1 1.42e9, E2 7.41e9, eta2 1.89e8.");
  out("");
  out("Appendix G  exact two-frequency fit (E', E'' at 10 and 5 Hz) of the sweep beside PACE's printed output");
  out(fmt::format("  {:>5} {:>4} {:>17} {:>19} {:>17} {:>17}", "T (C)", "unit", "strength MPa", "time s",
                  "E = 2 str. MPa", "V MPa s"));
  for (const auto& f : j["appendix_g"])
    for (const auto& u : f["units"])
      out(fmt::format("  {:>5g} {:>4} {:>8.1f} / {:<6.1f} {:>8.5f} / {:<8.5f} {:>8.1f} / {:<6.1f} {:>8.4g} / {:<6.4g}",
                      f["temperature_C"].get<double>(), u["unit"].get<int>(), u["strength_MPa"].get<double>(),
                      u["strength_MPa_printed"].get<double>(), u["time_s"].get<double>(),
                      u["time_s_printed"].get<double>(), u["E_MPa"].get<double>(), u["E_MPa_printed"].get<double>(),
                      u["V_MPa_s"].get<double>(), u["V_MPa_s_printed"].get<double>()));
  double self = 0.0, appg = 0.0;
  std::string rms_e2, rms_lsq;
  for (const auto& f : j["appendix_g"]) {
    self = std::max(self, f["exact2_max_error_MPa"].get<double>());
    for (const auto& d : f["derived_moduli"])
      appg = std::max({appg, std::abs(d["storage_MPa_appendix_g_strengths"].get<double>() - d["storage_MPa_printed"].get<double>()),
                       std::abs(d["loss_MPa_appendix_g_strengths"].get<double>() - d["loss_MPa_printed"].get<double>())});
    rms_e2 += fmt::format("{}{:.2f}", rms_e2.empty() ? "" : "/", f["rms_relative_exact2"].get<double>());
    rms_lsq += fmt::format("{}{:.2f}", rms_lsq.empty() ? "" : "/", f["rms_relative_lsq"].get<double>());
  }
  out(fmt::format("  the fit matches the sweep's E', E'' at 10 and 5 Hz to {:.1e} MPa; Appendix G's strengths and", self));
  out(fmt::format("  times match its derived E', E'' to {:.2f} MPa, its E column gives twice them. Differences from", appg));
  out("  PACE come from the sweep's phases printed to 0.1 deg (PACE used 2 decimals, e.g. 9.35 for 9.3).");
  out(fmt::format("  all-frequency rms relative misfit, 5/15/25/35 C: exact2 {}, least squares {}", rms_e2, rms_lsq));
  out("");
  out("Burgers from the sweep (exact2): 'strength' reproduces the measured moduli; 'pace' (x2) is Table 4.2's reading");
  out(fmt::format("  {:>5} {:<9} {:>9} {:>9} {:>9} {:>9}", "T (C)", "", "E1", "eta1", "E2", "eta2"));
  for (const auto& g : aab1::appendix_g())
    for (const char* c : {"strength", "pace"}) {
      const auto& b = find_row(t42, g.T_C, fmt::format("asbal_sweep_exact2_{}", c))["burgers"];
      out(fmt::format("  {:>5} {:<9} {:>9} {:>9} {:>9} {:>9}", std::string(c) == "strength" ? fmt::format("{:g}", g.T_C) : "",
                      c, sci(b["E1_Pa"].get<double>()), sci(b["eta1_Pa_s"].get<double>()),
                      sci(b["E2_Pa"].get<double>()), sci(b["eta2_Pa_s"].get<double>())));
    }
  out("");
  const auto& mc = j["master_curve_ca"];
  const auto& p = mc["printed"];
  const auto& fi = mc["fitted"];
  out(fmt::format("Master curve: the printed CA parameters (Gg {} Pa, wc {} rad/s, R {:.2f}, wc read at 25 C) do not",
                  sci(p["Gg_Pa"].get<double>()), sci(p["omega_c_rad_s"].get<double>(), 5), p["R"].get<double>()));
  std::string data25 = "-";
  if (mc.contains("data_25C_10Hz"))
    data25 = fmt::format("{:.0f} MPa, {:.1f} deg", mc["data_25C_10Hz"]["G_star_MPa"].get<double>(),
                         mc["data_25C_10Hz"]["phase_deg"].get<double>());
  out(fmt::format("  reproduce the data: at 25 C, 10 Hz they give |G*| {:.0f} MPa, delta {:.1f} deg; measured {}.",
                  p["G_star_MPa_25C_10Hz"].get<double>(), p["phase_deg_25C_10Hz"].get<double>(), data25));
  out(fmt::format("  CA fitted to all isotherms shifted to 25 C: Gg {} Pa, wc {} rad/s, R {:.3f}", sci(fi["Gg_Pa"].get<double>()),
                  sci(fi["omega_c_rad_s"].get<double>()), fi["R"].get<double>()));
  out(fmt::format("  (rms misfit {:.3f} decades in |G*|, {:.1f} deg; printed: {:.3f} decades, {:.1f} deg).",
                  fi["rms_log10_G"].get<double>(), fi["rms_phase_deg"].get<double>(), p["rms_log10_G"].get<double>(),
                  p["rms_phase_deg"].get<double>()));
  return s;
}

std::string csv_table_4_1(const json& j) {
  std::string s = "temperature_C,law,log_a_rel_Td,log_a_rel_25C,printed_rel_25C\n";
  for (const auto& r : j["table_4_1"]["rows"])
    s += fmt::format("{:g},{},{:.6f},{:.6f},{:.1f}\n", r["temperature_C"].get<double>(), r["law"].get<std::string>(),
                     r["log_a_rel_Td"].get<double>(), r["log_a_rel_25C"].get<double>(),
                     r["printed_rel_25C"].get<double>());
  return s;
}

std::string csv_table_4_2(const json& j) {
  std::string s = "temperature_C,source,Ei_Pa,Vi_Pa_s,Eii_Pa,Vii_Pa_s,E1_Pa,eta1_Pa_s,E2_Pa,eta2_Pa_s\n";
  for (const auto& r : j["table_4_2"]) {
    const auto& m = r["two_maxwell"];
    const auto& b = r["burgers"];
    s += fmt::format("{:g},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n", r["temperature_C"].get<double>(),
                     r["source"].get<std::string>(), m["Ei_Pa"].get<double>(), m["Vi_Pa_s"].get<double>(),
                     m["Eii_Pa"].get<double>(), m["Vii_Pa_s"].get<double>(), b["E1_Pa"].get<double>(),
                     b["eta1_Pa_s"].get<double>(), b["E2_Pa"].get<double>(), b["eta2_Pa_s"].get<double>());
  }
  return s;
}

std::string csv_appendix_g(const json& j) {
  std::string s =
      "temperature_C,unit,strength_MPa,strength_MPa_printed,time_s,time_s_printed,E_MPa,E_MPa_printed,V_MPa_s,"
      "V_MPa_s_printed\n";
  for (const auto& f : j["appendix_g"])
    for (const auto& u : f["units"])
      s += fmt::format("{:g},{},{:.6g},{:g},{:.6g},{:g},{:.6g},{:g},{:.6g},{:g}\n", f["temperature_C"].get<double>(),
                       u["unit"].get<int>(), u["strength_MPa"].get<double>(), u["strength_MPa_printed"].get<double>(),
                       u["time_s"].get<double>(), u["time_s_printed"].get<double>(), u["E_MPa"].get<double>(),
                       u["E_MPa_printed"].get<double>(), u["V_MPa_s"].get<double>(), u["V_MPa_s_printed"].get<double>());
  return s;
}

std::string markdown(const json& j) {
  std::string s = "# AAB-1 binder tables (asbal beside Chang 1995)\n\n";
  s += fmt::format("Data: {}\n\n## Table 4.1: log a(T) relative to 25 °C\n\n", j["data"].get<std::string>());
  s += "| T (°C) | law | rel. Td | rel. 25 °C (asbal) | printed |\n|---|---|---|---|---|\n";
  for (const auto& r : j["table_4_1"]["rows"])
    s += fmt::format("| {:g} | {} | {:.3f} | {:.2f} | {:.1f} |\n", r["temperature_C"].get<double>(),
                     r["law"].get<std::string>(), r["log_a_rel_Td"].get<double>(), r["log_a_rel_25C"].get<double>(),
                     r["printed_rel_25C"].get<double>());
  s += "\n## Table 4.2: two-parallel-Maxwell → Burgers (Pa, Pa·s), from Appendix G's E and V\n\n";
  s += "| T (°C) | source | Ei | Vi | Eii | Vii | E1 | η1 | E2 | η2 |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : j["table_4_2"]) {
    const auto src = r["source"].get<std::string>();
    if (src.rfind("asbal_sweep", 0) == 0) continue;
    const auto& m = r["two_maxwell"];
    const auto& b = r["burgers"];
    const int sig = src == "printed" ? 2 : 3;
    s += fmt::format("| {:g} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r["temperature_C"].get<double>(), src,
                     sci(m["Ei_Pa"].get<double>(), sig), sci(m["Vi_Pa_s"].get<double>(), sig),
                     sci(m["Eii_Pa"].get<double>(), sig), sci(m["Vii_Pa_s"].get<double>(), sig),
                     sci(b["E1_Pa"].get<double>(), sig), sci(b["eta1_Pa_s"].get<double>(), sig),
                     sci(b["E2_Pa"].get<double>(), sig), sci(b["eta2_Pa_s"].get<double>(), sig));
  }
  s += "\n" + j["note_5C"].get<std::string>() + "\n\n" + j["note_convention"].get<std::string>() + "\n";
  return s;
}

void run_tables(const TablesOpts& o) {
  const auto rep = compute(o);
  if (o.json)
    fmt::print("{}\n", rep.j.dump(2));
  else
    fmt::print("{}", text_report(rep));
  if (o.out.empty()) return;
  std::filesystem::create_directories(o.out);
  const std::filesystem::path dir(o.out);
  const std::pair<const char*, std::string> files[] = {
      {"table_4_1.csv", csv_table_4_1(rep.j)},     {"table_4_2.csv", csv_table_4_2(rep.j)},
      {"appendix_g_fit.csv", csv_appendix_g(rep.j)}, {"rheology_tables.json", rep.j.dump(2) + "\n"},
      {"rheology_tables.md", markdown(rep.j)}};
  std::string names;
  for (const auto& [name, text] : files) {
    write_file_atomic((dir / name).string(), text);
    names += fmt::format("{}{}", names.empty() ? "" : ", ", name);
  }
  if (!o.json) fmt::print("\nwrote {}/{{{}}}\n", o.out, names);
}

}  // namespace

void add_rheology_tables_command(CLI::App& rheology) {
  auto o = std::make_shared<TablesOpts>();
  auto* sub = rheology.add_subcommand(
      "tables", "Reproduce Tables 4.1 and 4.2 and Appendix G's two-Maxwell fits for binder AAB-1, each asbal value "
                "beside the dissertation's printed one");
  sub->add_option("--out", o->out,
                  "directory to write table_4_1.csv, table_4_2.csv, appendix_g_fit.csv, rheology_tables.json and "
                  "rheology_tables.md (created if needed)");
  o->data_opt = sub->add_option("--data", o->data,
                                "frequency-sweep CSV with isotherms at 5, 15, 25, 35 C; if left at its default and "
                                "absent, the built-in copy of Appendix G's data is used")
                    ->capture_default_str();
  sub->add_flag("--json", o->json, "print the JSON document on stdout instead of the text report");
  sub->footer("Table 4.2 sources: printed; asbal from Appendix G's E, V (the dissertation's route); asbal from an "
              "exact2 or least-squares fit of the sweep, in the 'pace' (E = 2 x strength) and 'strength' "
              "conventions.\nColumn units are in the column names (Pa, Pa_s, MPa, s, C).");
  sub->callback([o] { run_tables(*o); });
}

}  // namespace asbal::cli
