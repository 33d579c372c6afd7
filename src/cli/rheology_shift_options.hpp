// The shift-law options every rheology command takes: --shift-law, --Td, --C1, --C2, --Ea, --Rgas,
// --free-shift T:log_a. Left out, the law is AAB-1's (WLF above Td = -11.6 C, Arrhenius below) — the
// law of the default data — and the command says so; with other data a law must be given or fitted.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rheology/shift.hpp"

namespace asbal::cli {

struct ShiftLawOptions {
  std::string kind = "wlf-arrhenius";
  rheology::ShiftLaw law;  // AAB-1's constants until options say otherwise
  std::vector<std::string> free;
  std::vector<CLI::Option*> opts;

  bool given() const;  // any of the options on the command line
  // The law from the options, validated; throws std::invalid_argument naming the option.
  rheology::ShiftLaw resolve() const;
};

void add_shift_law_options(CLI::App* sub, ShiftLawOptions& o);

}  // namespace asbal::cli
