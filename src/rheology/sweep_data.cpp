#include "rheology/sweep_data.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>

namespace asbal::rheology {

namespace {

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  for (;;) {
    const auto c = s.find(',');
    out.push_back(trim(s.substr(0, c)));
    if (c == std::string_view::npos) return out;
    s.remove_prefix(c + 1);
  }
}

std::optional<double> to_number(std::string_view s) {
  double v = 0.0;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

constexpr const char* kExpectedHeader = "temperature_C,frequency_Hz,G_star_psi,phase_deg";

}  // namespace

std::vector<ModulusPoint> Isotherm::extensional() const {
  std::vector<ModulusPoint> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const double E = 3.0 * p.G_star_Pa;
    const double d = p.phase_deg * std::numbers::pi / 180.0;
    out.push_back({2.0 * std::numbers::pi * p.frequency_Hz, E * std::cos(d), E * std::sin(d)});
  }
  return out;
}

const Isotherm& SweepData::at(double T_C) const {
  std::string have;
  for (const auto& iso : isotherms) {
    if (std::abs(iso.temperature_C - T_C) < 1e-9) return iso;
    have += fmt::format("{}{:g}", have.empty() ? "" : ", ", iso.temperature_C);
  }
  throw std::runtime_error(fmt::format("{}: no isotherm at {:g} °C (temperatures in the file: {})", source, T_C,
                                       have.empty() ? "none" : have));
}

SweepData read_sweep(std::istream& in, const std::string& source) {
  SweepData data{source, {}};
  std::string line;
  int lineno = 0;
  int header_line = 0;
  std::size_t ncol = 0;
  int iT = -1, iF = -1, iG = -1, iP = -1;
  double g_scale = kPaPerPsi;
  while (std::getline(in, line)) {
    ++lineno;
    const auto t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto fields = split(t);
    if (header_line == 0) {
      header_line = lineno;
      ncol = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const int k = static_cast<int>(i);
        if (fields[i] == "temperature_C") iT = k;
        else if (fields[i] == "frequency_Hz") iF = k;
        else if (fields[i] == "G_star_psi") iG = k, g_scale = kPaPerPsi;
        else if (fields[i] == "G_star_Pa") iG = k, g_scale = 1.0;
        else if (fields[i] == "phase_deg") iP = k;
      }
      if (iT < 0 || iF < 0 || iG < 0 || iP < 0)
        throw std::runtime_error(fmt::format("{}:{}: header row must name the columns {} (got '{}')", source, lineno,
                                             kExpectedHeader, t));
      continue;
    }
    if (fields.size() != ncol)
      throw std::runtime_error(
          fmt::format("{}:{}: expected {} comma-separated fields as in the header, got {}", source, lineno, ncol,
                      fields.size()));
    auto num = [&](int i, const char* name) {
      const auto v = to_number(fields[static_cast<std::size_t>(i)]);
      if (!v)
        throw std::runtime_error(fmt::format("{}:{}: column {}: expected a number, got '{}'", source, lineno, name,
                                             fields[static_cast<std::size_t>(i)]));
      return *v;
    };
    const double T = num(iT, "temperature_C");
    const double f = num(iF, "frequency_Hz");
    const double G = num(iG, g_scale == 1.0 ? "G_star_Pa" : "G_star_psi");
    const double ph = num(iP, "phase_deg");
    if (f <= 0.0)
      throw std::runtime_error(fmt::format("{}:{}: frequency_Hz must be positive, got {}", source, lineno, f));
    if (G <= 0.0)
      throw std::runtime_error(fmt::format("{}:{}: |G*| must be positive, got {}", source, lineno, G));
    if (ph <= 0.0 || ph >= 90.0)
      throw std::runtime_error(
          fmt::format("{}:{}: phase_deg must lie strictly between 0 and 90 degrees, got {}", source, lineno, ph));
    Isotherm* iso = nullptr;
    for (auto& x : data.isotherms)
      if (x.temperature_C == T) iso = &x;
    if (!iso) iso = &data.isotherms.emplace_back(Isotherm{T, {}});
    iso->points.push_back({f, G * g_scale, ph, lineno});
  }
  if (header_line == 0)
    throw std::runtime_error(fmt::format("{}:{}: no header row found (expected {})", source, lineno, kExpectedHeader));
  if (data.isotherms.empty())
    throw std::runtime_error(fmt::format("{}:{}: no data rows after the header on line {}", source, lineno, header_line));
  return data;
}

SweepData read_sweep_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open frequency-sweep file", path));
  return read_sweep(in, path);
}

}  // namespace asbal::rheology
