// The dynamic-modulus test (AASHTO T 342 / T 378) on a periodic specimen: a sinusoidal axial strain
// ε33(t) = ε0 sin(2π f t), the lateral stresses held by the servo (at zero, unconfined, or at a
// confinement), the axial stress recorded every step; |E*| and the phase angle from the last cycles by
// a least-squares sinusoid with a drift term, fitted to stress and strain at the same instants.
#pragma once

#include <vector>

#include "dem/engine.hpp"

namespace asbal::lab {

struct DynamicModulusOptions {
  double frequency_Hz = 10;
  double strain_amplitude = 70e-6;  // ε0, within T 342's 50–150 µε
  int cycles = 10;                  // loading cycles
  int fit_cycles = 5;               // the last cycles fitted
  int steps_per_period = 200;       // the time step is lowered to reach at least this
  double confinement_Pa = 0;        // lateral stress held (compression positive); 0: unconfined
  bool lateral_servo = true;        // hold the lateral stresses (else the lateral rates stay zero)
  double servo_gain = 0;            // > 0: velocity-mode gain (1/(Pa·s)), rates clipped at 10 ε0 ω; 0: the engine's servo as set
};

struct DynamicModulusSample {
  double t, e33, s33, s11, s22;     // s, -, Pa (tension positive)
};

struct DynamicModulusResult {
  double E_star_Pa = 0;             // |E*| = stress amplitude / strain amplitude
  double phase_deg = 0;             // lag of the strain behind the stress
  double strain_amplitude = 0, stress_amplitude_Pa = 0;
  double dt = 0;                    // the time step used
  long steps = 0;
  double lateral_rms_Pa = 0;        // rms of the lateral stresses' departure from their target
  std::vector<DynamicModulusSample> trace;
};

// Runs the test on the engine as it stands (its strains are rebased first). Throws
// std::invalid_argument for a frequency ≤ 0, an amplitude outside (0, 1 %), or cycle counts out of range.
DynamicModulusResult dynamic_modulus(dem::Engine& e, const DynamicModulusOptions& opt);

// Amplitude and phase of y(t) ≈ a + b t + c sin ωt + d cos ωt over the samples: the complex amplitude
// c + i d (y = Im[(c + i d) e^{iωt}] + drift).
struct Sinusoid {
  double sin_c = 0, cos_c = 0, mean = 0, drift = 0;
};
Sinusoid fit_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double omega);

}  // namespace asbal::lab
