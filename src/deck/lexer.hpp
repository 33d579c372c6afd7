// Lexical rules of the ASBAL deck (docs/deck.md): lines, `*` comments, words, Fortran-style
// numbers, and keywords recognised by any prefix at least as long as their minimum.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace asbal::deck {

// One physical line of a deck after comment removal.
struct SourceLine {
  int number = 0;                  // 1-based
  std::string text;                // the line as written (without the newline)
  std::vector<std::string> words;  // blank-separated words before the first `*`
};

// Split a deck into lines; `words` is empty for blank and comment lines.
std::vector<SourceLine> split_lines(std::string_view source);

std::string to_upper(std::string_view s);

// Fortran-style real: `2E8`, `.5`, `-2.00E5`, `1.0`, `3.`, `1D-3`. Nothing else (no inf/nan/hex).
std::optional<double> parse_real(std::string_view word);
// Integer: optional sign and digits only.
std::optional<long> parse_integer(std::string_view word);

struct Keyword {
  std::string_view name;     // canonical, upper case
  std::string_view minimum;  // shortest accepted prefix
};

struct KeywordMatch {
  int index = -1;               // into the keyword list; -1 when none or ambiguous
  std::vector<int> candidates;  // every keyword the word could mean
  bool ambiguous() const { return candidates.size() > 1 && index < 0; }
};

// Case-insensitive prefix match. A word matching two keywords is ambiguous, except `C`, which
// is CYCLE when CYCLE is among the candidates.
KeywordMatch match_keyword(std::string_view word, std::span<const Keyword> keywords);

}  // namespace asbal::deck
