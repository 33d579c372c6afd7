#include "cli/rheology_shift_options.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "rheology/aab1.hpp"

namespace asbal::cli {

namespace rh = asbal::rheology;

bool ShiftLawOptions::given() const {
  for (auto* o : opts)
    if (o->count()) return true;
  return false;
}

rh::ShiftLaw ShiftLawOptions::resolve() const {
  rh::ShiftLaw l = law;
  l.kind = rh::parse_shift_kind(kind);
  for (const auto& s : free) {
    const auto colon = s.find(':');
    double T = 0, a = 0;
    const auto* b = s.data();
    const bool ok = colon != std::string::npos &&
                    std::from_chars(b, b + colon, T).ptr == b + colon &&
                    std::from_chars(b + colon + 1, b + s.size(), a).ptr == b + s.size();
    if (!ok || !std::isfinite(T) || !std::isfinite(a))
      throw std::invalid_argument(fmt::format("--free-shift: expected T:log_a (two finite numbers, C and log10), got '{}'", s));
    l.table.push_back({T, a});
  }
  if (!free.empty() && l.kind != rh::ShiftKind::free)
    throw std::invalid_argument("--free-shift belongs to --shift-law free");
  try {
    l.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("--shift-law {}: {}", kind, e.what()));
  }
  return l;
}

void add_shift_law_options(CLI::App* sub, ShiftLawOptions& o) {
  o.law = rh::aab1::shift_law();
  auto finite = CLI::Validator(
      [](std::string& s) {
        double x = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
        return r.ptr == s.data() + s.size() && std::isfinite(x) ? std::string{} : "expected a finite number, got " + s;
      },
      "FINITE");
  o.opts = {
      sub->add_option("--shift-law", o.kind,
                      "wlf-arrhenius: WLF above Td, Arrhenius below (AAB-1's, the default); wlf: WLF about Td; "
                      "arrhenius: Arrhenius about Td; free: log a given per temperature (--free-shift), linear between")
          ->check(CLI::IsMember({"wlf-arrhenius", "wlf", "arrhenius", "free"}))
          ->capture_default_str(),
      sub->add_option("--Td", o.law.Td_C, "temperature (C) where log a = 0: the defining temperature, or the law's reference")
          ->check(finite)
          ->capture_default_str(),
      sub->add_option("--C1", o.law.C1, "WLF constant C1 (>= 0)")->check(finite)->capture_default_str(),
      sub->add_option("--C2", o.law.C2, "WLF constant C2 (C, > 0)")->check(finite)->capture_default_str(),
      sub->add_option("--Ea", o.law.Ea_J_per_mol, "Arrhenius activation energy (J/mol, > 0)")->check(finite)->capture_default_str(),
      sub->add_option("--Rgas", o.law.R_J_per_molK, "gas constant (J/(mol K))")->check(finite)->capture_default_str(),
      sub->add_option("--free-shift", o.free, "with --shift-law free: T:log_a pairs (C, log10 a relative to --Td)"),
  };
}

}  // namespace asbal::cli
