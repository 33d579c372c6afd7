#include "deck/lexer.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace asbal::deck {

std::string to_upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::vector<SourceLine> split_lines(std::string_view source) {
  std::vector<SourceLine> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos < source.size()) {
    std::size_t end = source.find('\n', pos);
    if (end == std::string_view::npos) end = source.size();
    std::string_view raw = source.substr(pos, end - pos);
    pos = end + 1;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    SourceLine line;
    line.number = ++number;
    line.text = std::string(raw);
    std::string_view body = raw.substr(0, raw.find('*'));
    std::size_t i = 0;
    while (i < body.size()) {
      while (i < body.size() && (body[i] == ' ' || body[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < body.size() && body[j] != ' ' && body[j] != '\t') ++j;
      if (j > i) line.words.emplace_back(body.substr(i, j - i));
      i = j;
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

std::optional<double> parse_real(std::string_view w) {
  std::size_t i = 0;
  std::string s;
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) s += w[i++];
  std::size_t digits = 0;
  while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) s += w[i++], ++digits;
  if (i < w.size() && w[i] == '.') {
    s += w[i++];
    while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) s += w[i++], ++digits;
  }
  if (digits == 0) return std::nullopt;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E' || w[i] == 'd' || w[i] == 'D')) {
    s += 'E';
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) s += w[i++];
    std::size_t exp_digits = 0;
    while (i < w.size() && std::isdigit(static_cast<unsigned char>(w[i]))) s += w[i++], ++exp_digits;
    if (exp_digits == 0) return std::nullopt;
  }
  if (i != w.size()) return std::nullopt;
  double v = std::strtod(s.c_str(), nullptr);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long> parse_integer(std::string_view w) {
  std::size_t i = 0;
  if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
  if (i == w.size() || w.size() - i > 15) return std::nullopt;
  for (std::size_t j = i; j < w.size(); ++j)
    if (!std::isdigit(static_cast<unsigned char>(w[j]))) return std::nullopt;
  return std::strtol(std::string(w).c_str(), nullptr, 10);
}

KeywordMatch match_keyword(std::string_view word, std::span<const Keyword> keywords) {
  KeywordMatch m;
  std::string u = to_upper(word);
  for (std::size_t k = 0; k < keywords.size(); ++k) {
    const Keyword& kw = keywords[k];
    if (u.size() >= kw.minimum.size() && u.size() <= kw.name.size() && kw.name.starts_with(u))
      m.candidates.push_back(static_cast<int>(k));
  }
  if (m.candidates.size() == 1) {
    m.index = m.candidates.front();
  } else if (u == "C") {
    for (int k : m.candidates)
      if (keywords[k].name == "CYCLE") m.index = k;
  }
  return m;
}

}  // namespace asbal::deck
