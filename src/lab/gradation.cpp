#include "lab/gradation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

namespace asbal::lab {

namespace {
[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(line ? fmt::format("{}:{}: {}", source, line, what) : fmt::format("{}: {}", source, what));
}

bool number(std::string_view s, double& x) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  return !s.empty() && r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(x);
}
}  // namespace

double Gradation::passing(double d) const {
  if (d >= sieves.back().size_mm) return 100.0;
  if (d <= sieves.front().size_mm) return sieves.front().passing_pct;
  std::size_t i = 1;
  while (sieves[i].size_mm < d) ++i;
  const auto &a = sieves[i - 1], &b = sieves[i];
  const double t = std::log(d / a.size_mm) / std::log(b.size_mm / a.size_mm);
  return a.passing_pct + t * (b.passing_pct - a.passing_pct);
}

double Gradation::nominal_max_mm() const {
  for (std::size_t i = sieves.size(); i-- > 0;)
    if (100.0 - sieves[i].passing_pct > 10.0) return i + 1 < sieves.size() ? sieves[i + 1].size_mm : sieves[i].size_mm;
  return sieves.front().size_mm;
}

Gradation make_gradation(std::vector<Sieve> sieves, const std::string& source) {
  if (sieves.size() < 2) fail(source, 0, fmt::format("a gradation needs two sieves or more, got {}", sieves.size()));
  if (sieves.size() > 100) fail(source, 0, fmt::format("a gradation has at most 100 sieves, got {}", sieves.size()));
  for (const auto& s : sieves) {
    if (!(s.size_mm > 0)) fail(source, s.line, fmt::format("sieve size {} mm: expected a positive size", s.size_mm));
    if (!(s.passing_pct >= 0 && s.passing_pct <= 100))
      fail(source, s.line, fmt::format("percent passing {} at {} mm: expected a value in 0-100", s.passing_pct, s.size_mm));
  }
  std::stable_sort(sieves.begin(), sieves.end(), [](const Sieve& a, const Sieve& b) { return a.size_mm < b.size_mm; });
  for (std::size_t i = 1; i < sieves.size(); ++i) {
    if (sieves[i].size_mm == sieves[i - 1].size_mm)
      fail(source, sieves[i].line, fmt::format("sieve {} mm is given twice", sieves[i].size_mm));
    if (sieves[i].passing_pct < sieves[i - 1].passing_pct)
      fail(source, sieves[i].line,
           fmt::format("percent passing decreases with size: {} % at {} mm but {} % at the smaller {} mm (expected a "
                       "value >= {})", sieves[i].passing_pct, sieves[i].size_mm, sieves[i - 1].passing_pct,
                       sieves[i - 1].size_mm, sieves[i - 1].passing_pct));
  }
  if (sieves.back().passing_pct != 100.0)
    fail(source, sieves.back().line,
         fmt::format("the largest sieve ({} mm) passes {} %: expected 100 (add the sieve all the aggregate passes)",
                     sieves.back().size_mm, sieves.back().passing_pct));
  return {source, std::move(sieves)};
}

Gradation parse_gradation(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  std::vector<Sieve> sieves;
  if (first != std::string::npos && text[first] == '{') {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      fail(source, 0, fmt::format("not valid JSON ({})", e.what()));
    }
    if (!j.contains("sieves") || !j["sieves"].is_array()) fail(source, 0, "expected a key \"sieves\" with an array");
    for (const auto& s : j["sieves"]) {
      if (!s.is_object() || !s.contains("mm") || !s.contains("passing") || !s["mm"].is_number() ||
          !s["passing"].is_number())
        fail(source, 0, fmt::format("sieve {}: expected {{\"mm\": size, \"passing\": percent}}", sieves.size() + 1));
      sieves.push_back({s["mm"].get<double>(), s["passing"].get<double>(), 0});
    }
    return make_gradation(std::move(sieves), source);
  }
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const auto comma = line.find(',');
    if (!header) {
      header = true;
      if (comma == std::string::npos || line.substr(b, comma - b).find("sieve") == std::string::npos)
        fail(source, n, "expected the header 'sieve_mm,percent_passing'");
      continue;
    }
    double d = 0, p = 0;
    if (comma == std::string::npos || !number(std::string_view(line).substr(0, comma), d) ||
        !number(std::string_view(line).substr(comma + 1), p))
      fail(source, n, fmt::format("'{}': expected two numbers, sieve size (mm) and percent passing", line));
    sieves.push_back({d, p, n});
  }
  if (!header) fail(source, 0, "empty gradation file");
  return make_gradation(std::move(sieves), source);
}

Gradation read_gradation_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) > (1u << 20) && !ec) fail(path, 0, "a gradation file is at most 1 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot open the gradation file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_gradation(s.str(), path);
}

}  // namespace asbal::lab
