// The command table of the ASBAL deck language (docs/deck.md; Appendix C of the dissertation) and the
// parsed, typed form of a deck. Parsing checks the whole deck before anything runs.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "deck/lexer.hpp"

namespace asbal::deck {

enum class CommandId {
  Start, Radius, Density, Generate, Create, Normal, Shear, Friction, Cohesion, Hertz, Damping,
  Fraction, Gravity, Grid, Cycle, Gain, Mode, Fix, Zero, Print, Window, Probe, Plot, Save,
  Restart, New, Reset, Log, Iset, Rset, Wall, TwoD, Stop,
  // extensions of this project (docs/deck.md)
  Binder, Constants, Tension, Seed, Paraview, Series,
  // temperature (src/deck/temperature.hpp)
  Bmodel, Isotherms, Cohlaw, Expansion, Temperature,
  // bonds that break (docs/model.md §4.4); the time-step rule (§6)
  Bond, Timestep,
  Count_  // number of commands
};
inline constexpr int command_count = static_cast<int>(CommandId::Count_);

enum class ArgKind {
  Real,          // Fortran-style real
  Count,         // integer >= 0
  Int,           // any integer
  SizeType,      // integer 1..5
  SurfType,      // integer 1..5
  Flag,          // 0 or 1
  Address,       // particle address 1..nball
  AddressOrAll,  // particle address or the word ALL
  Keyword,       // one word of a keyword list
  File,          // a file name, kept as written
  KeywordList,   // every remaining word, each from a keyword list
  Servo,         // every remaining word: KEY=value (or KEY value) servo targets
  Settings,      // every remaining word: KEY=value (or KEY value), keys from the keyword list
};

struct ArgSpec {
  std::string_view name;
  ArgKind kind;
  std::span<const Keyword> keywords = {};
};

// One accepted form of a command's arguments; those at index >= required are optional.
struct Form {
  std::vector<ArgSpec> args;
  std::size_t required = 0;
};

struct CommandSpec {
  CommandId id;
  std::string_view name, minimum;
  std::vector<Form> forms;
  std::string_view usage;         // the arguments as the manual writes them
  std::string_view refusal = {};  // non-empty: the command is refused with this reason
  bool warn_extra = false;        // extra trailing arguments are warned about and ignored
};

// The table: one row per command, in CommandId order.
std::span<const CommandSpec> command_table();
const CommandSpec& spec_of(CommandId id);
std::span<const Keyword> command_keywords();  // names and minimums, in CommandId order

struct ServoTarget {
  std::string key;  // S0, S1MS2, S11, S22, S33
  double value = 0;
};

// A parsed command. Arguments are stored in the order of the form that matched:
// numbers (reals, counts, types, flags, addresses) in `num`, keywords (canonical upper-case
// names) and file names in `words`.
struct Command {
  CommandId id = CommandId::Stop;
  int line = 0;
  std::string source;                // the line as written
  std::vector<double> num;
  std::vector<std::string> words;
  std::vector<ServoTarget> servo;    // CYCLE's servo targets; the KEY=value settings of Settings
  std::string title;                 // START: the next line

  const CommandSpec& spec() const { return spec_of(id); }
  long integer(std::size_t k) const { return static_cast<long>(num.at(k)); }
  double real(std::size_t k) const { return num.at(k); }
  bool has_word(std::string_view w) const;
  const double* setting(std::string_view key) const;  // a KEY=value given, or null
};

struct Diagnostic {
  int line = 0;
  std::string message;  // FILE:LINE: <line>: <what>
};

struct Deck {
  std::string file;
  std::vector<Command> commands;
  std::vector<Diagnostic> warnings;
};

// Thrown when a deck has errors; what() lists every error, one per line.
class DeckError : public std::runtime_error {
 public:
  explicit DeckError(std::vector<Diagnostic> errors);
  const std::vector<Diagnostic>& errors() const { return errors_; }

 private:
  std::vector<Diagnostic> errors_;
};

// A piece of deck text fit for a message: control bytes (but tab) as \xNN, at most `max` bytes shown.
std::string excerpt(std::string_view s, std::size_t max = 80);

// Parse a whole deck; throws DeckError listing every error found (what() lists the first 20).
Deck parse_deck(std::string_view source, std::string_view file_name);
Deck parse_deck_file(const std::string& path);

}  // namespace asbal::deck
