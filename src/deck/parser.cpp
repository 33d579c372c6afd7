// parse_deck: the whole deck is checked against the command table before anything runs.
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "deck/commands.hpp"

namespace asbal::deck {
namespace {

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
    return fmt::format("argument '{}': expected {}, got '{}'", a.name, what, w);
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

std::string take_servo(const std::vector<std::string>& w, std::size_t& pos, Command& c) {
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
    auto m = match_keyword(k, kServoKeys);
    if (m.index < 0 || k != kServoKeys[m.index].name) {
      std::string hint = (k == "SO") ? " (S0 is S-zero)" : "";
      return fmt::format("unknown servo quantity '{}'{}: expected one of {} as KEY=value", key, hint,
                         "S0, S1MS2, S11, S22, S33");
    }
    if (k == "RING")
      return "RING (ring-shear principal-axis servo) is not supported by this engine";
    auto v = parse_real(value);
    if (!v) return fmt::format("servo target '{}': expected a number, got '{}'", key, value);
    for (const auto& t : c.servo)
      if (t.key == k) return fmt::format("servo target '{}' given twice", k);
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
          err = fmt::format("argument '{}': expected {}, got '{}'", a.name, names_of(a.keywords), w[pos]);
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
            err = m.ambiguous() ? fmt::format("'{}' is ambiguous", w[pos])
                                : fmt::format("expected one of {}, got '{}'", names_of(a.keywords), w[pos]);
            break;
          }
          r.cmd.words.emplace_back(a.keywords[m.index].name);
        }
        break;
      case ArgKind::Servo:
        err = take_servo(w, pos, r.cmd);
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
      r.error = fmt::format("unexpected extra argument(s) '{}'", extra);
      r.consumed = form.args.size();
      return r;
    }
    r.warning = fmt::format("extra argument(s) '{}' ignored", extra);
  }
  r.ok = true;
  return r;
}

std::string usage_of(const CommandSpec& s) {
  return s.usage.empty() ? fmt::format("expected: {} (no arguments)", s.name)
                         : fmt::format("expected: {} {}", s.name, s.usage);
}

// Checks that need the whole command.
std::string check_command(const Command& c) {
  if (c.id == CommandId::Print) {
    for (std::size_t i = 0; i < c.words.size(); ++i)
      if ((c.words[i] == "ALL" || c.words[i] == "GAP") && (i == 0 || c.words[i - 1] != "CONTACTS"))
        return fmt::format("{} must follow CONTACTS", c.words[i]);
  }
  return {};
}

}  // namespace

DeckError::DeckError(std::vector<Diagnostic> errors)
    : std::runtime_error([&] {
        std::string s;
        for (std::size_t i = 0; i < errors.size(); ++i) {
          if (i) s += '\n';
          s += errors[i].message;
        }
        return s;
      }()),
      errors_(std::move(errors)) {}

Deck parse_deck(std::string_view source, std::string_view file_name) {
  Deck deck;
  deck.file = std::string(file_name);
  std::vector<Diagnostic> errors;
  auto where = [&](const SourceLine& l) { return fmt::format("{}:{}: {}", file_name, l.number, trim(l.text)); };

  bool started = false, need_title = false, stopped = false;
  long nball = 0;
  for (const SourceLine& line : split_lines(source)) {
    if (need_title) {
      deck.commands.back().title = trim(line.text);
      need_title = false;
      continue;
    }
    if (line.words.empty()) continue;
    if (stopped) {
      deck.warnings.push_back({line.number, where(line) + ": commands after STOP are not run"});
      break;
    }
    auto err = [&](const std::string& what) { errors.push_back({line.number, where(line) + ": " + what}); };
    auto m = match_keyword(line.words[0], command_keywords());
    if (m.index < 0) {
      if (m.ambiguous()) {
        std::string c;
        for (int k : m.candidates) {
          if (!c.empty()) c += " or ";
          c += command_keywords()[k].name;
        }
        err(fmt::format("'{}' is ambiguous: it could be {}", line.words[0], c));
      } else {
        err(fmt::format("unknown command '{}'", line.words[0]));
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
      err(fmt::format("expected START or RESTART before {}", spec.name));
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
      continue;
    }
    if (!best.warning.empty()) deck.warnings.push_back({line.number, where(line) + ": " + best.warning});
    Command c = std::move(best.cmd);
    c.line = line.number;
    c.source = trim(line.text);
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
        break;
      case CommandId::Stop:
        stopped = true;
        break;
      default:
        break;
    }
    deck.commands.push_back(std::move(c));
  }
  if (need_title) deck.commands.back().title.clear();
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
