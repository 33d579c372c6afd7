// The dynamic-modulus test (AASHTO T 342 / T 378) on a periodic specimen: a sinusoidal axial strain
// ε33(t) = ε0 sin(2π f t), the lateral stresses held by the servo (at zero, unconfined, or at a
// confinement), the axial stress recorded every step; |E*| and the phase angle from the last cycles by
// a least-squares sinusoid with a drift term, fitted to stress and strain at the same instants.
#pragma once

#include <vector>

#include "dem/engine.hpp"
#include "lab/test_setup.hpp"

namespace asbal::lab {

struct DynamicModulusOptions {
  double frequency_Hz = 10;
  double strain_amplitude = 70e-6;  // ε0, within T 342's 50–150 µε
  int cycles = 10;                  // loading cycles
  int fit_cycles = 5;               // the last cycles fitted
  int steps_per_period = 200;       // Δt = 1/(steps_per_period · f) exactly
  double confinement_Pa = 0;        // lateral stress held (compression positive); 0: unconfined
  bool lateral_servo = true;        // hold the lateral stresses (else the lateral rates stay zero)
  double servo_kp = 0.3, servo_ki = 0.1;  // the lateral servo's gains (LateralServo)
  // The quasi-static rule (quasi_static_step): every density × density_factor × the rule's factor.
  // The inertia check runs the same test at twice it.
  double density_factor = 1;
  double step_fraction = 0.25;      // the rule's Δt as a fraction of the critical step (quasi_static_step)
  // Mass-proportional damping at this fraction of critical at the loading frequency (< 0: the
  // specimen's damping as saved). None: the binder dissipates.
  double damping = 0;
};

// The quasi-static rule: Δt = 1/(N f) exactly, and every size type's density scaled so that Δt is
// `step_fraction` of the critical step 2 sqrt(m_min/k_max) (docs/model.md §6): the lightest mass the
// explicit step allows. The loading frequency is then the same fraction π/(N·step_fraction) of the
// stiffest particle's frequency sqrt(k_max/m_min) at every f (0.063 at 200 steps and 0.25), and the
// cost a period is N steps whatever f: T 342's 550 cycles are 550 N steps a temperature. Whether that
// is quasi-static enough is what the inertia check measures (docs/lab.md §3).
struct QuasiStaticStep {
  double dt = 0;              // s
  double density_factor = 0;  // × every size type's density as it stands
};
QuasiStaticStep quasi_static_step(const dem::Engine& e, double frequency_Hz, int steps_per_period, double step_fraction);
// The rule applied to the engine: Δt = 1/(steps · frequency) exactly, every density × the rule's factor
// × density_factor (checked: (0, 1e6], named as the commands' --density-factor); returns the product of
// the two factors.
double apply_quasi_static_rule(dem::Engine& e, double frequency_Hz, int steps, double step_fraction, double density_factor);

struct DynamicModulusSample {
  double t, e33, s33, s11, s22;     // s, -, Pa (tension positive)
};

struct DynamicModulusResult {
  double E_star_Pa = 0;             // |E*| = stress amplitude / strain amplitude
  double phase_deg = 0;             // lag of the strain behind the stress
  double strain_amplitude = 0, stress_amplitude_Pa = 0;
  double dt = 0;                    // the time step used
  long steps = 0;
  double density_factor = 0;        // the rule's × the option's
  double lateral_rms_Pa = 0;        // rms of the lateral stresses' departure from their target (fitted cycles)
  double lateral_stiffness_Pa = 0;  // the servo's M
  std::vector<DynamicModulusSample> trace;
};

// Runs the test on the engine as it stands (its strains are rebased first; its densities, FRACTION and
// damping are restored after). Throws std::invalid_argument for a frequency ≤ 0, an amplitude outside
// (0, 1 %), or cycle counts out of range, naming the option.
DynamicModulusResult dynamic_modulus(dem::Engine& e, const DynamicModulusOptions& opt);

// Amplitude and phase of y(t) ≈ a + b t + c sin ωt + d cos ωt over the samples: the complex amplitude
// c + i d (y = Im[(c + i d) e^{iωt}] + drift).
struct Sinusoid {
  double sin_c = 0, cos_c = 0, mean = 0, drift = 0;
};
Sinusoid fit_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double omega);

}  // namespace asbal::lab
