// parse_deck: the whole deck is checked against the command table before anything runs.
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "deck/commands.hpp"
#include "deck/temperature.hpp"
#include "dem/engine.hpp"

namespace asbal::deck {
namespace {

constexpr std::size_t kMaxErrors = 20;       // listed; the rest are counted
constexpr long kMaxCycles = 1'000'000'000;   // CYCLE n: at 10^4 cycles/s, a day
constexpr long kMaxDiscard = 100'000'000;    // GEN SEED n, about a second of the generator
constexpr double kMaxBinderSetting = 1e6;    // BMODEL/ISOTHERMS LN, LS (lengths), MASTIC (a factor)

constexpr Keyword kServoKeys[] = {{"S0", "S0"},   {"S1MS2", "S1MS2"}, {"S11", "S11"},
                                  {"S22", "S22"}, {"S33", "S33"},     {"RING", "RING"}};

std::string trim(std::string_view s) {
  std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string_view::npos) return {};
  std::size_t b = s.find_last_not_of(" \t");
  return std::string(s.substr(a, b - a + 1));
}

std::string names_of(std::span<const Keyword> k) {
  std::string s;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (i) s += ", ";
    s += k[i].name;
  }
  return s;
}

struct FormResult {
  bool ok = false;
  std::size_t consumed = 0;  // arguments accepted before the error
  std::string error;
  Command cmd;
  std::string warning;
};

// What a deck position requires of one word; empty when it fits.
std::string take_number(const ArgSpec& a, const std::string& w, long nball, Command& c) {
  auto bad = [&](std::string_view what) {
    return fmt::format("argument '{}': expected {}, got '{}'", a.name, what, excerpt(w));
  };
  if (a.kind == ArgKind::Real) {
    auto v = parse_real(w);
    if (!v) return bad("a number");
    c.num.push_back(*v);
    return {};
  }
  auto v = parse_integer(w);
  switch (a.kind) {
    case ArgKind::Count:
      if (!v || *v < 0) return bad("a count (an integer >= 0)");
      break;
    case ArgKind::Int:
      if (!v) return bad("an integer");
      break;
    case ArgKind::SizeType:
      if (!v || *v < 1 || *v > 5) return bad("a size type 1-5");
      break;
    case ArgKind::SurfType:
      if (!v || *v < 1 || *v > 5) return bad("a surface type 1-5");
      break;
    case ArgKind::Flag:
      if (!v || (*v != 0 && *v != 1)) return bad("0 or 1");
      break;
    case ArgKind::Address:
    case ArgKind::AddressOrAll:
      if (!v || *v < 1) return bad(a.kind == ArgKind::Address ? "a particle address (an integer >= 1)"
                                                             : "a particle address (an integer >= 1) or ALL");
      if (nball > 0 && *v > nball)
        return bad(fmt::format("a particle address 1-{} (nball of START)", nball));
      break;
    default:
      return bad("a number");
  }
  c.num.push_back(static_cast<double>(*v));
  return {};
}

// KEY=value words to the end of the line: the servo targets (keys empty) or a command's settings.
std::string take_servo(const std::vector<std::string>& w, std::size_t& pos, Command& c,
                       std::span<const Keyword> keys = {}) {
  const bool servo = keys.empty();
  if (servo) keys = kServoKeys;
  while (pos < w.size()) {
    std::string word = w[pos];
    std::string key, value;
    if (auto eq = word.find('='); eq != std::string::npos) {
      key = word.substr(0, eq);
      value = word.substr(eq + 1);
      if (value.empty() && pos + 1 < w.size()) value = w[++pos];
    } else {
      key = word;
      if (pos + 1 < w.size()) value = w[++pos];
      if (!value.empty() && value.front() == '=') value = value.substr(1);
      if (value.empty() && pos + 1 < w.size()) value = w[++pos];
    }
    std::string k = to_upper(key);
    auto m = match_keyword(k, keys);
    if (m.index < 0 || k != keys[m.index].name) {
      if (!servo) return fmt::format("unknown setting '{}': expected one of {} as KEY=value", excerpt(key), names_of(keys));
      std::string hint = (k == "SO") ? " (S0 is S-zero)" : "";
      return fmt::format("unknown servo quantity '{}'{}: expected one of {} as KEY=value", excerpt(key), hint,
                         "S0, S1MS2, S11, S22, S33");
    }
    if (k == "RING")
      return "RING (ring-shear principal-axis servo) is not supported by this engine";
    auto v = parse_real(value);
    const char* what = servo ? "servo target" : "setting";
    if (!v) return fmt::format("{} '{}': expected a number, got '{}'", what, k, excerpt(value));
    for (const auto& t : c.servo)
      if (t.key == k) return fmt::format("{} '{}' given twice", what, k);
    c.servo.push_back({k, *v});
    ++pos;
  }
  return {};
}

FormResult try_form(const CommandSpec& spec, const Form& form, const std::vector<std::string>& w,
                    long nball) {
  FormResult r;
  r.cmd.id = spec.id;
  std::size_t pos = 1;
  for (std::size_t k = 0; k < form.args.size(); ++k) {
    const ArgSpec& a = form.args[k];
    if (pos >= w.size()) {
      if (k < form.required) {
        r.error = fmt::format("missing argument '{}'", a.name);
        r.consumed = k;
        return r;
      }
      break;
    }
    std::string err;
    switch (a.kind) {
      case ArgKind::Keyword:
      case ArgKind::AddressOrAll: {
        auto m = match_keyword(w[pos], a.keywords);
        if (m.index >= 0) {
          r.cmd.words.emplace_back(a.keywords[m.index].name);
        } else if (a.kind == ArgKind::AddressOrAll) {
          err = take_number(a, w[pos], nball, r.cmd);
        } else {
          err = fmt::format("argument '{}': expected {}, got '{}'", a.name, names_of(a.keywords), excerpt(w[pos]));
        }
        ++pos;
        break;
      }
      case ArgKind::File:
        r.cmd.words.push_back(w[pos++]);
        break;
      case ArgKind::KeywordList:
        for (; pos < w.size() && err.empty(); ++pos) {
          auto m = match_keyword(w[pos], a.keywords);
          if (m.index < 0) {
            err = m.ambiguous() ? fmt::format("'{}' is ambiguous", excerpt(w[pos]))
                                : fmt::format("expected one of {}, got '{}'", names_of(a.keywords), excerpt(w[pos]));
            break;
          }
          r.cmd.words.emplace_back(a.keywords[m.index].name);
        }
        break;
      case ArgKind::Servo:
        err = take_servo(w, pos, r.cmd);
        break;
      case ArgKind::Settings:
        err = take_servo(w, pos, r.cmd, a.keywords);
        break;
      default:
        err = take_number(a, w[pos], nball, r.cmd);
        ++pos;
    }
    if (!err.empty()) {
      r.error = std::move(err);
      r.consumed = k;
      return r;
    }
  }
  if (pos < w.size()) {
    std::string extra;
    for (std::size_t i = pos; i < w.size(); ++i) {
      if (i > pos) extra += ' ';
      extra += w[i];
    }
    if (!spec.warn_extra) {
      r.error = fmt::format("unexpected extra argument(s) '{}'", excerpt(extra));
      r.consumed = form.args.size();
      return r;
    }
    r.warning = fmt::format("extra argument(s) '{}' ignored", excerpt(extra));
  }
  r.ok = true;
  return r;
}

std::string usage_of(const CommandSpec& s) {
  return s.usage.empty() ? fmt::format("expected: {} (no arguments)", s.name)
                         : fmt::format("expected: {} {}", s.name, s.usage);
}

std::string check_range(long v, long max, std::string_view what) {
  if (v <= max) return {};
  return fmt::format("{} = {} is out of range (expected at most {})", what, v, max);
}

// The temperature commands' values that the deck alone tells (src/deck/temperature.hpp).
std::string check_temperature_command(const Command& c) {
  try {
    switch (c.id) {
      case CommandId::Temperature:
        check_temperature(c.real(0), "T");
        break;
      case CommandId::Cohlaw:
        CohesionLaw{c.real(0), c.real(3), c.real(4)}.validate();
        break;
      case CommandId::Expansion:
        ExpansionLaw{c.real(0), c.real(1)}.validate();
        if (const double* n = c.setting("DECIMALS"); n && !(*n >= 0 && *n <= kMaxDecimals && *n == std::floor(*n)))
          return fmt::format("DECIMALS = {:g}: expected an integer 0-{}", *n, kMaxDecimals);
        break;
      default:
        for (const auto& t : c.servo) {
          if (t.key == "DIGITS") {
            if (!(t.value >= 1 && t.value <= kMaxDigits && t.value == std::floor(t.value)))
              return fmt::format("DIGITS = {:g}: expected an integer 1-{}", t.value, kMaxDigits);
          } else if (!(t.value > 0 && t.value <= kMaxBinderSetting)) {
            return fmt::format("{} = {:g}: expected a positive number (at most {:g})", t.key, t.value, kMaxBinderSetting);
          }
        }
    }
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

// Checks that need the whole command.
std::string check_command(const Command& c) {
  switch (c.id) {
    case CommandId::Start:
      if (auto e = check_range(c.integer(4), dem::kMaxParticles, "nball (particles, about 1.1 kB of memory each)");
          !e.empty())
        return e;
      return check_range(c.integer(3), dem::kMaxParticles, "nbox");
    case CommandId::Generate:
      return c.has_word("SEED") ? check_range(c.integer(0), kMaxDiscard, "n (random numbers discarded)")
                                : check_range(c.integer(0), dem::kMaxParticles, "n (particles)");
    case CommandId::Cycle:
      return check_range(c.integer(0), kMaxCycles, "n (cycles of one CYCLE command)");
    case CommandId::Bmodel:
    case CommandId::Isotherms:
    case CommandId::Cohlaw:
    case CommandId::Expansion:
    case CommandId::Temperature:
      return check_temperature_command(c);
    default:
      break;
  }
  if (c.id == CommandId::Print) {
    for (std::size_t i = 0; i < c.words.size(); ++i)
      if ((c.words[i] == "ALL" || c.words[i] == "GAP") && (i == 0 || c.words[i - 1] != "CONTACTS"))
        return fmt::format("{} must follow CONTACTS", c.words[i]);
  }
  return {};
}

// A byte that may not appear in a deck (NUL or another control character but tab, CR, VT, FF, SUB),
// or invalid UTF-8: its offset, or npos.
std::size_t bad_byte(std::string_view s, bool& control) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v' && c != 0x1A) return control = true, i;
      ++i;
      continue;
    }
    const int len = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 0;
    if (len == 0 || i + len > s.size()) return control = false, i;
    for (int k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return control = false, i;
    const unsigned c1 = static_cast<unsigned char>(s[i + 1]);
    if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90))
      return control = false, i;  // overlong, surrogate or beyond U+10FFFF
    i += len;
  }
  return std::string_view::npos;
}

}  // namespace

std::string excerpt(std::string_view s, std::size_t max) {
  std::string out;
  std::size_t shown = 0;
  for (; shown < s.size() && out.size() < max; ++shown) {
    const auto c = static_cast<unsigned char>(s[shown]);
    if ((c < 0x20 && c != '\t') || c == 0x7F) out += fmt::format("\\x{:02X}", c);
    else out += static_cast<char>(c);
  }
  if (shown < s.size()) out += fmt::format("... ({} more bytes)", s.size() - shown);
  return out;
}

DeckError::DeckError(std::vector<Diagnostic> errors)
    : std::runtime_error([&] {
        std::string s;
        for (std::size_t i = 0; i < errors.size() && i < kMaxErrors; ++i) {
          if (i) s += '\n';
          s += errors[i].message;
        }
        if (errors.size() > kMaxErrors) s += fmt::format("\n... and {} more errors", errors.size() - kMaxErrors);
        return s;
      }()),
      errors_(std::move(errors)) {}

Deck parse_deck(std::string_view source, std::string_view file_name) {
  Deck deck;
  deck.file = std::string(file_name);
  std::vector<Diagnostic> errors;
  auto where = [&](const SourceLine& l) { return fmt::format("{}:{}: {}", file_name, l.number, excerpt(trim(l.text))); };
  if (source.starts_with("\xEF\xBB\xBF")) source.remove_prefix(3);  // a UTF-8 byte-order mark

  bool started = false, need_title = false, stopped = false, said_no_start = false;
  long nball = 0;
  for (const SourceLine& line : split_lines(source)) {
    auto err = [&](const std::string& what) { errors.push_back({line.number, where(line) + ": " + what}); };
    bool control = false;
    if (std::size_t at = bad_byte(line.text, control); at != std::string_view::npos) {
      const auto byte = static_cast<unsigned char>(line.text[at]);
      if (control) {  // a binary file: one error, nothing else read
        errors.assign(1, {line.number, fmt::format("{}:{}: byte 0x{:02X} at column {}: expected a text deck (is this a "
                                                   "binary file?)",
                                                   file_name, line.number, byte, at + 1)});
        break;
      }
      if (need_title || (!line.words.empty() && at < line.text.find('*'))) {
        err(fmt::format("byte 0x{:02X} at column {} is not UTF-8: expected UTF-8 text (a Latin-1 deck converts with "
                        "iconv -f latin1 -t utf-8)",
                        byte, at + 1));
        need_title = false;
        continue;
      }
    }
    if (need_title) {
      if (!deck.commands.empty() && deck.commands.back().id == CommandId::Start)
        deck.commands.back().title = trim(line.text);
      need_title = false;
      continue;
    }
    if (line.words.empty()) continue;
    if (stopped) {
      deck.warnings.push_back({line.number, where(line) + ": commands after STOP are not run"});
      break;
    }
    auto m = match_keyword(line.words[0], command_keywords());
    if (m.index < 0) {
      if (m.ambiguous()) {
        std::string c;
        for (int k : m.candidates) {
          if (!c.empty()) c += " or ";
          c += command_keywords()[k].name;
        }
        err(fmt::format("'{}' is ambiguous: it could be {}", excerpt(line.words[0]), c));
      } else {
        err(fmt::format("unknown command '{}'", excerpt(line.words[0])));
      }
      continue;
    }
    const CommandSpec& spec = command_table()[static_cast<std::size_t>(m.index)];
    if (!spec.refusal.empty()) {
      err(fmt::format("{} is not supported: {}", spec.name, spec.refusal));
      continue;
    }
    if (spec.id == CommandId::Restart || spec.id == CommandId::Start) {
      if (started) {
        err(fmt::format("{} may only be the first command, or the first after NEW", spec.name));
        continue;
      }
    } else if (!started) {
      if (!said_no_start) err(fmt::format("expected START or RESTART before {}", spec.name));
      said_no_start = true;  // once, not for every command that follows
      continue;
    }
    FormResult best;
    bool found = false;
    for (const Form& f : spec.forms) {
      FormResult r = try_form(spec, f, line.words, nball);
      if (r.ok) {
        best = std::move(r);
        found = true;
        break;
      }
      if (best.error.empty() || r.consumed > best.consumed) best = std::move(r);
    }
    if (found) {
      if (std::string e = check_command(best.cmd); !e.empty()) {
        best.error = e;
        found = false;
      }
    }
    if (!found) {
      err(fmt::format("{}; {}", best.error, usage_of(spec)));
      if (spec.id == CommandId::Start || spec.id == CommandId::Restart) {
        started = true;  // the rest is checked as after a good START: one error, not one a line
        need_title = spec.id == CommandId::Start;
      }
      continue;
    }
    if (!best.warning.empty()) deck.warnings.push_back({line.number, where(line) + ": " + best.warning});
    Command c = std::move(best.cmd);
    c.line = line.number;
    c.source = excerpt(trim(line.text), 4096);
    switch (spec.id) {
      case CommandId::Start:
        started = true;
        need_title = true;
        nball = c.integer(4);
        break;
      case CommandId::Restart:
        started = true;
        nball = 0;  // known only when the file is read
        break;
      case CommandId::New:
        started = false;
        said_no_start = false;
        break;
      case CommandId::Stop:
        stopped = true;
        break;
      default:
        break;
    }
    deck.commands.push_back(std::move(c));
  }
  if (need_title && !deck.commands.empty() && deck.commands.back().id == CommandId::Start)
    deck.commands.back().title.clear();
  if (errors.empty() && deck.commands.empty())
    errors.push_back({0, fmt::format("{}: the deck has no commands: expected START or RESTART (a deck of blank and "
                                     "comment lines runs nothing)",
                                     file_name)});
  if (!errors.empty()) throw DeckError(std::move(errors));
  return deck;
}

Deck parse_deck_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the deck", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_deck(ss.str(), path);
}

}  // namespace asbal::deck
