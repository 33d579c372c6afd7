// The temperature commands (BMODEL, ISOTHERMS, COHLAW, EXPANSION, TEMPERATURE): the constants they set
// against the rheology toolkit's functions called here, and their refusals of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "dem/contact_areas.hpp"
#include "rheology/binder_model.hpp"
#include "rheology/conversion.hpp"
#include "rheology/prony.hpp"
#include "test_support.hpp"
#include "validation/temperature_inputs.hpp"

namespace asbal::deck {
namespace {

namespace fs = std::filesystem;
using testing::scratch_dir;
using testing::small_deck_head;
using testing::write_text;

const std::string kSource = ASBAL_SOURCE_DIR;
const std::string kSweep = kSource + "/data/aab1_frequency_sweep.csv";
const std::string kModel = kSource + "/data/aab1_binder_model.json";

// Runs the deck (written as DIR/t.dat) and returns a copy of the engine at its end.
dem::Engine run_deck(const std::string& text, const std::string& dir) {
  write_text(dir + "/t.dat", text);
  const Deck d = parse_deck_file(dir + "/t.dat");
  RunOptions o;
  o.out_dir = dir;
  o.quiet = true;
  Interpreter in(d, o);
  in.run();
  return *in.engine();
}

// The message of the error the deck stops with (parse or run), or "" when it runs.
std::string error_of(const std::string& text, const std::string& dir) {
  try {
    run_deck(text, dir);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

// The dissertation's route at 25 °C: the isotherm's 2PM fit (exact at 10 and 5 Hz, PACE's convention)
// as a Burgers element, the same doubles as the validation's inputs and as the rheology chain here.
TEST(DeckTemperature, IsothermsGiveTheDissertationsBurgersExactly) {
  const std::string dir = scratch_dir("iso");
  const dem::Engine e = run_deck(small_deck_head() + "ISOTHERMS " + kSweep + " 1 1 LN=1 LS=1\nTEMPERATURE 25 BINDER\n", dir);
  const auto sweep = rheology::read_sweep_file(kSweep);
  const rheology::Burgers want = rheology::to_burgers(rheology::to_two_parallel_maxwell(
      rheology::fit_prony_exact2(sweep.at(25).extensional()), rheology::Convention::pace));
  const rheology::Burgers inputs = validation::temperature_inputs(sweep, 25).burgers;
  const auto& p = e.surface_pair(1, 1);
  for (const auto* b : {&p.bn, &p.bs}) {
    EXPECT_EQ(b->E1, want.E1);
    EXPECT_EQ(b->eta1, want.eta1);
    EXPECT_EQ(b->E2, want.E2);
    EXPECT_EQ(b->eta2, want.eta2);
    EXPECT_EQ(b->E1, inputs.E1);
    EXPECT_EQ(b->eta2, inputs.eta2);
  }
  EXPECT_NEAR(p.bn.E1, 8.72e8, 0.01 * 8.72e8);  // Table 4.2 at 25 °C, to its 3 digits
  EXPECT_EQ(p.kn, 2e8);                         // NORMAL's aggregate spring kept
  EXPECT_EQ(p.ks, 1e8);
  EXPECT_FALSE(p.pn.active());
}

TEST(DeckTemperature, LengthsMasticAndDigitsScaleTheMaterialConstants) {
  const std::string dir = scratch_dir("scale");
  const dem::Engine e =
      run_deck(small_deck_head() + "ISOTHERMS " + kSweep + " 1 1 LN=2 LS=0.5 MASTIC=3 DIGITS=2\nTEMPERATURE 15 B\n", dir);
  const rheology::Burgers m = validation::temperature_inputs(rheology::read_sweep_file(kSweep), 15).burgers;
  auto two_digits = [](double x) { return std::stod(fmt::format("{:.1e}", x)); };
  const auto& p = e.surface_pair(1, 1);
  EXPECT_EQ(p.bn.E1, two_digits(3 * m.E1) * 2);
  EXPECT_EQ(p.bs.E1, two_digits(3 * m.E1) * 0.5);
  EXPECT_EQ(p.bn.eta2, two_digits(3 * m.eta2) * 2);
  EXPECT_NEAR(p.bn.E1, 2 * 3 * 1.53e9, 0.05 * 2 * 3 * 1.53e9);  // Table 4.2 at 15 °C
}

// DIGITS=6 and DECIMALS=6 give the validation decks the doubles that its decks had written in before
// the temperature commands ("{:.5e}" binder constants, "{:.6f}" radii), at every temperature.
TEST(DeckTemperature, RoundingGivesThePrintedConstantsBack) {
  const auto sweep = rheology::read_sweep_file(kSweep);
  for (double T : {5.0, 15.0, 25.0, 35.0}) {
    const std::string deck = fmt::format(
        "START 100 100 100 8 20 0\nr\nEXPANSION 14.4E-6 25 DECIMALS=6\nRAD 10 1\nRAD 15 2\nTEMPERATURE {} RADII\n"
        "NO 2E8 1 1 2E6 2E5 2E4 2E2\nSH 1E8 1 1 2E6 2E5 2E4 2E2\nISOTHERMS {} LN=1 LS=1 DIGITS=6\nTEMPERATURE {} BINDER\n",
        T, kSweep, T);
    const dem::Engine e = run_deck(deck, scratch_dir(fmt::format("round{}", T)));
    const validation::TemperatureInputs t = validation::temperature_inputs(sweep, T);
    auto printed = [](double x) { return std::stod(fmt::format("{:.5e}", x)); };
    const auto& b = e.surface_pair(1, 1).bn;
    EXPECT_EQ(b.E1, printed(t.burgers.E1)) << T;
    EXPECT_EQ(b.eta1, printed(t.burgers.eta1)) << T;
    EXPECT_EQ(b.E2, printed(t.burgers.E2)) << T;
    EXPECT_EQ(b.eta2, printed(t.burgers.eta2)) << T;
    EXPECT_EQ(e.size_type(1).radius, std::stod(fmt::format("{:.6f}", t.r1_mm))) << T;
    EXPECT_EQ(e.size_type(2).radius, std::stod(fmt::format("{:.6f}", t.r2_mm))) << T;
  }
}

// The model's Prony terms at T: times × 10^log a(T) (the file's free shift table), strengths as given.
TEST(DeckTemperature, PronyTimesAreShiftedByTheModelsShiftFactor) {
  const std::string dir = scratch_dir("prony");
  fs::copy_file(kModel, dir + "/binder.json");  // a relative name: beside the deck
  const dem::Engine e = run_deck(small_deck_head() + "BMODEL binder.json 1 1 LN=1 LS=0.25\nTEMPERATURE 15 BINDER\n", dir);
  nlohmann::json j;
  std::ifstream(kModel) >> j;
  double log_a = NAN;
  for (const auto& p : j["shift"]["free"])
    if (p["T_C"].get<double>() == 15) log_a = p["log_a"].get<double>();
  ASSERT_TRUE(std::isfinite(log_a));
  const auto& terms = j["prony"];
  const auto& p = e.surface_pair(1, 1);
  ASSERT_EQ(p.pn.n, static_cast<int>(terms.size()));
  ASSERT_EQ(p.ps.n, p.pn.n);
  for (int k = 0; k < p.pn.n; ++k) {
    const double tau = terms[static_cast<std::size_t>(k)]["tau_s"].get<double>();
    const double E = terms[static_cast<std::size_t>(k)]["E_Pa"].get<double>();
    EXPECT_NEAR(p.pn.tau[static_cast<std::size_t>(k)] / tau, std::pow(10.0, log_a), 1e-12 * std::pow(10.0, log_a)) << k;
    EXPECT_EQ(p.pn.k[static_cast<std::size_t>(k)], E) << k;
    EXPECT_EQ(p.ps.k[static_cast<std::size_t>(k)], E * 0.25) << k;
  }
  EXPECT_EQ(p.pn.k_inf, 0);
}

// 27 spheres (radius 5) on a cubic lattice 10.1 apart, every gap 0.1 < Lmin 0.4: 81 Type II contacts
// that only the binder loads, compressed at a constant rate from rest.
std::string lattice_deck(const std::string& temperatures) {
  std::string d = "START 30.3 30.3 30.3 8 27 0\nlattice\nRAD 5 1\n";
  for (double x : {5.05, 15.15, 25.25})
    for (double y : {5.05, 15.15, 25.25})
      for (double z : {5.05, 15.15, 25.25}) d += fmt::format("CREATE {} {} {} 1 1\n", x, y, z);
  return d + "NO 2E8 1 1 2E6 2E5 2E4 2E2\nSH 1E8 1 1 2E6 2E5 2E4 2E2\nCOHE 0 1 1 0 0.4\nDENS 1000 1\nFRAC 0.05\n"
             "GRID -1E-2 -1E-2 -1E-2 0 0 0\nCONSTANTS FILM\nBMODEL " + kModel + " 1 1\n" + temperatures;
}

// Through the engine's Prony element: at T each branch, driven from rest at the closing velocity
// v = ed·D, carries (A_pap/Lmin) k τ a v (1 − e^(−t/(a τ))) with a = 10^log a(T) of the file, so the mean
// stress is −81 f D/(3 V). The cell's shrinking (0.6 % in D, 1.9 % in V) is what the 1.5 % allows.
TEST(DeckTemperature, PronyBinderAtTwoTemperaturesThroughTheEngine) {
  nlohmann::json j;
  std::ifstream(kModel) >> j;
  auto log_a = [&](double T) -> double {
    for (const auto& p : j["shift"]["free"])
      if (p["T_C"].get<double>() == T) return p["log_a"].get<double>();
    return NAN;
  };
  std::map<double, double> s0;
  for (double T : {15.0, 35.0}) {
    const dem::Engine e = run_deck(lattice_deck(fmt::format("TEMPERATURE {} BINDER\nC 1000\n", T)),
                                   scratch_dir(fmt::format("lattice{}", T)));
    const dem::Measurement m = e.measure();
    ASSERT_EQ(m.n_contacts, 81);
    const double a = std::pow(10.0, log_a(T)), v = 1e-2 * 10.1, area_per_lmin = dem::binder_area(5, 5, 0.4) / 0.4;
    double f = 0;
    for (const auto& p : j["prony"]) {
      const double k = p["E_Pa"].get<double>(), tau = p["tau_s"].get<double>() * a;
      f += area_per_lmin * k * tau * v * -std::expm1(-m.time / tau);
    }
    const double want = -81 * f * 10.1 / (3 * 30.3 * 30.3 * 30.3);
    EXPECT_NEAR(m.s0 / want, 1, 0.015) << T << " °C: s0 " << m.s0 << ", the element's " << want;
    s0[T] = m.s0;
  }
  EXPECT_GT(s0[15] / s0[35], 7);  // the binder is about 8 times stiffer at 15 °C at this rate
  // one deck, one specimen, two temperatures: the times follow the last TEMPERATURE
  const dem::Engine e = run_deck(lattice_deck("TEMPERATURE 15\nC 500\nTEMPERATURE 35\nC 500\n"), scratch_dir("both"));
  const auto& terms = j["prony"];
  for (std::size_t k = 0; k < terms.size(); ++k)
    EXPECT_NEAR(e.surface_pair(1, 1).pn.tau[k] / terms[k]["tau_s"].get<double>(), std::pow(10.0, log_a(35)),
                1e-12 * std::pow(10.0, log_a(35)));
  EXPECT_TRUE(std::isfinite(e.measure().s0));
  EXPECT_LT(e.measure().s0, 0);
}

// CONSTANTS FILM: the moduli go to the engine in Pa (it takes A_pap/Lmin, and E/3 in shear).
TEST(DeckTemperature, FilmModeGivesTheModuliInPascal) {
  const std::string dir = scratch_dir("film");
  const dem::Engine e =
      run_deck(small_deck_head() + "CONSTANTS FILM\nBMODEL " + kModel + "\nTEMPERATURE 25\n", dir);  // every pair with a binder
  const auto model = rheology::read_binder_model(kModel);
  const auto& p = e.surface_pair(1, 1);
  ASSERT_EQ(p.pn.n, static_cast<int>(model.prony.terms.size()));
  for (int k = 0; k < p.pn.n; ++k) {
    EXPECT_EQ(p.pn.k[static_cast<std::size_t>(k)], model.prony.terms[static_cast<std::size_t>(k)].strength_Pa);
    EXPECT_EQ(p.ps.k[static_cast<std::size_t>(k)], p.pn.k[static_cast<std::size_t>(k)]);
    EXPECT_EQ(p.pn.tau[static_cast<std::size_t>(k)], model.prony.terms[static_cast<std::size_t>(k)].time_s);  // at Tref
  }
  const std::string err = error_of(
      small_deck_head() + "CONSTANTS FILM\nBMODEL " + kModel + " 1 1 LN=1 LS=1\nTEMPERATURE 25\n", scratch_dir("film_ln"));
  EXPECT_NE(err.find("t.dat:15:"), std::string::npos) << err;
  EXPECT_NE(err.find("LN and LS are for CONSTANTS AS-GIVEN"), std::string::npos) << err;
}

TEST(DeckTemperature, CohesionAndRadiiFollowTheirLaws) {
  const std::string dir = scratch_dir("laws");
  const std::string deck = "START 40 40 40 8 20 0\nlaws\nEXPANSION 2E-5 20\nRAD 5 1\nRAD 4 2\nGEN 6 1 1\nGEN 6 2 1\n"
                           "NO 2E8 1 1 2E6 2E5 2E4 2E2\nSH 1E8 1 1 2E6 2E5 2E4 2E2\nCOHE 3 1 1 1E5 0.4\nDENS 1000 1\n"
                           "DENS 1000 2\nCOHLAW 2E5 1 1 30 8\nTEMPERATURE 5 COHESION RADII\nC 1\n";
  const dem::Engine e = run_deck(deck, dir);
  const auto& p = e.surface_pair(1, 1);
  EXPECT_NEAR(p.coh_a, 2e5 * std::pow(10.0, 25.0 / 8), 1e-12 * p.coh_a);  // 25 °C below 30: 10^(25/8) up
  EXPECT_EQ(p.coh_p, 3);     // kept
  EXPECT_EQ(p.lmin, 0.4);    // kept
  EXPECT_EQ(p.bn.E1, 2e6);   // BINDER not asked for
  const double f = 1 + 2e-5 * (5 - 20);
  EXPECT_NEAR(e.size_type(1).radius, 5 * f, 1e-15 * 5);
  EXPECT_NEAR(e.size_type(2).radius, 4 * f, 1e-15 * 4);
  EXPECT_NEAR(e.particles().radius[0], 5 * f, 1e-15 * 5);  // the particles expand at the next CYCLE
  EXPECT_LT(e.size_type(1).radius, 5);
  // DECIMALS: the radii as a deck printing them to so many places would give them
  auto deck_with = [](const char* settings) {
    return fmt::format("START 40 40 40 8 20 0\nd\nEXPANSION 1E-5 25{}\nRAD 5 1\nTEMPERATURE 5 RADII\n", settings);
  };
  EXPECT_EQ(run_deck(deck_with(" DECIMALS=2"), scratch_dir("decimals")).size_type(1).radius, 5.0);  // 4.999 to 2 places
  EXPECT_NEAR(run_deck(deck_with(""), scratch_dir("exact")).size_type(1).radius, 4.999, 1e-14);
}

// Every refusal names the deck's file and line.
TEST(DeckTemperature, BadInputIsAnErrorNamingFileAndLine) {
  const std::string head = small_deck_head();  // 12 lines
  auto expect = [&](const std::string& tail, const std::string& line, const std::vector<std::string>& words) {
    const std::string dir = scratch_dir("bad");
    const std::string e = error_of(head + tail, dir);
    EXPECT_NE(e.find(dir + "/t.dat:" + line + ":"), std::string::npos) << e;
    for (const auto& w : words) EXPECT_NE(e.find(w), std::string::npos) << "'" << w << "' not in: " << e;
  };
  expect("BMODEL " + kModel + " 1 1 LN=1 LS=1\nTEMPERATURE 40\n", "14", {"40", "outside", "5 to 35"});
  expect("TEMPERATURE 25\n", "13", {"no binder model", "BMODEL or ISOTHERMS"});
  expect("ISOTHERMS " + kSweep + " 1 1 LN=1 LS=1\nTEMPERATURE 20\n", "14", {"20", "5", "35"});
  expect("BMODEL nowhere.json\n", "13", {"nowhere.json", "cannot"});
  expect("BMODEL " + kModel + " 1 1\nTEMPERATURE 25\n", "14", {"CONSTANTS FILM", "LN=1 LS=1"});
  expect("TEMPERATURE 300\n", "13", {"expected a temperature -100 … 250"});
  expect("BMODEL " + kModel + " 1 1 DIGITS=0\n", "13", {"DIGITS = 0", "1-17"});
  expect("BMODEL " + kModel + " 1 1 LN=1\n", "13", {"both LN and LS"});
  expect("BMODEL " + kModel + " 1 1 FOO=1\n", "13", {"unknown setting 'FOO'", "LN, LS, MASTIC, DIGITS"});
  expect("BMODEL " + kModel + " 1\n", "13", {"missing argument 'jsurf'"});
  expect("COHLAW 1E5 1 1 25 0.5\n", "13", {"decade = 0.5"});
  expect("EXPANSION 1 25\n", "13", {"alpha = 1"});
  expect("TEMPERATURE 25 COHESION\n", "13", {"COHLAW"});
  expect("TEMPERATURE 25 RADII\n", "13", {"EXPANSION"});
  expect("BMODEL " + kModel + " 1 1 LN=1 LS=1\nTEMPERATURE 25 SOMETHING\n", "14", {"BINDER, COHESION, RADII"});
  // no pair with a binder yet
  const std::string dir = scratch_dir("nobinder");
  const std::string e = error_of("START 40 40 40 8 20 0\nt\nBMODEL " + kModel + "\n", dir);
  EXPECT_NE(e.find("t.dat:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("no surface pair has a binder"), std::string::npos) << e;
}

// A binder file that is malformed, has a negative term, or more terms than the engine's element: the
// error names the deck's line and the file (and the file's line where there is one).
TEST(DeckTemperature, BadBinderFilesNameTheFileAndItsLine) {
  const std::string dir = scratch_dir("files");
  write_text(dir + "/broken.json", "{\n  \"format\": \"asbal-binder\",\n  \"version\": 1,\n  oops\n}\n");
  auto model = [](const std::string& terms) {
    return "{\n\"format\": \"asbal-binder\",\n\"version\": 1,\n\"kind\": \"prony\",\n\"reference_C\": 25,\n\"prony\": [\n" +
           terms + "],\n\"shift\": {\"law\": \"wlf\", \"Td_C\": 25, \"C1\": 10, \"C2_C\": 100}\n}\n";
  };
  write_text(dir + "/negative.json", model("{\"E_Pa\": 1e6, \"tau_s\": 1},\n{\"E_Pa\": -5, \"tau_s\": 0.1}\n"));
  std::string many;
  for (int k = 0; k < 33; ++k) many += fmt::format("{}{{\"E_Pa\": 1e6, \"tau_s\": {}}}\n", k ? "," : "", std::pow(10.0, -k / 4.0));
  write_text(dir + "/many.json", model(many));
  auto run = [&](const std::string& file) {
    return error_of(small_deck_head() + "BMODEL " + file + " 1 1 LN=1 LS=1\n", dir);
  };
  const std::string broken = run("broken.json"), negative = run("negative.json"), over = run("many.json");
  EXPECT_NE(broken.find("t.dat:13:"), std::string::npos) << broken;
  EXPECT_NE(broken.find("broken.json:4"), std::string::npos) << broken;
  EXPECT_NE(negative.find("negative.json:8"), std::string::npos) << negative;  // the line of the -5
  EXPECT_NE(negative.find("positive"), std::string::npos) << negative;
  EXPECT_NE(over.find("many.json"), std::string::npos) << over;
  EXPECT_NE(over.find("33 terms"), std::string::npos) << over;
  EXPECT_NE(over.find("at most 32"), std::string::npos) << over;
}

}  // namespace
}  // namespace asbal::deck
