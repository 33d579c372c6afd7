#include "deck/temperature.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "rheology/conversion.hpp"
#include "rheology/prony.hpp"

namespace asbal::deck {

namespace {

constexpr double kMaxExpansionPerC = 1e-3;  // aggregates: about 1e-5 /°C

void check_file_size(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(fmt::format("{}: expected a regular file", path));
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot read the file: {}", path, ec.message()));
  if (bytes > static_cast<std::uintmax_t>(kMaxBinderFileBytes))
    throw std::runtime_error(fmt::format("{}: {} bytes: expected a file of at most {} bytes", path, bytes,
                                         kMaxBinderFileBytes));
}

TemperatureBinder of_file(TemperatureBinder::Kind kind, const std::string& path) {
  check_file_size(path);
  TemperatureBinder b;
  b.kind = kind;
  b.file = path;
  return b;
}

}  // namespace

void check_temperature(double T_C, const char* what) {
  if (!(std::isfinite(T_C) && T_C >= kMinTemperatureC && T_C <= kMaxTemperatureC))
    throw std::invalid_argument(fmt::format("{} = {:g} °C: expected a temperature {:g} … {:g} °C", what, T_C,
                                            kMinTemperatureC, kMaxTemperatureC));
}

rheology::Burgers dissertation_burgers(const rheology::SweepData& sweep, double T_C) {
  const rheology::Isotherm* iso = nullptr;
  try {
    iso = &sweep.at(T_C);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
  const rheology::PronySeries s = rheology::fit_prony_exact2(iso->extensional());
  return rheology::to_burgers(rheology::to_two_parallel_maxwell(s, rheology::Convention::pace));
}

double round_digits(double x, int n) {
  return n <= 0 ? x : std::strtod(fmt::format("{:.{}e}", x, std::min(n, kMaxDigits) - 1).c_str(), nullptr);
}

double round_decimals(double x, int n) {
  return n < 0 ? x : std::strtod(fmt::format("{:.{}f}", x, std::min(n, kMaxDecimals)).c_str(), nullptr);
}

dem::PronyBinder prony_binder(const rheology::PronySeries& s, double factor) {
  if (s.terms.size() > static_cast<std::size_t>(dem::kMaxBinderTerms))
    throw std::invalid_argument(fmt::format("the Prony series has {} terms: the engine's element takes at most {}",
                                            s.terms.size(), dem::kMaxBinderTerms));
  dem::PronyBinder p;
  p.n = static_cast<int>(s.terms.size());
  for (int j = 0; j < p.n; ++j) {
    p.k[static_cast<std::size_t>(j)] = s.terms[static_cast<std::size_t>(j)].strength_Pa * factor;
    p.tau[static_cast<std::size_t>(j)] = s.terms[static_cast<std::size_t>(j)].time_s;
  }
  return p;
}

rheology::Burgers TemperatureBinder::burgers_at(double T_C) const {
  const rheology::Burgers b = kind == Kind::isotherms ? dissertation_burgers(sweep, T_C) : model.burgers_at(T_C);
  auto at = [&](double v) { return round_digits(v * mastic, digits); };
  return {at(b.E1), at(b.eta1), at(b.E2), at(b.eta2)};
}

rheology::PronySeries TemperatureBinder::prony_at(double T_C) const {
  rheology::PronySeries s = model.prony_at(T_C);
  for (auto& t : s.terms) {
    t.strength_Pa = round_digits(t.strength_Pa * mastic, digits);
    t.time_s = round_digits(t.time_s, digits);
  }
  return s;
}

double TemperatureBinder::log_shift(double T_C) const { return kind == Kind::model ? model.log_shift(T_C) : 0.0; }

double TemperatureBinder::contact_factor(bool shear, bool film) const {
  const std::optional<double>& l = shear ? length_s : length_n;
  if (film) {
    if (l) throw std::invalid_argument("LN and LS are for CONSTANTS AS-GIVEN: with CONSTANTS FILM the engine turns "
                                       "the moduli into contact constants by A_pap/Lmin itself");
    return 1.0;
  }
  if (!l)
    throw std::invalid_argument(fmt::format("{}: the binder's moduli are in Pa: expected CONSTANTS FILM, or LN= and "
                                            "LS= on its BMODEL/ISOTHERMS command (contact constant = modulus × "
                                            "length; the dissertation's decks: LN=1 LS=1)",
                                            file));
  return *l;
}

TemperatureBinder load_binder_model(const std::string& path) {
  TemperatureBinder b = of_file(TemperatureBinder::Kind::model, path);
  b.model = rheology::read_binder_model(path);
  if (b.prony() && b.model.prony.terms.size() > static_cast<std::size_t>(dem::kMaxBinderTerms))
    throw std::runtime_error(fmt::format("{}: /prony: {} terms: the engine's binder element takes at most {}", path,
                                         b.model.prony.terms.size(), dem::kMaxBinderTerms));
  return b;
}

TemperatureBinder load_isotherms(const std::string& path) {
  TemperatureBinder b = of_file(TemperatureBinder::Kind::isotherms, path);
  b.sweep = rheology::read_sweep_file(path);
  if (b.sweep.isotherms.empty()) throw std::runtime_error(fmt::format("{}: expected at least one isotherm", path));
  for (const auto& iso : b.sweep.isotherms)
    if (iso.points.size() < 2)
      throw std::runtime_error(fmt::format("{}:{}: the isotherm at {:g} °C has {} point(s): expected at least two "
                                           "(the fit is exact at the first two frequencies)",
                                           path, iso.points.empty() ? 0 : iso.points.front().line, iso.temperature_C,
                                           iso.points.size()));
  return b;
}

double CohesionLaw::at(double T_C) const {
  const double c = acoh_ref * std::pow(10.0, -(T_C - Tref_C) / degrees_per_decade);
  if (!std::isfinite(c))
    throw std::invalid_argument(fmt::format("the cohesion law gives {:g} Pa at {:g} °C: expected a finite cohesion", c, T_C));
  return c;
}

void CohesionLaw::validate() const {
  if (!(std::isfinite(acoh_ref) && acoh_ref >= 0))
    throw std::invalid_argument(fmt::format("acoh = {:g}: expected a cohesion >= 0 (stress)", acoh_ref));
  check_temperature(Tref_C, "tref");
  if (!(std::isfinite(degrees_per_decade) && degrees_per_decade >= 1))
    throw std::invalid_argument(
        fmt::format("decade = {:g} °C: expected at least 1 °C for a tenfold change", degrees_per_decade));
}

double ExpansionLaw::factor(double T_C) const { return 1 + alpha_per_C * (T_C - Tref_C); }

void ExpansionLaw::validate() const {
  if (!(std::isfinite(alpha_per_C) && std::abs(alpha_per_C) <= kMaxExpansionPerC))
    throw std::invalid_argument(fmt::format("alpha = {:g} /°C: expected a linear expansion coefficient within ±{:g} /°C",
                                            alpha_per_C, kMaxExpansionPerC));
  check_temperature(Tref_C, "tref");
}

}  // namespace asbal::deck
