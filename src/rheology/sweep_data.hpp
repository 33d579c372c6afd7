// Frequency-sweep files (the layout of data/aab1_frequency_sweep.csv).
//
// Lines starting with '#' and blank lines are ignored; the first other line is a header naming the
// columns: temperature_C (°C), frequency_Hz (Hz), G_star_psi (|G*| in psi; G_star_Pa is accepted
// instead), phase_deg (degrees). Extra columns are ignored. Rows keep their file order, grouped into
// isotherms in the order the temperatures first appear.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace asbal::rheology {

inline constexpr double kPaPerPsi = 6894.757;

// Extensional storage and loss modulus at one angular frequency (the fitting target).
struct ModulusPoint {
  double omega_rad_s;
  double storage_Pa;  // E'
  double loss_Pa;     // E''
};

struct SweepPoint {
  double frequency_Hz;
  double G_star_Pa;  // |G*|, shear
  double phase_deg;
  int line;          // line number in the source file
};

struct Isotherm {
  double temperature_C;
  std::vector<SweepPoint> points;

  // E* = 3 G* (incompressible binder): E' = 3|G*| cos δ, E'' = 3|G*| sin δ at ω = 2π f.
  [[nodiscard]] std::vector<ModulusPoint> extensional() const;
};

struct SweepData {
  std::string source;
  std::vector<Isotherm> isotherms;

  // The isotherm at T (within 1e-9 °C); throws naming the temperatures available.
  [[nodiscard]] const Isotherm& at(double T_C) const;
};

// Throws std::runtime_error "source:line: ..." on malformed input.
SweepData read_sweep(std::istream& in, const std::string& source);
SweepData read_sweep_file(const std::string& path);

}  // namespace asbal::rheology
