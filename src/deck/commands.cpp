#include "deck/commands.hpp"

#include <algorithm>
#include <array>

namespace asbal::deck {
namespace {

constexpr Keyword kAll[] = {{"ALL", "A"}};
constexpr Keyword kLogStart[] = {{"LOG", "LOG"}};
constexpr Keyword kSeed[] = {{"SEED", "S"}};
constexpr Keyword kStrain[] = {{"STRAIN", "ST"}};
constexpr Keyword kOnOff[] = {{"ON", "ON"}, {"OFF", "OF"}};
constexpr Keyword kPrint[] = {{"BALLS", "B"},   {"CHIST", "CH"}, {"CONTACTS", "CO"},
                              {"ENTRIES", "E"}, {"GRID", "G"},   {"INFO", "I"},
                              {"MAP", "M"},     {"PARTITIONS", "P"}, {"STRESS", "S"},
                              {"ALL", "A"},     {"GAP", "GA"}};
constexpr Keyword kPlot[] = {{"BOUND", "BO"}, {"DISKS", "D"},    {"FORCES", "F"},
                             {"RDISP", "R"},  {"ROTATION", "RO"}, {"SAVE", "S"},
                             {"VELOCITY", "V"}, {"WALL", "W"},    {"WCAP", "WC"}};
constexpr Keyword kProbe[] = {{"E11", "E11"}, {"E22", "E22"}, {"E33", "E33"},
                              {"E12", "E12"}, {"E23", "E23"}, {"E31", "E31"},
                              {"E1M2", "E1M2"}, {"E2M3", "E2M3"}, {"E3M1", "E3M1"}};
constexpr Keyword kBinder[] = {{"EXACT", "E"}, {"ASBAL1995", "A"}};
constexpr Keyword kConstants[] = {{"AS-GIVEN", "A"}, {"FILM", "F"}};
constexpr Keyword kTimestep[] = {{"ASBAL1995", "A"}, {"TOTAL", "T"}};
constexpr Keyword kBinderSettings[] = {{"LN", "LN"}, {"LS", "LS"}, {"MASTIC", "MASTIC"}, {"DIGITS", "DIGITS"}};
constexpr Keyword kExpansionSettings[] = {{"DECIMALS", "DECIMALS"}};
constexpr Keyword kTemperatureParts[] = {{"BINDER", "B"}, {"COHESION", "C"}, {"RADII", "R"}};

using K = ArgKind;

ArgSpec r(std::string_view n) { return {n, K::Real}; }
ArgSpec cnt(std::string_view n) { return {n, K::Count}; }
ArgSpec in(std::string_view n) { return {n, K::Int}; }
ArgSpec sz(std::string_view n) { return {n, K::SizeType}; }
ArgSpec sf(std::string_view n) { return {n, K::SurfType}; }
ArgSpec fl(std::string_view n) { return {n, K::Flag}; }
ArgSpec kw(std::string_view n, std::span<const Keyword> k) { return {n, K::Keyword, k}; }
ArgSpec file(std::string_view n) { return {n, K::File}; }
Form all(std::vector<ArgSpec> a) { auto n = a.size(); return {std::move(a), n}; }
Form upto(std::size_t required, std::vector<ArgSpec> a) { return {std::move(a), required}; }

// BMODEL, ISOTHERMS: a file for every pair with a binder, or for one pair; KEY=value settings after.
std::vector<Form> binder_forms() {
  const ArgSpec settings{"settings", K::Settings, kBinderSettings};
  return {upto(3, {file("file"), sf("isurf"), sf("jsurf"), settings}), upto(1, {file("file"), settings})};
}

constexpr std::string_view kNoWall = "WALL is \"currently not used in ASBAL\" (Appendix C) and this engine has no walls";
constexpr std::string_view kNoPoke = "ISET/RSET poke TRUBAL's main memory array, which this program does not have";

std::vector<CommandSpec> build_table() {
  using C = CommandId;
  std::vector<CommandSpec> t = {
      {C::Start, "START", "STA",
       {upto(6, {r("xmax"), r("ymax"), r("zmax"), cnt("nbox"), cnt("nball"), cnt("nwall"), kw("LOG", kLogStart)})},
       "xmax ymax zmax nbox nball nwall [LOG]"},
      {C::Radius, "RADIUS", "RA", {all({r("r"), sz("isize")})}, "r isize"},
      {C::Density, "DENSITY", "DE", {all({r("d"), sz("isize")})}, "d isize"},
      {C::Generate, "GENERATE", "GEN",
       {all({cnt("n"), sz("isize"), sf("isurf")}), all({kw("SEED", kSeed), cnt("n")})},
       "n isize isurf | SEED n"},
      {C::Create, "CREATE", "CR", {all({r("x"), r("y"), r("z"), sz("isize"), sf("isurf")})}, "x y z isize isurf"},
      {C::Normal, "NORMAL", "NO",
       {all({r("akn"), sf("isurf"), sf("jsurf"), r("askn1"), r("lamn1"), r("askn2"), r("lamn2")})},
       "akn isurf jsurf askn1 lamn1 askn2 lamn2"},
      {C::Shear, "SHEAR", "SH",
       {all({r("aks"), sf("isurf"), sf("jsurf"), r("aks1"), r("lams1"), r("aks2"), r("lams2")})},
       "aks isurf jsurf aks1 lams1 aks2 lams2"},
      {C::Friction, "FRICTION", "FRI", {all({r("amu"), sf("isurf"), sf("jsurf"), r("asmu")})}, "amu isurf jsurf asmu"},
      {C::Cohesion, "COHESION", "COH",
       {upto(4, {r("coh"), sf("itype"), sf("jtype"), r("acoh"), r("dmin")})}, "coh itype jtype acoh [dmin]", {}, true},
      {C::Hertz, "HERTZ", "HERTZ", {all({r("gmod"), r("poiss"), sz("isize")})}, "gmod poiss isize"},
      {C::Damping, "DAMPING", "DA", {all({r("frac"), r("freq"), in("imass"), in("istiff")})}, "frac freq imass istiff"},
      {C::Fraction, "FRACTION", "FRA", {all({r("f")})}, "f"},
      {C::Gravity, "GRAVITY", "GRA", {all({r("gx"), r("gy"), r("gz")})}, "gx gy gz"},
      {C::Grid, "GRID", "GRID",
       {all({r("ed11"), r("ed22"), r("ed33"), r("ed12"), r("ed23"), r("ed31")})}, "ed11 ed22 ed33 ed12 ed23 ed31"},
      {C::Cycle, "CYCLE", "C", {upto(1, {cnt("n"), {"targets", K::Servo}})},
       "n [S0=v] [S1MS2=v] [S11=v] [S22=v] [S33=v]"},
      {C::Gain, "GAIN", "GAIN", {all({r("g"), r("edmax")})}, "g edmax"},
      {C::Mode, "MODE", "MO", {all({fl("mode")})}, "0|1"},
      {C::Fix, "FIX", "FI",
       {all({fl("ix"), fl("iy"), fl("iz"), fl("irx"), fl("iry"), fl("irz"), {"iadd", K::AddressOrAll, kAll}})},
       "ix iy iz irx iry irz iadd|ALL"},
      {C::Zero, "ZERO", "Z", {upto(0, {kw("STRAIN", kStrain)})}, "[STRAIN]"},
      {C::Print, "PRINT", "PR", {all({{"item", K::KeywordList, kPrint}})},
       "BALLS|CHIST|CONTACTS [ALL|GAP]|ENTRIES|GRID|INFO|MAP|PARTITIONS|STRESS ..."},
      {C::Window, "WINDOW", "WI", {all({r("x1"), r("x2"), r("y1"), r("y2"), r("z1"), r("z2")})}, "x1 x2 y1 y2 z1 z2"},
      {C::Probe, "PROBE", "PRO", {all({kw("strain", kProbe)})}, "E11|E22|E33|E12|E23|E31|E1M2|E2M3|E3M1"},
      {C::Plot, "PLOT", "PL", {all({{"item", K::KeywordList, kPlot}})},
       "BOUND|DISKS|FORCES|RDISP|ROTATION|SAVE|VELOCITY ..."},
      {C::Save, "SAVE", "SA", {upto(0, {file("file")})}, "[file]"},
      {C::Restart, "RESTART", "RES", {upto(0, {file("file")})}, "[file]"},
      {C::New, "NEW", "NE", {all({})}, ""},
      {C::Reset, "RESET", "RESE", {all({})}, ""},
      {C::Log, "LOG", "LO", {all({kw("ON|OFF", kOnOff)})}, "ON|OFF"},
      {C::Iset, "ISET", "ISET", {upto(0, {in("k"), in("iadd")})}, "k iadd", kNoPoke},
      {C::Rset, "RSET", "RSET", {upto(0, {r("r"), in("iadd")})}, "r iadd", kNoPoke},
      {C::Wall, "WALL", "WALL", {upto(0, {{"item", K::Servo}})}, "GAIN g | NSTRESS sig | POS ybot ytop | VEL vmax | XVEL xvbot xvtop", kNoWall},
      {C::TwoD, "2-D", "2-D", {all({})}, ""},
      {C::Stop, "STOP", "STO", {all({})}, ""},
      {C::Binder, "BINDER", "BI", {all({kw("EXACT|ASBAL1995", kBinder)})}, "EXACT|ASBAL1995"},
      {C::Constants, "CONSTANTS", "CONS", {all({kw("AS-GIVEN|FILM", kConstants)})}, "AS-GIVEN|FILM"},
      {C::Tension, "TENSION", "TE", {all({kw("ON|OFF", kOnOff)})}, "ON|OFF"},
      {C::Seed, "SEED", "SEE", {all({cnt("n")})}, "n"},
      {C::Paraview, "PARAVIEW", "PARA", {all({cnt("interval")})}, "interval (cycles; 0 = off)"},
      {C::Series, "SERIES", "SER", {all({cnt("interval")})}, "interval (cycles; 0 = at PRINT only)"},
      {C::Bmodel, "BMODEL", "BM", binder_forms(), "file [isurf jsurf] [LN=length] [LS=length] [MASTIC=factor] [DIGITS=n]"},
      {C::Isotherms, "ISOTHERMS", "ISO", binder_forms(), "file [isurf jsurf] [LN=length] [LS=length] [MASTIC=factor] [DIGITS=n]"},
      {C::Cohlaw, "COHLAW", "COHL", {all({r("acoh"), sf("isurf"), sf("jsurf"), r("tref"), r("decade")})},
       "acoh isurf jsurf tref decade"},
      {C::Expansion, "EXPANSION", "EXP", {upto(2, {r("alpha"), r("tref"), {"settings", K::Settings, kExpansionSettings}})},
       "alpha tref [DECIMALS=n]"},
      {C::Temperature, "TEMPERATURE", "TEMP", {upto(1, {r("T"), {"parts", K::KeywordList, kTemperatureParts}})},
       "T [BINDER] [COHESION] [RADII]"},
      {C::Bond, "BOND", "BOND", {all({r("strength"), r("softening")})}, "strength softening"},
      {C::Timestep, "TIMESTEP", "TIM", {all({kw("ASBAL1995|TOTAL", kTimestep)})}, "ASBAL1995|TOTAL"},
  };
  return t;
}

}  // namespace

std::span<const CommandSpec> command_table() {
  static const std::vector<CommandSpec> table = [] {
    auto t = build_table();
    std::sort(t.begin(), t.end(), [](const CommandSpec& a, const CommandSpec& b) { return a.id < b.id; });
    return t;
  }();
  return table;
}

const CommandSpec& spec_of(CommandId id) { return command_table()[static_cast<std::size_t>(id)]; }

std::span<const Keyword> command_keywords() {
  static const std::vector<Keyword> k = [] {
    std::vector<Keyword> v;
    for (const auto& s : command_table()) v.push_back({s.name, s.minimum});
    return v;
  }();
  return k;
}

const double* Command::setting(std::string_view key) const {
  for (const auto& t : servo)
    if (t.key == key) return &t.value;
  return nullptr;
}

bool Command::has_word(std::string_view w) const {
  return std::find(words.begin(), words.end(), w) != words.end();
}

}  // namespace asbal::deck
