#include "validation/deck_template.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>

namespace asbal::validation {
namespace {

bool field_char(char c) { return std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// A CYCLE command: its first word is a prefix of CYCLE ("C" is CYCLE in the deck language).
bool is_cycle(std::string_view word) {
  if (word.empty() || word.size() > 5) return false;
  for (std::size_t k = 0; k < word.size(); ++k)
    if (std::toupper(static_cast<unsigned char>(word[k])) != "CYCLE"[k]) return false;
  return true;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the file", path));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fill_template(std::string_view text, const Fields& fields, const std::string& source) {
  std::string out;
  std::set<std::string> used;
  int line = 1;
  std::size_t k = 0;
  while (k < text.size()) {
    if (text.compare(k, 2, "{{") == 0) {
      std::size_t e = k + 2;
      while (e < text.size() && field_char(text[e])) ++e;
      if (e > k + 2 && text.compare(e, 2, "}}") == 0) {
        std::string name(text.substr(k + 2, e - k - 2));
        auto it = fields.find(name);
        if (it == fields.end())
          throw std::runtime_error(fmt::format("{}:{}: template field {{{{{}}}}} has no value", source, line, name));
        out += it->second;
        used.insert(name);
        k = e + 2;
        continue;
      }
    }
    if (text[k] == '\n') ++line;
    out += text[k++];
  }
  for (const auto& [name, value] : fields)
    if (!used.count(name))
      throw std::runtime_error(fmt::format("{}: the template has no field {{{{{}}}}}", source, name));
  return out;
}

std::string cut_after_cycles(std::string_view deck, long max_cycles) {
  if (max_cycles <= 0) return std::string(deck);
  std::string out;
  long done = 0;
  for (std::string_view l : split_lines(deck)) {
    std::size_t b = l.find_first_not_of(" \t");
    std::size_t e = b == std::string_view::npos ? b : l.find_first_of(" \t", b);
    std::string_view word = b == std::string_view::npos ? std::string_view{} : l.substr(b, e == std::string_view::npos ? e : e - b);
    if (is_cycle(word) && e != std::string_view::npos) {
      std::size_t nb = l.find_first_not_of(" \t", e);
      std::size_t ne = l.find_first_of(" \t*", nb);
      long n = std::stol(std::string(l.substr(nb, ne == std::string_view::npos ? ne : ne - nb)));
      if (done + n >= max_cycles) {
        std::string rest = ne == std::string_view::npos ? std::string{} : std::string(l.substr(ne));
        out += fmt::format("{} {}{}\nSTOP\n", word, max_cycles - done, rest);
        return out;
      }
      done += n;
    }
    out += l;
    out += '\n';
  }
  return out;
}

}  // namespace asbal::validation
