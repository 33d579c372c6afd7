// The deck parser against docs/deck.md: every command and abbreviation, every argument form,
// and each error with its line number. Expected values are read off the spec by hand.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "deck/commands.hpp"

namespace asbal::deck {
namespace {

const std::string kHead = "START 10 10 10 8 20 0\ntitle line\n";  // lines 1-2

Deck parse(const std::string& body) { return parse_deck(kHead + body, "t.dat"); }

// The error message of a deck expected to fail.
std::string error_of(const std::string& deck) {
  try {
    parse_deck(deck, "t.dat");
  } catch (const DeckError& e) {
    return e.what();
  }
  return "(no error)";
}

// A valid argument list for each command.
const std::map<CommandId, std::string> kSample = {
    {CommandId::Radius, "10 1"},          {CommandId::Density, "1000 2"},
    {CommandId::Generate, "50 2 1"},      {CommandId::Create, "1 2 3 1 1"},
    {CommandId::Normal, "2E8 1 1 2E6 2E5 2E4 2E2"}, {CommandId::Shear, "1E8 1 1 2E6 2E5 2E4 2E2"},
    {CommandId::Friction, "1 1 1 0"},     {CommandId::Cohesion, "0 1 1 1E5 0.4"},
    {CommandId::Hertz, "1E9 0.3 1"},      {CommandId::Damping, ".5 .25 0 0"},
    {CommandId::Fraction, "0.05"},        {CommandId::Gravity, "0 0 -9.81"},
    {CommandId::Grid, "-2E-2 -2E-2 -2E-2 0 0 0"}, {CommandId::Cycle, "200"},
    {CommandId::Gain, "5E-8 3E-3"},       {CommandId::Mode, "1"},
    {CommandId::Fix, "1 1 1 0 0 0 3"},    {CommandId::Zero, ""},
    {CommandId::Print, "G I S"},          {CommandId::Window, "0 1 0 1 0 1"},
    {CommandId::Probe, "E33"},            {CommandId::Plot, "BOUND DISKS"},
    {CommandId::Save, "s1.sav"},          {CommandId::New, ""},
    {CommandId::Reset, ""},               {CommandId::Log, "ON"},
    {CommandId::TwoD, ""},                {CommandId::Stop, ""},
    {CommandId::Binder, "ASBAL1995"},     {CommandId::Constants, "FILM"},
    {CommandId::Tension, "OFF"},          {CommandId::Seed, "12345"},
    {CommandId::Paraview, "100"},         {CommandId::Series, "10"},
    {CommandId::Bmodel, "m.json 1 1 LN=1 LS=1"}, {CommandId::Isotherms, "s.csv MASTIC=2"},
    {CommandId::Cohlaw, "1E5 1 1 25 10"}, {CommandId::Expansion, "14.4E-6 25 DECIMALS=6"},
    {CommandId::Temperature, "25 BINDER RADII"}, {CommandId::Bond, "1E5 0.01"}, {CommandId::Timestep, "TOTAL"},
};

TEST(DeckLexer, FortranReals) {
  EXPECT_EQ(parse_real("2E8"), 2e8);
  EXPECT_EQ(parse_real(".5"), 0.5);
  EXPECT_EQ(parse_real("-2.00E5"), -2.0e5);
  EXPECT_EQ(parse_real("1.0"), 1.0);
  EXPECT_EQ(parse_real("3."), 3.0);
  EXPECT_EQ(parse_real("1d-3"), 1e-3);
  EXPECT_EQ(parse_real("+7"), 7.0);
  for (const char* bad : {"", ".", "E5", "1E", "-", "2,00E5", "1.0.0", "inf", "nan", "0x10", "1E999", "5a"})
    EXPECT_FALSE(parse_real(bad).has_value()) << bad;
  EXPECT_EQ(parse_integer("152"), 152);
  EXPECT_EQ(parse_integer("-3"), -3);
  EXPECT_FALSE(parse_integer("1.0").has_value());
  EXPECT_FALSE(parse_integer("2E2").has_value());
}

TEST(DeckLexer, CommentsAndWords) {
  auto lines = split_lines("* a comment\nPR G I S *\n  \nC 200 * trailing\r\nRAD 10 1*x");
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_TRUE(lines[0].words.empty());
  EXPECT_EQ(lines[1].words, (std::vector<std::string>{"PR", "G", "I", "S"}));
  EXPECT_TRUE(lines[2].words.empty());
  EXPECT_EQ(lines[3].words, (std::vector<std::string>{"C", "200"}));
  EXPECT_EQ(lines[3].text, "C 200 * trailing");
  EXPECT_EQ(lines[4].words, (std::vector<std::string>{"RAD", "10", "1"}));
  EXPECT_EQ(lines[4].number, 5);
}

TEST(DeckLexer, AmbiguousPrefixAndTheCException) {
  const Keyword k[] = {{"CYCLE", "C"}, {"CREATE", "C"}, {"COHESION", "C"}};
  EXPECT_EQ(match_keyword("c", k).index, 0);     // C is CYCLE
  EXPECT_EQ(match_keyword("cr", k).index, 1);
  auto m = match_keyword("", k);
  EXPECT_EQ(m.index, -1);
  const Keyword k2[] = {{"PLOT", "P"}, {"PRINT", "P"}};
  auto a = match_keyword("P", k2);
  EXPECT_TRUE(a.ambiguous());
  EXPECT_EQ(a.candidates.size(), 2u);
  EXPECT_EQ(match_keyword("PRI", k2).index, 1);
}

TEST(DeckParser, EveryCommandAndEveryAbbreviation) {
  int checked = 0;
  for (const CommandSpec& s : command_table()) {
    if (!s.refusal.empty() || s.id == CommandId::Start || s.id == CommandId::Restart) continue;
    ASSERT_TRUE(kSample.count(s.id)) << s.name;
    for (std::size_t len = s.minimum.size(); len <= s.name.size(); ++len) {
      for (bool lower : {false, true}) {
        std::string word(s.name.substr(0, len));
        if (lower) word = [&] { std::string l = word; for (char& c : l) c = static_cast<char>(std::tolower(c)); return l; }();
        Deck d = parse(word + " " + kSample.at(s.id) + "\n");
        ASSERT_EQ(d.commands.size(), 2u) << word;
        EXPECT_EQ(d.commands[1].id, s.id) << word;
        EXPECT_EQ(d.commands[1].line, 3);
        ++checked;
      }
    }
    // one letter shorter than the minimum is not this command
    if (s.minimum.size() > 1) {
      std::string shorter(s.name.substr(0, s.minimum.size() - 1));
      auto m = match_keyword(shorter, command_keywords());
      EXPECT_NE(m.index, static_cast<int>(s.id)) << shorter;
    }
  }
  EXPECT_GT(checked, 150);
}

TEST(DeckParser, StartAndTitle) {
  Deck d = parse_deck("* c\nSTART 200 200 200 27 152 0 LOG\n85a for asbal3c, uniaxial\nRAD 10 1\n", "x.dat");
  ASSERT_EQ(d.commands.size(), 2u);
  const Command& s = d.commands[0];
  EXPECT_EQ(s.id, CommandId::Start);
  EXPECT_EQ(s.title, "85a for asbal3c, uniaxial");
  EXPECT_EQ(s.num, (std::vector<double>{200, 200, 200, 27, 152, 0}));
  EXPECT_TRUE(s.has_word("LOG"));
  EXPECT_EQ(d.commands[1].line, 4);
}

TEST(DeckParser, ArgumentForms) {
  Deck d = parse(
      "GEN SEED 7\nGEN 5 1 2\nFIX 1 0 1 0 0 0 ALL\nFIX 1 1 1 1 1 1 20\nPR CO ALL G\nPR CONTACTS GAP\n"
      "C 200 S0=-2.00E5\nC 10 S11=0 S22 = 0\nC 10 s1ms2 -1E3\nCOHE 0 1 1 0.0\nSAVE My.Sav\nSA\n");
  const auto& c = d.commands;
  EXPECT_EQ(c[1].words, (std::vector<std::string>{"SEED"}));
  EXPECT_EQ(c[1].num, (std::vector<double>{7}));
  EXPECT_TRUE(c[2].words.empty());
  EXPECT_EQ(c[2].num, (std::vector<double>{5, 1, 2}));
  EXPECT_TRUE(c[3].has_word("ALL"));
  EXPECT_EQ(c[4].num.back(), 20);
  EXPECT_EQ(c[5].words, (std::vector<std::string>{"CONTACTS", "ALL", "GRID"}));
  EXPECT_EQ(c[6].words, (std::vector<std::string>{"CONTACTS", "GAP"}));
  ASSERT_EQ(c[7].servo.size(), 1u);
  EXPECT_EQ(c[7].servo[0].key, "S0");
  EXPECT_EQ(c[7].servo[0].value, -2.0e5);
  EXPECT_EQ(c[7].integer(0), 200);
  ASSERT_EQ(c[8].servo.size(), 2u);
  EXPECT_EQ(c[8].servo[1].key, "S22");
  ASSERT_EQ(c[9].servo.size(), 1u);
  EXPECT_EQ(c[9].servo[0].key, "S1MS2");
  EXPECT_EQ(c[9].servo[0].value, -1e3);
  EXPECT_EQ(c[10].num.size(), 4u);  // dmin omitted
  EXPECT_EQ(c[11].words, (std::vector<std::string>{"My.Sav"}));  // file names keep their case
  EXPECT_TRUE(c[12].words.empty());
  EXPECT_EQ(c[12].id, CommandId::Save);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(DeckParser, RestartMayStartADeckAndFollowNew) {
  Deck d = parse_deck("RESTART s.sav\nC 10\nNEW\nRES\nSTOP\nthis is not parsed\n", "r.dat");
  ASSERT_EQ(d.commands.size(), 5u);
  EXPECT_EQ(d.commands[3].id, CommandId::Restart);
  ASSERT_EQ(d.warnings.size(), 1u);  // lines after STOP
  EXPECT_NE(d.warnings[0].message.find("r.dat:6:"), std::string::npos);
}

TEST(DeckParser, ExtraCohesionArgumentIsAWarning) {
  Deck d = parse("COHE 0 1 1 1E5 0.4 1.0\n");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0].line, 3);
  EXPECT_EQ(d.warnings[0].message, "t.dat:3: COHE 0 1 1 1E5 0.4 1.0: extra argument(s) '1.0' ignored");
  EXPECT_EQ(d.commands[1].num.size(), 5u);
}

struct ErrorCase {
  std::string line;
  std::string expected;  // a part of the message after "t.dat:3: <line>: "
};

TEST(DeckParser, ErrorsNameFileLineAndWhatWasExpected) {
  const ErrorCase cases[] = {
      {"FOO 1", "unknown command 'FOO'"},
      {"CO 1", "unknown command 'CO'"},
      {"RAD 10", "missing argument 'isize'; expected: RADIUS r isize"},
      {"RAD ten 1", "argument 'r': expected a number, got 'ten'"},
      {"RAD 10 6", "argument 'isize': expected a size type 1-5, got '6'"},
      {"RAD 10 1.0", "argument 'isize': expected a size type 1-5, got '1.0'"},
      {"GEN 5 1 0", "argument 'isurf': expected a surface type 1-5, got '0'"},
      {"GEN -5 1 1", "argument 'n': expected a count (an integer >= 0), got '-5'"},
      {"GEN SEED", "missing argument 'n'"},
      {"RAD 10 1 2", "unexpected extra argument(s) '2'"},
      {"FIX 1 1 1 0 0 0 21", "expected a particle address 1-20 (nball of START), got '21'"},
      {"FIX 1 1 2 0 0 0 3", "argument 'iz': expected 0 or 1, got '2'"},
      {"FIX 1 1 1 0 0 0 ANY", "expected a particle address (an integer >= 1) or ALL, got 'ANY'"},
      {"MODE 2", "expected 0 or 1"},
      {"C 200 SO=-2.00E5", "unknown servo quantity 'SO' (S0 is S-zero)"},
      {"C 200 S0=-2,00E5", "servo target 'S0': expected a number, got '-2,00E5'"},
      {"C 200 RING=30", "RING (ring-shear principal-axis servo) is not supported"},
      {"C 200 S0=1 S0=2", "servo target 'S0' given twice"},
      {"C", "missing argument 'n'"},
      {"PR X", "expected one of BALLS, CHIST, CONTACTS"},
      {"PR ALL", "ALL must follow CONTACTS"},
      {"PR", "missing argument 'item'"},
      {"PROBE E44", "argument 'strain': expected E11"},
      {"LOG MAYBE", "expected ON, OFF, got 'MAYBE'"},
      {"ISET 1 2", "ISET is not supported: ISET/RSET poke"},
      {"RSET 1.5 2", "RSET is not supported"},
      {"WALL POS 0 10", "WALL is not supported"},
      {"RESTART s.sav", "RESTART may only be the first command, or the first after NEW"},
      {"START 1 1 1 1 1 0", "START may only be the first command"},
      {"BINDER FAST", "expected EXACT, ASBAL1995, got 'FAST'"},
      {"STA 1 1 1 1 1 0 LOUD", "START may only be the first command"},
  };
  for (const auto& c : cases) {
    std::string msg = error_of(kHead + c.line + "\nSTOP\n");
    std::string prefix = "t.dat:3: " + c.line + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "line '" << c.line << "' gave: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;  // exactly one error
  }
}

TEST(DeckParser, CommandBeforeStartAndBadStart) {
  EXPECT_EQ(error_of("* c\nRAD 10 1\nSTART 1 1 1 1 1 0\nt\n"),
            "t.dat:2: RAD 10 1: expected START or RESTART before RADIUS");
  EXPECT_NE(error_of("START 1 1 1 1 1 0 LOUD\nt\n").find("argument 'LOG': expected LOG, got 'LOUD'"),
            std::string::npos);
  EXPECT_NE(error_of("START 1 1 1 1 1 0\nt\nNEW\nC 5\n").find("t.dat:4: C 5: expected START or RESTART"),
            std::string::npos);
}

TEST(DeckParser, EveryErrorIsReportedBeforeAnythingRuns) {
  try {
    parse(" RAD 10 9\nC 200\nFRIG 1 1 1 0\n\nCORE 0 1 1 1E5 0.4\n");
    FAIL() << "no error";
  } catch (const DeckError& e) {
    ASSERT_EQ(e.errors().size(), 3u);
    EXPECT_EQ(e.errors()[0].line, 3);
    EXPECT_EQ(e.errors()[1].line, 5);
    EXPECT_EQ(e.errors()[2].line, 7);
    EXPECT_EQ(e.errors()[1].message, "t.dat:5: FRIG 1 1 1 0: unknown command 'FRIG'");
  }
}

TEST(DeckParser, ShippedDecksParse) {
  Deck d1 = parse_deck_file(std::string(ASBAL_SOURCE_DIR) + "/examples/example1_150.dat");
  int prints = 0, cycles = 0;
  for (const auto& c : d1.commands) {
    prints += c.id == CommandId::Print;
    cycles += c.id == CommandId::Cycle ? static_cast<int>(c.integer(0)) : 0;
  }
  EXPECT_EQ(prints, 85);
  EXPECT_EQ(cycles, 18600);  // 25 x 200 compaction + 68 x 200 test cycles, counted in the deck
  EXPECT_EQ(d1.commands.front().title, "85a for asbal3c, uniaxial, recompact");
  ASSERT_EQ(d1.warnings.size(), 1u);  // COHESION's sixth number
  EXPECT_NE(d1.warnings[0].message.find("COHE 0 1 1 1E5 0.4 1.0"), std::string::npos);
  EXPECT_EQ(d1.commands.back().id, CommandId::Stop);

  Deck d2 = parse_deck_file(std::string(ASBAL_SOURCE_DIR) + "/examples/example2_512.dat");
  EXPECT_TRUE(d2.warnings.empty());
  EXPECT_EQ(d2.commands.front().title, "88g3, one size, compact to 1X2");
  EXPECT_EQ(d2.commands.back().id, CommandId::Stop);
}

}  // namespace
}  // namespace asbal::deck
