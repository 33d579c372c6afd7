// The dynamic-modulus test in the frequency domain (docs/frequency-domain.md): the specimen linearised
// once, its binder's modulus at each temperature and frequency from the shift law (every dashpot
// times a(T)/a(Tref): E*_T(ω) = E*_ref(ω a_T)), the whole grid solved by the reduced-basis sweep,
// and per point the uniaxial |E*|, phase angle and Poisson's ratio (lateral stresses zero), or the
// constrained modulus C33 (lateral strains zero).
#pragma once

#include <vector>

#include "dem/engine.hpp"
#include "freq/sweep.hpp"
#include "rheology/shift.hpp"

namespace asbal::freq {

enum class Lateral { Free, Fixed };  // lateral stresses zero (unconfined) | lateral strains zero

struct FrequencyTest {
  std::vector<double> temperatures_C{-10, 4.4, 21.1, 37.8, 54.4};  // AASHTO T 342
  std::vector<double> frequencies_Hz{25, 10, 5, 1, 0.5, 0.1};
  double Tref_C = 21.1;              // the temperature of the specimen's binder constants
  rheology::ShiftLaw shift;          // a(T)/a(Tref) of the binder
  Lateral lateral = Lateral::Free;
  bool initial_stress = false;       // the geometric term of the contact forces carried
  SweepOptions sweep;                // tolerance, inertia (−ω² M)
};

struct FrequencyPoint {
  double T_C = 0, f_Hz = 0, log_shift = 0;  // log10 a(T)/a(Tref)
  double E_star_Pa = 0, phase_deg = 0;      // |E*| (stress units of the specimen: Pa) and φ
  cplx nu = 0;                              // ν* (lateral stresses zero; 0 with lateral strains zero)
  double residual = 0;
  bool direct = false;
};

struct FrequencyTestResult {
  std::vector<FrequencyPoint> points;       // temperatures outer, frequencies inner, as given
  SweepResult sweep;
  int contacts = 0;                         // with stiffness
  double seconds_linearise = 0;
};

// Throws std::invalid_argument for a frequency ≤ 0, an empty grid or a temperature outside the shift
// law's range, and what linearise and sweep throw (a specimen that lost its contacts).
FrequencyTestResult frequency_test(dem::Engine& e, const FrequencyTest& t);

}  // namespace asbal::freq
