// Checks of the program's numeric options, with messages that say what was expected.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace asbal::cli {

// A word that reads as a number but not a finite one: nan, inf, 1e999.
inline bool non_finite_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !std::isfinite(v);
}

inline const CLI::Validator& finite_number() {
  static const CLI::Validator v(
      [](std::string& s) {
        return non_finite_number(s) ? fmt::format("expected a finite number, got '{}'", s) : std::string{};
      },
      "FINITE", "finite");
  return v;
}

inline CLI::Validator number_range(double lo, double hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& s) {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (!end || *end != '\0' || !(v >= lo && v <= hi))
          return fmt::format("expected {} ({:g}..{:g}), got '{}'", what, lo, hi, s);
        return std::string{};
      },
      fmt::format("{:g}..{:g}", lo, hi), "range");
}

inline const CLI::Validator& positive_number() {
  static const CLI::Validator v(
      [](std::string& s) {
        char* end = nullptr;
        const double x = std::strtod(s.c_str(), &end);
        if (!end || *end != '\0' || !(x > 0 && std::isfinite(x)))
          return fmt::format("expected a positive, finite number, got '{}'", s);
        return std::string{};
      },
      "POSITIVE", "positive");
  return v;
}

// A temperature of a binder, °C: the shift laws are not defined far outside it.
inline CLI::Validator temperature_C() { return number_range(-100, 250, "a temperature in degrees C"); }

// Every option of `app` and its subcommands refuses nan and infinities.
inline void refuse_non_finite(CLI::App& app) {
  for (CLI::Option* o : app.get_options())
    if (o->get_expected_min() > 0) o->check(finite_number());
  for (CLI::App* sub : app.get_subcommands({})) refuse_non_finite(*sub);
}

}  // namespace asbal::cli
